#include "pipeline/validation/validate_suite.hpp"

#include "pipeline/files/atomic_file.hpp"
#include "pipeline/run/results_file.hpp"
#include "pipeline/validation/case_files.hpp"
#include "pipeline/validation/rating_trends.hpp"
#include "pipeline/validation/validate_case.hpp"
#include "pipeline/parallel_for.hpp"

#include <algorithm>
#include <filesystem>
#include <mutex>

namespace cvs {

namespace {

// Every case validated by `workers` threads taking the next case as they finish one.
std::vector<CaseValidation> validate_cases(const std::vector<std::filesystem::path>& files, const SuiteOptions& options) {
  std::vector<CaseValidation> validations(files.size());
  std::size_t finished = 0;
  std::mutex report;
  parallel_for(files.size(), static_cast<int>(std::max(1u, options.workers)), [&](std::size_t i) {
    validations[i] = validate_case(files[i], results_path_for(files[i], options.cases, options.out));
    const std::lock_guard<std::mutex> lock(report);
    ++finished;
    if (options.on_case_finished) options.on_case_finished(finished, files.size(), validations[i]);
  });
  return validations;
}

// The temporaries of a run killed while writing (results under <out>/results, the history), which
// no process will rename any more.
void remove_stale_temporaries_of_killed_runs(const SuiteOptions& options) {
  std::error_code error;
  std::vector<std::filesystem::path> folders{options.out / "results"};
  for (auto it = std::filesystem::recursive_directory_iterator(options.out / "results", error);
       !error && it != std::filesystem::recursive_directory_iterator(); it.increment(error))
    if (it->is_directory(error) && !it->is_symlink(error)) folders.push_back(it->path());
  if (options.history_file.has_parent_path()) folders.push_back(options.history_file.parent_path());
  for (const auto& folder : folders) remove_stale_temporaries(folder);
}

} // namespace

SuiteValidation validate_suite(const SuiteOptions& options) {
  SuiteValidation suite;
  remove_stale_temporaries_of_killed_runs(options);
  suite.cases = validate_cases(find_case_files(options.cases), options);
  for (const auto& validation : suite.cases) suite.failed += validation.succeeded ? 0 : 1;

  // History: every comparison of this run, appended to the tracked file.
  if (options.record_history) {
    const std::string now = utc_timestamp_now();
    std::vector<HistoryRow> rows;
    for (const auto& validation : suite.cases) {
      const auto case_rows = history_rows(validation, now);
      rows.insert(rows.end(), case_rows.begin(), case_rows.end());
    }
    append_history(options.history_file, rows);
  }
  if (std::filesystem::exists(options.history_file)) suite.history = read_history(options.history_file);

  suite.trends = rating_trends(suite.history);
  suite.rating_drops = rating_drops(suite.history, options.threshold);
  return suite;
}

} // namespace cvs
