// The correlation history: one row per validation run, case and comparison, in a tracked,
// diff-friendly tab-separated file, so that a change to the model or the code shows as a rating
// that rose or fell (and a reviewer sees it in the diff).
#pragma once

#include "pipeline/comparison/case_validation.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace cvs {

struct HistoryRow {
  std::string created_utc;
  std::string code_version;
  std::string case_name;
  std::string case_sha256;
  std::string effects;     // enabled effects, comma separated ("" for none)
  std::string comparison;  // channel, or "scalar:<name>"
  double overall = 0.0;    // ISO/TS 18571 R for curves, 1 - |relative error| (floored at 0) for scalars
  double corridor = 0.0, phase = 0.0, magnitude = 0.0, slope = 0.0;
  std::string grade;
  double peak_error = 0.0;
  double time_of_peak_error = 0.0;
};

std::vector<HistoryRow> history_rows(const CaseValidation& validation, const std::string& created_utc);

std::vector<HistoryRow> read_history(const std::filesystem::path& file); // empty if the file does not exist
void append_history(const std::filesystem::path& file, const std::vector<HistoryRow>& rows); // atomic

// A rating that fell by more than `threshold` since the previous version (of the code or of the
// case) of the same case and comparison: what `cvs validate --check` reports.
struct RatingDrop {
  std::string case_name, comparison, previous_version, version;
  double previous = 0.0, now = 0.0;
};
std::vector<RatingDrop> rating_drops(const std::vector<HistoryRow>& history, double threshold);

} // namespace cvs
