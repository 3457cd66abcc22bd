#include "pipeline/validation/validate_suite.hpp"

#include "pipeline/run/results_file.hpp"
#include "pipeline/validation/case_files.hpp"
#include "pipeline/validation/rating_trends.hpp"
#include "pipeline/validation/validate_case.hpp"
#include "pipeline/parallel_for.hpp"

#include <algorithm>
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

} // namespace

SuiteValidation validate_suite(const SuiteOptions& options) {
  SuiteValidation suite;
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
