#include "pipeline/comparison/curve_residual.hpp"
#include "pipeline/metrics/iso18571.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace cvs {

namespace {

using Sample = std::pair<double, double>; // time, value

// The samples with a finite time and value, ordered by time.
std::vector<Sample> finite_samples(const Signal& signal) {
  std::vector<Sample> samples;
  const std::size_t count = std::min(signal.time.size(), signal.values.size());
  for (std::size_t k = 0; k < count; ++k)
    if (std::isfinite(signal.time[k]) && std::isfinite(signal.values[k])) samples.emplace_back(signal.time[k], signal.values[k]);
  std::stable_sort(samples.begin(), samples.end(), [](const Sample& a, const Sample& b) { return a.first < b.first; });
  return samples;
}

} // namespace

Signal residual_at_measured_times(const Signal& measured, const Signal& simulated) {
  const std::vector<Sample> test = finite_samples(measured), cae = finite_samples(simulated);
  Signal residual;
  if (cae.empty()) return residual;
  std::size_t j = 0;
  for (const auto& [t, m] : test) {
    if (t < cae.front().first || t > cae.back().first) continue;
    while (j + 1 < cae.size() && cae[j + 1].first < t) ++j;
    double s = cae[j].second;
    if (j + 1 < cae.size() && cae[j].first < t) {
      const auto& [t0, s0] = cae[j];
      const auto& [t1, s1] = cae[j + 1];
      s = t1 > t0 ? s0 + (s1 - s0) * (t - t0) / (t1 - t0) : s1;
    }
    residual.time.push_back(t);
    residual.values.push_back(s - m);
  }
  return residual;
}

void add_residual_and_corridors(CurveComparison& comparison) {
  comparison.residual = residual_at_measured_times(comparison.measured, comparison.simulated);
  double peak = 0.0;
  for (const auto& sample : finite_samples(comparison.measured)) peak = std::max(peak, std::abs(sample.second));
  comparison.inner_corridor = iso18571_inner_corridor_fraction * peak;
  comparison.outer_corridor = iso18571_outer_corridor_fraction * peak;
}

} // namespace cvs
