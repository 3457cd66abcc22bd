#include "pipeline/case/scalar_requests.hpp"

#include <algorithm>
#include <stdexcept>

namespace cvs {

const std::vector<std::string>& scalar_statistic_names() {
  static const std::vector<std::string> names{"min", "max", "value_at", "time_of_min", "time_of_max", "frequency",
                                              "peak_ratio", "hic", "hic15", "hic36", "severity_index"};
  return names;
}

ScalarRequest::Statistic scalar_statistic(const std::string& name) {
  const auto& names = scalar_statistic_names();
  const auto found = std::find(names.begin(), names.end(), name);
  if (found == names.end()) throw std::invalid_argument("unknown scalar statistic \"" + name + "\"");
  return static_cast<ScalarRequest::Statistic>(found - names.begin());
}

const std::string& scalar_statistic_name(ScalarRequest::Statistic statistic) {
  return scalar_statistic_names()[static_cast<std::size_t>(statistic)];
}

} // namespace cvs
