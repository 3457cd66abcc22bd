#include "pipeline/signal/signal.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace cvs {
namespace {

void check_signal(const Signal& signal) {
  if (signal.time.empty()) throw std::invalid_argument("signal: no samples");
  if (signal.time.size() != signal.values.size())
    throw std::invalid_argument("signal: " + std::to_string(signal.time.size()) + " times but " +
                                std::to_string(signal.values.size()) + " values");
  for (std::size_t i = 0; i < signal.time.size(); ++i) {
    if (!std::isfinite(signal.time[i])) throw std::invalid_argument("signal: a time is not finite");
    if (i > 0 && !(signal.time[i] > signal.time[i - 1]))
      throw std::invalid_argument("signal: times are not strictly increasing at sample " + std::to_string(i));
  }
}

} // namespace

double median(std::vector<double> values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  if (values.size() % 2 == 1) return *middle;
  return 0.5 * (*middle + *std::max_element(values.begin(), middle));
}

std::optional<double> uniform_interval(const std::vector<double>& time, double tolerance) {
  if (time.size() < 2) return std::nullopt;
  const double first = time.front();
  const double interval = (time.back() - first) / static_cast<double>(time.size() - 1);
  if (!std::isfinite(first) || !std::isfinite(interval) || !(interval > 0.0)) return std::nullopt;
  for (std::size_t i = 0; i < time.size(); ++i)
    if (!(std::abs(time[i] - (first + static_cast<double>(i) * interval)) <= tolerance * interval)) return std::nullopt;
  return interval;
}

double require_uniform_sampling(const Signal& signal, std::size_t minimum_samples, double tolerance, const std::string& what) {
  const std::size_t n = signal.time.size();
  if (n != signal.values.size()) throw std::invalid_argument(what + ": the time and values differ in size");
  if (n < minimum_samples) throw std::invalid_argument(what + ": needs at least " + std::to_string(minimum_samples) + " samples");
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(signal.values[i])) throw std::invalid_argument(what + ": a value is not finite");
  const auto interval = uniform_interval(signal.time, tolerance);
  if (!interval) throw std::invalid_argument(what + ": the signal is not uniformly sampled (resample it first)");
  return *interval;
}

Signal resample(const Signal& signal, double start, double end, double interval) {
  check_signal(signal);
  if (!(interval > 0.0) || !std::isfinite(interval))
    throw std::invalid_argument("resample: the interval must be positive and finite");
  if (!std::isfinite(start) || !std::isfinite(end) || end < start)
    throw std::invalid_argument("resample: the end must not precede the start");

  // Grid points within this distance of an end are rounding artefacts of start + k·interval.
  const double tolerance = 1e-6 * interval;
  const double first_time = signal.time.front(), last_time = signal.time.back();
  const auto count = static_cast<std::size_t>(std::floor((end - start) / interval + 1e-9)) + 1;
  const double last_grid_time = start + static_cast<double>(count - 1) * interval;
  if (start < first_time - tolerance || last_grid_time > last_time + tolerance)
    throw std::invalid_argument("resample: the grid reaches outside the signal's time range");

  Signal result;
  result.time.resize(count);
  result.values.resize(count);
  // Linear interpolation, walking the segments once since the grid increases.
  std::size_t segment = 0; // time[segment] <= t < time[segment + 1], or the last sample
  const std::size_t last = signal.time.size() - 1;
  for (std::size_t k = 0; k < count; ++k) {
    const double t = start + static_cast<double>(k) * interval;
    result.time[k] = t;
    if (t <= first_time) {
      result.values[k] = signal.values.front();
      continue;
    }
    if (t >= last_time) {
      result.values[k] = signal.values.back();
      continue;
    }
    while (segment + 1 < last && signal.time[segment + 1] <= t) ++segment;
    const double t0 = signal.time[segment], t1 = signal.time[segment + 1];
    const double fraction = (t - t0) / (t1 - t0);
    result.values[k] = signal.values[segment] + fraction * (signal.values[segment + 1] - signal.values[segment]);
  }
  return result;
}

Signal common_base(const Signal& signal, const Signal& other, double interval) {
  check_signal(signal);
  check_signal(other);
  const double start = std::max(signal.time.front(), other.time.front());
  const double end = std::min(signal.time.back(), other.time.back());
  if (end < start) throw std::invalid_argument("common_base: the two curves share no time range");
  return resample(signal, start, end, interval);
}

std::pair<Signal, Signal> on_common_base(const Signal& test, const Signal& cae, double interval) {
  return {common_base(test, cae, interval), common_base(cae, test, interval)};
}

Signal shift_in_time(const Signal& signal, double offset) {
  Signal shifted = signal;
  for (double& t : shifted.time) t += offset;
  return shifted;
}

Signal interpolated_at(const Signal& signal, const std::vector<double>& times) {
  constexpr double end_tolerance = 1e-9; // s
  Signal sampled;
  sampled.time = times;
  sampled.values.reserve(times.size());
  for (const double t : times) {
    if (signal.time.empty() || t < signal.time.front() - end_tolerance || t > signal.time.back() + end_tolerance) {
      sampled.values.push_back(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    const auto after = std::upper_bound(signal.time.begin(), signal.time.end(), t);
    if (after == signal.time.begin()) {
      sampled.values.push_back(signal.values.front());
      continue;
    }
    if (after == signal.time.end()) {
      sampled.values.push_back(signal.values.back());
      continue;
    }
    const auto k = static_cast<std::size_t>(after - signal.time.begin());
    const double t0 = signal.time[k - 1], t1 = signal.time[k];
    const double v0 = signal.values[k - 1], v1 = signal.values[k];
    sampled.values.push_back(v0 + (v1 - v0) * (t - t0) / (t1 - t0));
  }
  return sampled;
}

} // namespace cvs
