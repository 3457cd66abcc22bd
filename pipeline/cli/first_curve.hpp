// The curve a command takes (`cvs score`, `cvs injury`): a CSV, an ISO-MME folder or a results
// file, with a ":CHANNEL" selector (pipeline/run/curve_source), in the unit it is written in; a CSV
// without a selector gives its first value column. Also the flags that say how to read a CSV.
#pragma once

#include "pipeline/measured/measured_csv.hpp"
#include "pipeline/signal/signal.hpp"
#include "pipeline/units/measured_units.hpp"

#include <optional>
#include <string>
#include <vector>

namespace cvs {

struct FirstCurve {
  Signal curve;                      // in `unit`
  std::string unit;                  // as the file's header writes it
  std::optional<MeasuredUnit> known; // the project's unit of that spelling, if any
  double si_per_unit = 1.0;          // 1 when the unit is unknown
};

// Throws std::runtime_error naming the source when it has no channel, or several and no selector
// (an ISO-MME folder or a results file), or cannot be read.
FirstCurve read_first_curve(const std::string& source, const CsvReadOptions& options = {});

// Takes the CSV flags out of `arguments`: "--unit NAME=UNIT" (repeatable), "--separator ;|,|tab",
// "--decimal ,|.". Throws std::invalid_argument for a flag without its value.
CsvReadOptions take_csv_flags(std::vector<std::string>& arguments);

} // namespace cvs
