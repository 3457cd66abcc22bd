#include "pipeline/diagnosis/curve_events.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>

namespace cvs {
namespace {

// Onset threshold, as a fraction of the largest departure from the start value.
constexpr double onset_fraction = 0.05;
// Smallest prominence of a reported peak, as a fraction of max|value|.
constexpr double prominence_fraction = 0.10;

void require_valid_curve(const Signal& curve) {
  if (curve.time.size() != curve.values.size())
    throw std::invalid_argument("curve_events: the curve's time and values differ in size");
  if (curve.time.empty()) throw std::invalid_argument("curve_events: the curve is empty");
  for (std::size_t i = 0; i < curve.time.size(); ++i) {
    if (!std::isfinite(curve.values[i]) || !std::isfinite(curve.time[i]))
      throw std::invalid_argument("curve_events: a time or value is not finite");
    if (i > 0 && !(curve.time[i] > curve.time[i - 1]))
      throw std::invalid_argument("curve_events: the times are not strictly increasing");
  }
}

// Indices of the local maxima of `height`: a sample, or the middle (rounded down) of a flat run of
// equal samples, with a strictly lower sample on each side.
std::vector<std::size_t> local_maxima(const std::vector<double>& height) {
  std::vector<std::size_t> maxima;
  const std::size_t n = height.size();
  std::size_t i = 1;
  while (i + 1 < n) {
    if (height[i] > height[i - 1]) {
      // Walk over a flat run; it is a maximum if the curve then falls.
      std::size_t run_end = i;
      while (run_end + 1 < n && height[run_end + 1] == height[i]) ++run_end;
      if (run_end + 1 < n && height[run_end + 1] < height[i]) maxima.push_back((i + run_end) / 2);
      i = run_end + 1;
    } else {
      ++i;
    }
  }
  return maxima;
}

// Topographic prominence of the peak at `peak`: on each side, the lowest sample before the curve
// rises strictly above the peak (or the record ends); the peak's height above the higher of the two.
double prominence(const std::vector<double>& height, std::size_t peak) {
  const double top = height[peak];
  double left_base = top, right_base = top;
  for (std::size_t j = peak; j-- > 0 && height[j] <= top;) left_base = std::min(left_base, height[j]);
  for (std::size_t j = peak + 1; j < height.size() && height[j] <= top; ++j) right_base = std::min(right_base, height[j]);
  return top - std::max(left_base, right_base);
}

} // namespace

std::vector<CurveEvent> curve_events(const Signal& curve) {
  require_valid_curve(curve);
  const std::vector<double>& values = curve.values;
  const std::size_t n = values.size();
  std::vector<CurveEvent> events;

  // Onset: the first departure from the start value beyond 5 % of the largest one.
  const double start_value = values.front();
  double largest_departure = 0.0;
  for (const double value : values) largest_departure = std::max(largest_departure, std::abs(value - start_value));
  if (largest_departure > 0.0) {
    for (std::size_t i = 0; i < n; ++i) {
      if (std::abs(values[i] - start_value) > onset_fraction * largest_departure) {
        events.push_back({"onset", curve.time[i], values[i]});
        break;
      }
    }
  }

  // Global maximum and minimum (first of equal samples).
  const auto maximum = static_cast<std::size_t>(std::max_element(values.begin(), values.end()) - values.begin());
  const auto minimum = static_cast<std::size_t>(std::min_element(values.begin(), values.end()) - values.begin());
  events.push_back({"maximum", curve.time[maximum], values[maximum]});
  events.push_back({"minimum", curve.time[minimum], values[minimum]});

  // Peaks: local maxima of |value| at least 10 % of max|value| prominent, in time order.
  std::vector<double> magnitude(n);
  std::transform(values.begin(), values.end(), magnitude.begin(), [](double value) { return std::abs(value); });
  const double largest_magnitude = *std::max_element(magnitude.begin(), magnitude.end());
  int peak_number = 0;
  for (const std::size_t peak : local_maxima(magnitude)) {
    if (prominence(magnitude, peak) >= prominence_fraction * largest_magnitude)
      events.push_back({"peak_" + std::to_string(++peak_number), curve.time[peak], values[peak]});
  }
  return events;
}

std::vector<EventTiming> match_events(const Signal& measured, const Signal& simulated) {
  const std::vector<CurveEvent> measured_events = curve_events(measured);
  const std::vector<CurveEvent> simulated_events = curve_events(simulated);
  std::vector<EventTiming> timings;
  for (const CurveEvent& m : measured_events) {
    const auto s = std::find_if(simulated_events.begin(), simulated_events.end(),
                                [&](const CurveEvent& event) { return event.kind == m.kind; });
    if (s == simulated_events.end()) continue;
    timings.push_back({m.kind, m.time, s->time, m.value, s->value, s->time - m.time});
  }
  return timings;
}

} // namespace cvs
