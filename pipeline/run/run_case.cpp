#include "pipeline/run/run_case.hpp"

#include "core/simulate.hpp"
#include "pipeline/case/case_loader.hpp"
#include "pipeline/comparison/compare_case.hpp"
#include "pipeline/run/results_file.hpp"
#include "pipeline/case/scalar_requests.hpp"
#include "pipeline/files/sha256.hpp"
#include "pipeline/version.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <mutex>

namespace cvs {

namespace {
// The Debian HDF5 library is not built thread-safe: one writer at a time.
std::mutex hdf5_mutex;
} // namespace

CaseRun run_case(const std::filesystem::path& case_file, const std::filesystem::path& results_file) {
  const CaseValidation validation = validate_case(case_file, results_file);
  CaseRun run;
  run.case_file = case_file;
  run.results_file = results_file;
  run.succeeded = validation.succeeded;
  run.error = validation.error;
  run.warnings = validation.warnings;
  run.wall_seconds = validation.wall_seconds;
  return run;
}

CaseValidation validate_case(const std::filesystem::path& case_file, const std::filesystem::path& results_file) {
  CaseValidation validation;
  validation.case_name = case_file.stem().string();
  validation.case_file = case_file;
  validation.results_file = results_file;
  validation.code_version = code_version();
  const auto start = std::chrono::steady_clock::now();
  try {
    const LoadedCase loaded = load_case(case_file);
    validation.case_name = loaded.name;
    validation.warnings = loaded.warnings;
    validation.case_sha256 = sha256_hex(loaded.sha256_input);
    for (const auto& effect : loaded.effects) validation.effects.push_back(effect.type + "@" + effect.on);
    Results results = simulate(loaded.model);
    compute_scalars(loaded.scalars, results);
    results.messages.insert(results.messages.begin(), loaded.warnings.begin(), loaded.warnings.end());
    validation.warnings = results.messages;
    validation.solver = results.solver;
    ResultsMetadata metadata;
    metadata.case_name = loaded.name;
    metadata.case_sha256 = validation.case_sha256;
    metadata.code_version = validation.code_version;
    metadata.created_utc = utc_timestamp_now();
    {
      const std::lock_guard<std::mutex> lock(hdf5_mutex);
      write_results_file(results, metadata, results_file);
    }
    validation.succeeded = true;
    compare_with_measurements(loaded, results, validation);
  } catch (const CaseError& error) {
    validation.error = error.what();
  } catch (const std::exception& error) {
    validation.error = case_file.string() + ": " + error.what();
  }
  validation.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return validation;
}

std::vector<std::filesystem::path> find_case_files(const std::filesystem::path& cases_directory) {
  std::vector<std::filesystem::path> files;
  for (auto it = std::filesystem::recursive_directory_iterator(cases_directory);
       it != std::filesystem::recursive_directory_iterator(); ++it) {
    if (it->is_directory() && it->path().filename() == "models") {
      it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file() && it->path().extension() == ".json") files.push_back(it->path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::filesystem::path results_path_for(const std::filesystem::path& case_file, const std::filesystem::path& cases_directory,
                                       const std::filesystem::path& out_directory) {
  std::filesystem::path relative = std::filesystem::relative(case_file, cases_directory);
  relative.replace_extension(".h5");
  return out_directory / "results" / relative;
}

} // namespace cvs
