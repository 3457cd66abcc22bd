#include "pipeline/signal/cfc_filter.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <stdexcept>

namespace cvs {
namespace {

// Corner factor of SAE J211-1: 2.0775 = (5/3)·(√2 − 1)^(−1/4), the single-pass corner that puts
// the two-pass −3 dB point at 5/3·CFC (ISO 6487 rounds it to 1.25·5/3 = 2.0833).
constexpr double j211_corner_factor = 2.0775;

// Padding duration and minimum sample count at each end; see padding_samples.
constexpr double padding_duration = 0.010;
constexpr std::size_t padding_minimum_samples = 100;

// Padding length: the longer of 100 samples (pyisomme's ISO 6487 path) and 10 ms (pyavia's advice
// for data past each end). 10 ms is five and a half time constants 1/(ζ·ωd) = 1.8 ms of the slowest
// class, CFC 60, so its start-up transient has decayed (e^−5.5 ≈ 0.4 %, of a small start, since
// the odd reflection continues value and slope) before the data begin; the 100-sample floor keeps
// low sampling rates, where 10 ms is only a few samples, padded by many time constants.
std::size_t padding_samples(double sampling_interval) {
  const double samples_for_duration = std::ceil(padding_duration / sampling_interval - 1e-9);
  return std::max(padding_minimum_samples, static_cast<std::size_t>(samples_for_duration));
}

// The odd (point) reflection extension of values about its end samples, at any index: for i < 0,
// e(i) = 2·x[0] − e(−i); for i > n − 1, e(i) = 2·x[n−1] − e(2(n − 1) − i). Repeated reflections
// cover paddings longer than the data. It continues the value and the slope through each end, so
// a straight line extends as itself. Needs n >= 2.
double odd_reflection(const std::vector<double>& values, std::ptrdiff_t index) {
  const auto last = static_cast<std::ptrdiff_t>(values.size()) - 1;
  double offset = 0.0, sign = 1.0;
  while (index < 0 || index > last) {
    if (index < 0) {
      offset += sign * 2.0 * values.front();
      index = -index;
    } else {
      offset += sign * 2.0 * values.back();
      index = 2 * last - index;
    }
    sign = -sign;
  }
  return offset + sign * values[static_cast<std::size_t>(index)];
}

// One pass of the two-pole section over data[0..n), in place, forward or backward. The state
// starts at the DC steady state of the first sample met (x and y histories equal to it; the DC
// gain is exactly 1), as scipy's lfilter_zi does, so a constant passes without a transient.
void two_pole_pass(const CfcCoefficients& c, double* data, std::size_t n, bool forward) {
  if (n == 0) return;
  const std::ptrdiff_t step = forward ? 1 : -1;
  double* sample = forward ? data : data + (n - 1);
  double x1 = *sample, x2 = *sample, y1 = *sample, y2 = *sample;
  for (std::size_t i = 0; i < n; ++i, sample += step) {
    const double x0 = *sample;
    const double y0 = c.a0 * x0 + c.a1 * x1 + c.a2 * x2 + c.b1 * y1 + c.b2 * y2;
    x2 = x1;
    x1 = x0;
    y2 = y1;
    y1 = y0;
    *sample = y0;
  }
}

} // namespace

CfcCoefficients cfc_coefficients(double sampling_interval, double cfc) {
  if (!(sampling_interval > 0.0) || !std::isfinite(sampling_interval))
    throw std::invalid_argument("cfc_filter: the sampling interval must be positive and finite");
  if (!(cfc > 0.0) || !std::isfinite(cfc))
    throw std::invalid_argument("cfc_filter: the CFC must be positive and finite");
  // SAE J211-1: ωd = 2π·CFC·2.0775, ωa = tan(ωd·T/2).
  const double omega_design = 2.0 * std::numbers::pi * cfc * j211_corner_factor;
  const double half_angle = omega_design * sampling_interval / 2.0;
  if (half_angle >= std::numbers::pi / 2.0)
    throw std::invalid_argument("cfc_filter: CFC·T too large, the filter would be unstable (needs CFC·T < 0.24067)");
  const double omega_analog = std::tan(half_angle);
  // SAE J211-1: D = 1 + √2·ωa + ωa², a0 = ωa²/D, b1 = −2(ωa² − 1)/D, b2 = (−1 + √2·ωa − ωa²)/D.
  const double squared = omega_analog * omega_analog;
  const double denominator = 1.0 + std::numbers::sqrt2 * omega_analog + squared;
  CfcCoefficients c{};
  c.a0 = squared / denominator;
  c.a1 = 2.0 * c.a0;
  c.a2 = c.a0;
  c.b1 = -2.0 * (squared - 1.0) / denominator;
  c.b2 = (-1.0 + std::numbers::sqrt2 * omega_analog - squared) / denominator;
  return c;
}

std::vector<double> cfc_filter(const std::vector<double>& values, double sampling_interval, double cfc) {
  const CfcCoefficients coefficients = cfc_coefficients(sampling_interval, cfc);
  const std::size_t n = values.size();
  if (n <= 1) return values;

  // Padded working copy (one allocation per call): reflection, data, reflection.
  const std::size_t padding = padding_samples(sampling_interval);
  std::vector<double> work(n + 2 * padding);
  const auto signed_padding = static_cast<std::ptrdiff_t>(padding);
  for (std::size_t k = 0; k < work.size(); ++k)
    work[k] = odd_reflection(values, static_cast<std::ptrdiff_t>(k) - signed_padding);

  // SAE J211-1: the two-pole section forward, then backward (zero phase, four poles).
  two_pole_pass(coefficients, work.data(), work.size(), true);
  two_pole_pass(coefficients, work.data(), work.size(), false);

  return std::vector<double>(work.begin() + signed_padding, work.begin() + signed_padding + static_cast<std::ptrdiff_t>(n));
}

Signal cfc_filter(const Signal& signal, double cfc) {
  if (signal.time.size() != signal.values.size())
    throw std::invalid_argument("cfc_filter: the signal's time and values differ in size");
  const std::size_t n = signal.time.size();
  if (n <= 1) {
    if (!(cfc > 0.0) || !std::isfinite(cfc)) throw std::invalid_argument("cfc_filter: the CFC must be positive and finite");
    return signal;
  }
  const auto interval = uniform_interval(signal.time, 1e-3);
  if (!interval) throw std::invalid_argument("cfc_filter: the signal is not uniformly sampled (resample it first)");
  return Signal{signal.time, cfc_filter(signal.values, *interval, cfc)};
}

} // namespace cvs
