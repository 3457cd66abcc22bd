// Running a case end to end: load the JSON, simulate, compute the case scalars, write the HDF5
// results file. Nothing here compares with measured data (pipeline/validation/validate_case does,
// over the run kept in CaseRun).
#pragma once

#include "core/results.hpp"
#include "pipeline/case/case_loader.hpp"
#include "pipeline/run/physics_gates.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace cvs {

struct CaseRun {
  std::filesystem::path case_file;
  std::filesystem::path results_file;
  std::string case_name;        // the case's name, or the file's stem when it did not load
  std::string case_sha256;      // of every file the case read, once loaded
  std::string code_version;
  bool succeeded = false;
  std::string error;            // what went wrong, naming the file (and JSON pointer) where it can
  std::vector<std::string> warnings; // the loader's, then (after the run) the run's messages
  double wall_seconds = 0.0;
  std::optional<LoadedCase> loaded; // once the case loaded
  std::optional<Results> results;   // once the run finished (succeeded: and its file is written)
  std::vector<PhysicsGate> gates;   // tripped by the run (pipeline/run/physics_gates)
};

// Runs one case and writes its results atomically; never throws for a bad case or a failed run.
CaseRun run_case(const std::filesystem::path& case_file, const std::filesystem::path& results_file);

// The message of the exception being handled (call inside a catch block): a CaseError's own text
// (it names the file and JSON pointer), anything else prefixed with the case file.
std::string case_error_message(const std::filesystem::path& case_file);

} // namespace cvs
