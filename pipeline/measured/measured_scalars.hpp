// The file of single measured numbers (e.g. the report's surviving peak values), JSON:
//
//   {"source": "CVS report, Table 4-1",
//    "scalars": [{"name": "run25.peak_head_acceleration", "value": 61.2, "unit": "g",
//                 "uncertainty": 0.5, "source": "Table 4-1, run 25"}, ...]}
//
// "source" (the file's provenance) and, per scalar, "name", "value" and "unit" are required;
// "uncertainty" is optional (absent or null: unknown, NaN; else a number >= 0, in the scalar's
// unit); a scalar's "source" defaults to the file's. "notes" (a string or strings) may appear at
// either level. Units are spelled as in pipeline/measured_units.hpp and normalised to project names.
#pragma once

#include "pipeline/measured/measured_channel.hpp"

#include <filesystem>
#include <vector>

namespace cvs {

// Reads a scalar file. Errors raise CaseError (a std::runtime_error) naming the file and the
// value's JSON pointer, e.g. "m/scalars.json: /scalars/2/value: expected a number".
std::vector<MeasuredScalar> read_measured_scalars(const std::filesystem::path& file);

} // namespace cvs
