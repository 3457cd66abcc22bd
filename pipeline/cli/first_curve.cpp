#include "pipeline/cli/first_curve.hpp"

#include "pipeline/measured/measured_csv.hpp"
#include "pipeline/metrics/curve_score.hpp"

#include <stdexcept>

namespace cvs {

FirstCurve read_first_curve(const std::string& file) {
  const MeasuredDataset dataset = read_measured_csv(file);
  if (dataset.channels.empty()) throw std::runtime_error(file + ": no value column");
  const MeasuredChannel& channel = dataset.channels.front();
  FirstCurve first;
  first.unit = channel.unit;
  first.known = find_measured_unit(channel.unit);
  first.si_per_unit = first.known ? first.known->si_per_unit : 1.0;
  first.curve = signal_of(channel);
  return first;
}

} // namespace cvs
