#include "pipeline/validation/validate_case.hpp"

#include "pipeline/comparison/compare_case.hpp"
#include "pipeline/run/run_case.hpp"

#include <chrono>

namespace cvs {

CaseValidation validate_case(const std::filesystem::path& case_file, const std::filesystem::path& results_file) {
  const auto start = std::chrono::steady_clock::now();
  CaseValidation validation;
  const CaseRun run = run_case(case_file, results_file);
  // Which case, run by which code, with its results where.
  validation.case_name = run.case_name;
  validation.case_file = run.case_file;
  validation.results_file = run.results_file;
  validation.case_sha256 = run.case_sha256;
  validation.code_version = run.code_version;
  if (run.loaded)
    for (const auto& effect : run.loaded->effects) validation.effects.push_back(effect.type + "@" + effect.on);
  // How the run went.
  validation.succeeded = run.succeeded;
  validation.error = run.error;
  validation.warnings = run.warnings;
  validation.gates = run.gates;
  if (run.results) {
    validation.solver = run.results->solver;
    validation.kinematics = run.results->kinematics;
  }
  if (run.succeeded) {
    try {
      compare_with_measurements(*run.loaded, *run.results, validation);
    } catch (...) {
      validation.error = case_error_message(case_file);
    }
  }
  validation.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return validation;
}

} // namespace cvs
