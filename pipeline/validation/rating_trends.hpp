// The trend of every comparison for the report's trend plots: the history's ratings grouped by
// history_key(case, comparison), each group in the history's (chronological) order.
#pragma once

#include "pipeline/validation/correlation_history.hpp"
#include "pipeline/validation/history_point.hpp"

#include <map>
#include <string>
#include <vector>

namespace cvs {

std::map<std::string, std::vector<HistoryPoint>> rating_trends(const std::vector<HistoryRow>& history);

} // namespace cvs
