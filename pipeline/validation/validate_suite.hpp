// Validating a suite of cases, what `cvs validate` does before it writes the report: every case
// under a folder validated on a pool of threads (a failed case does not stop the others), every
// rating appended to the correlation history in one atomic write, the trend of each comparison,
// and the ratings that fell since the previous version of the code or of the case.
#pragma once

#include "pipeline/comparison/case_validation.hpp"
#include "pipeline/validation/correlation_history.hpp"
#include "pipeline/validation/history_point.hpp"

#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace cvs {

struct SuiteOptions {
  std::filesystem::path cases = "cases";   // searched by find_case_files
  std::filesystem::path out = "out";       // results under <out>/results (results_path_for)
  std::filesystem::path history_file = "reports/correlation_history.tsv";
  bool record_history = true;              // false: the history is read, not appended to
  unsigned workers = 1;                    // threads running cases
  double threshold = 0.02;                 // a rating that fell by more is a rating drop
  // Called as each case finishes, one call at a time: how many have finished (this one
  // included), how many there are, and the case's validation.
  std::function<void(std::size_t finished, std::size_t total, const CaseValidation& validation)> on_case_finished;
};

struct SuiteValidation {
  std::vector<CaseValidation> cases;       // in the order of find_case_files
  std::size_t failed = 0;                  // cases that did not succeed
  std::vector<HistoryRow> history;         // the history file after this run's rows (empty without one)
  std::map<std::string, std::vector<HistoryPoint>> trends; // rating_trends(history)
  std::vector<RatingDrop> rating_drops;    // rating_drops(history, threshold)
};

// Validates every case of options.cases. Throws when the cases folder cannot be read or the
// history cannot be read or written (the history file is then left as it was).
SuiteValidation validate_suite(const SuiteOptions& options);

} // namespace cvs
