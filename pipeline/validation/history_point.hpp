// One earlier rating of a compared channel, for the report's trend plots: which code produced it,
// when, and its ISO/TS 18571 overall rating. The report takes a history per "case/channel".
#pragma once

#include <string>

namespace cvs {

struct HistoryPoint {
  std::string code_version; // `git describe` of the run, e.g. "v0.3-12-gabc1234"
  std::string created_utc;  // ISO 8601, e.g. "2024-05-01T12:00:00Z"
  double overall = 0.0;     // ISO/TS 18571 overall rating R in [0, 1]; NaN when not rated
};

// The key of a channel's history in write_html_report's map: "<case>/<channel>".
inline std::string history_key(const std::string& case_name, const std::string& channel) {
  return case_name + "/" + channel;
}

} // namespace cvs
