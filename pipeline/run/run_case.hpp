// Running cases end to end: load the JSON, simulate, write the HDF5 results file.
#pragma once

#include "pipeline/comparison/case_validation.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace cvs {

struct CaseRun {
  std::filesystem::path case_file;
  std::filesystem::path results_file;
  bool succeeded = false;
  std::string error;            // what went wrong, naming the file (and JSON pointer) where it can
  std::vector<std::string> warnings;
  double wall_seconds = 0.0;
};

// Runs one case and writes its results atomically; never throws for a bad case or a failed run.
CaseRun run_case(const std::filesystem::path& case_file, const std::filesystem::path& results_file);

// The same, then every comparison the case asks for (curves, scalars, injury criteria); a
// comparison that cannot be made records its error and the others go on.
CaseValidation validate_case(const std::filesystem::path& case_file, const std::filesystem::path& results_file);

// Every case file under `cases_directory` (recursively, *.json), leaving out shared models
// (any folder named "models"), in a stable order.
std::vector<std::filesystem::path> find_case_files(const std::filesystem::path& cases_directory);

// Where a case's results go: <out>/results/<path of the case under the cases folder>.h5.
std::filesystem::path results_path_for(const std::filesystem::path& case_file, const std::filesystem::path& cases_directory,
                                       const std::filesystem::path& out_directory);

} // namespace cvs
