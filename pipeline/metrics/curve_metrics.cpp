#include "pipeline/metrics/curve_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <stdexcept>
#include <string>

namespace cvs {
namespace {

void check_pair(const std::vector<double>& test, const std::vector<double>& cae, const char* what) {
  if (test.empty()) throw std::invalid_argument(std::string(what) + ": empty curves");
  if (test.size() != cae.size())
    throw std::invalid_argument(std::string(what) + ": the test curve has " + std::to_string(test.size()) +
                                " samples and the CAE curve " + std::to_string(cae.size()) +
                                " (put them on a common base first)");
}

// Trapezoid sum of f(k) over the samples, without the factor dt.
template <typename Integrand>
double trapezoid_sum(std::size_t n, Integrand f) {
  if (n == 1) return f(0);
  double sum = 0.5 * (f(0) + f(n - 1));
  for (std::size_t k = 1; k + 1 < n; ++k) sum += f(k);
  return sum;
}

} // namespace

Peak peak_of(const Signal& signal) {
  if (signal.values.empty()) throw std::invalid_argument("peak_of: empty signal");
  if (signal.time.size() != signal.values.size())
    throw std::invalid_argument("peak_of: the signal's time and values differ in size");
  std::size_t peak = 0;
  for (std::size_t k = 1; k < signal.values.size(); ++k)
    if (std::abs(signal.values[k]) > std::abs(signal.values[peak])) peak = k;
  return Peak{signal.time[peak], signal.values[peak]};
}

double relative_error(double reference, double value) {
  if (!std::isfinite(reference) || !std::isfinite(value))
    throw std::invalid_argument("relative_error: a value is not finite");
  if (reference == 0.0) {
    if (value == 0.0) return 0.0;
    throw std::invalid_argument("relative_error: the reference is 0 and the value is not");
  }
  return (value - reference) / std::abs(reference);
}

double peak_value_error(const Signal& test, const Signal& cae) {
  return relative_error(std::abs(peak_of(test).value), std::abs(peak_of(cae).value));
}

double time_of_peak_error(const Signal& test, const Signal& cae) { return peak_of(cae).time - peak_of(test).time; }

SpragueGeersErrors sprague_geers(const std::vector<double>& test, const std::vector<double>& cae) {
  check_pair(test, cae, "sprague_geers");
  // Sprague & Geers (Schwer 2007): I_mm = ∫m², I_cc = ∫c², I_mc = ∫m·c.
  const std::size_t n = test.size();
  const double test_energy = trapezoid_sum(n, [&](std::size_t k) { return test[k] * test[k]; });
  const double cae_energy = trapezoid_sum(n, [&](std::size_t k) { return cae[k] * cae[k]; });
  const double cross = trapezoid_sum(n, [&](std::size_t k) { return test[k] * cae[k]; });
  if (test_energy == 0.0) {
    if (cae_energy == 0.0) return {0.0, 0.0, 0.0};
    throw std::invalid_argument("sprague_geers: the test curve is zero and the CAE curve is not");
  }
  SpragueGeersErrors errors{};
  // Sprague & Geers: M = √(I_cc/I_mm) − 1 (with the square root some implementations omit).
  errors.magnitude = std::sqrt(cae_energy / test_energy) - 1.0;
  // Sprague & Geers: P = acos(I_mc/√(I_mm·I_cc))/π, the argument clamped against rounding.
  errors.phase = cae_energy == 0.0
                     ? 0.5
                     : std::acos(std::clamp(cross / std::sqrt(test_energy * cae_energy), -1.0, 1.0)) / std::numbers::pi;
  // Sprague & Geers: C = √(M² + P²).
  errors.comprehensive = std::hypot(errors.magnitude, errors.phase);
  return errors;
}

double normalized_rms_error(const std::vector<double>& test, const std::vector<double>& cae) {
  check_pair(test, cae, "normalized_rms_error");
  double squared_sum = 0.0;
  for (std::size_t k = 0; k < test.size(); ++k) squared_sum += (cae[k] - test[k]) * (cae[k] - test[k]);
  const double rms = std::sqrt(squared_sum / static_cast<double>(test.size()));
  const auto [minimum, maximum] = std::minmax_element(test.begin(), test.end());
  const double range = *maximum - *minimum;
  if (rms == 0.0) return 0.0;
  if (range == 0.0) throw std::invalid_argument("normalized_rms_error: the test curve is constant (zero range)");
  return rms / range;
}

} // namespace cvs
