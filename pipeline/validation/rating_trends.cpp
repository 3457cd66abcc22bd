#include "pipeline/validation/rating_trends.hpp"

namespace cvs {

std::map<std::string, std::vector<HistoryPoint>> rating_trends(const std::vector<HistoryRow>& history) {
  std::map<std::string, std::vector<HistoryPoint>> trends;
  for (const auto& row : history)
    trends[history_key(row.case_name, row.comparison)].push_back({row.code_version, row.created_utc, row.overall});
  return trends;
}

} // namespace cvs
