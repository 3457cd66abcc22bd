// HDF5 results files: one per case run, holding cvs::Results and where they came from.
//
// Layout (every string is a variable-length UTF-8 string):
//   /                 attributes case, case_sha256, code_version, created_utc (ISO 8601 UTC),
//                     units_system = "SI unless a channel's unit attribute says otherwise"
//   /time             float64[n], attribute unit = "s"
//   /channels/<name>  float64[n] per Channel, named exactly Channel::name (dots allowed),
//                     attributes unit, description, source; kept in the order written
//   /scalars/<name>   scalar float64 per Scalar, attributes unit, description
//   /solver           group; attributes method (string), rtol, atol, wall_s (float64),
//                     steps, rhs_evals, events, reinitializations (int64)
//   /messages         string[m], possibly zero-length
#pragma once

#include "core/results.hpp"

#include <filesystem>
#include <string>

namespace cvs {

// Where a results file came from. Empty fields are filled in by write_results_file:
// case_name from Results::case_name, code_version from code_version(), created_utc with now.
struct ResultsMetadata {
  std::string case_name;
  std::string case_sha256;  // of the case file's bytes (sha256_hex)
  std::string code_version; // git describe of the engine that ran it
  std::string created_utc;  // e.g. "2024-05-01T12:34:56Z"
};

// Writes `results` to `file` atomically: into "<file>.tmp.<pid>" in the same directory, which
// is closed and then renamed over `file`. Creates missing parent directories. On any error the
// temporary file is removed, an existing `file` is left untouched, and std::runtime_error
// naming the file is thrown. Channel and scalar names must be non-empty and free of '/', and
// every channel must have one value per time sample.
void write_results_file(const Results& results, const ResultsMetadata& metadata,
                        const std::filesystem::path& file);

// Reads a file written by write_results_file; fills `metadata` when given. Throws
// std::runtime_error naming the file and the missing or malformed item.
Results read_results_file(const std::filesystem::path& file, ResultsMetadata* metadata = nullptr);

// The current time as ISO 8601 UTC with seconds, "YYYY-MM-DDTHH:MM:SSZ".
std::string utc_timestamp_now();

} // namespace cvs
