#include "pipeline/metrics/replicate_corridor.hpp"

#include "pipeline/metrics/iso18571.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace cvs {

ReplicateCorridor replicate_corridor(const std::vector<Signal>& tests, double interval) {
  if (tests.size() < 2)
    throw std::invalid_argument("replicate corridor: " + std::to_string(tests.size()) + " test(s); a corridor needs two or more");
  // The range every test covers.
  double start = -std::numeric_limits<double>::infinity(), end = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < tests.size(); ++i) {
    const Signal& test = tests[i];
    if (test.time.size() < 2 || test.time.size() != test.values.size())
      throw std::invalid_argument("replicate corridor: test " + std::to_string(i + 1) + " has fewer than two samples");
    start = std::max(start, test.time.front());
    end = std::min(end, test.time.back());
  }
  if (!(end > start)) throw std::invalid_argument("replicate corridor: the tests share no time range");

  ReplicateCorridor corridor;
  for (const Signal& test : tests) corridor.tests.push_back(resample(test, start, end, interval));
  const std::size_t samples = corridor.tests.front().time.size();
  corridor.mean.time = corridor.tests.front().time;
  corridor.mean.values.assign(samples, 0.0);
  corridor.spread.assign(samples, 0.0);
  std::vector<double> at_time(tests.size());
  for (std::size_t k = 0; k < samples; ++k) {
    for (std::size_t i = 0; i < tests.size(); ++i) at_time[i] = corridor.tests[i].values[k];
    const auto [mean, deviation] = mean_and_sample_deviation(at_time);
    if (!std::isfinite(mean) || !std::isfinite(deviation))
      throw std::invalid_argument("replicate corridor: a test has a non-finite value near t = " + std::to_string(corridor.mean.time[k]) + " s");
    corridor.mean.values[k] = mean;
    corridor.spread[k] = deviation;
  }
  return corridor;
}

std::pair<double, double> mean_and_sample_deviation(const std::vector<double>& values) {
  const double count = static_cast<double>(values.size());
  double sum = 0.0, squares = 0.0;
  for (double value : values) sum += value;
  const double mean = sum / count;
  for (double value : values) squares += (value - mean) * (value - mean);
  return {mean, std::sqrt(squares / (count - 1.0))};
}

double spread_corridor_rating(const std::vector<double>& mean, const std::vector<double>& spread,
                              const std::vector<double>& cae) {
  const std::size_t n = mean.size();
  if (n == 0 || spread.size() != n || cae.size() != n)
    throw std::invalid_argument("spread corridor rating: the mean, spread and simulated curves must have one non-zero length");
  double peak = 0.0;
  for (double value : mean) peak = std::max(peak, std::abs(value));
  double sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double difference = std::abs(cae[k] - mean[k]);
    const double inner = iso18571_inner_corridor_fraction * peak + spread[k];
    const double outer = iso18571_outer_corridor_fraction * peak + spread[k];
    // A curve with no width about it (zero mean, zero spread) is inside only where equal.
    if (outer == 0.0)
      sum += difference == 0.0 ? 1.0 : 0.0;
    else if (difference < inner)
      sum += 1.0;
    else if (difference <= outer && outer > inner)
      sum += std::pow((outer - difference) / (outer - inner), 2.0);
  }
  return sum / static_cast<double>(n);
}

} // namespace cvs
