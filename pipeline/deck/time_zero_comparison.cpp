#include "pipeline/deck/time_zero_comparison.hpp"

namespace cvs {

std::vector<TimeZeroRow> compare_time_zero(const std::vector<PrintedValue>& printed, const Results& results) {
  std::vector<TimeZeroRow> rows;
  for (const PrintedValue& value : printed) {
    const Channel* channel = results.find_channel(value.channel);
    if (!channel || channel->values.empty()) continue;
    rows.push_back({value.channel, value.value, channel->values.front(), value.line});
  }
  return rows;
}

} // namespace cvs
