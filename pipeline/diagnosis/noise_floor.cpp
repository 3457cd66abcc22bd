#include "pipeline/diagnosis/noise_floor.hpp"

#include "pipeline/signal/cfc_filter.hpp"
#include "pipeline/metrics/iso18571.hpp"
#include "pipeline/signal/signal.hpp"
#include "pipeline/parallel_for.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

namespace cvs {
namespace {

// 1/Φ⁻¹(3/4): the median absolute deviation of a Gaussian times this is its σ.
constexpr double mad_to_sigma = 1.4826;
// The class of the high pass (and of the truth proxy) when the data's class allows it.
constexpr double high_pass_cfc = 180.0;
// Frequency points of the midpoint rule for the noise power fraction ρ.
constexpr int response_points = 8192;

double standard_deviation(const std::vector<double>& values) {
  double mean = 0.0;
  for (const double value : values) mean += value;
  mean /= static_cast<double>(values.size());
  double squares = 0.0;
  for (const double value : values) squares += (value - mean) * (value - mean);
  return std::sqrt(squares / static_cast<double>(values.size()));
}

// Two-pass (forward-backward) power response H(ω) = |G(e^{iω})|² of cfc_filter, G the two-pole
// section a0(1 + 2z⁻¹ + z⁻²)/(1 − b1·z⁻¹ − b2·z⁻²).
double two_pass_response(const CfcCoefficients& c, double omega) {
  const std::complex<double> z1 = std::polar(1.0, -omega), z2 = z1 * z1;
  const std::complex<double> g = (c.a0 + c.a1 * z1 + c.a2 * z2) / (1.0 - c.b1 * z1 - c.b2 * z2);
  return std::norm(g);
}

// ρ = ⟨H_d²·(1 − H_h)²⟩ / ⟨H_d²⟩ over ω in (0, π): the fraction of the lab-filtered white noise's
// power that the high pass x − cfc_filter(x, c_h) keeps (both filters zero phase, so real).
double high_pass_noise_fraction(double interval, double data_cfc, double high_cfc) {
  const CfcCoefficients data = cfc_coefficients(interval, data_cfc), high = cfc_coefficients(interval, high_cfc);
  double kept = 0.0, total = 0.0;
  for (int k = 0; k < response_points; ++k) {
    const double omega = std::numbers::pi * (k + 0.5) / response_points;
    const double noise_power = std::pow(two_pass_response(data, omega), 2);
    kept += noise_power * std::pow(1.0 - two_pass_response(high, omega), 2);
    total += noise_power;
  }
  return kept / total;
}

// Gaussian white noise of unit variance: Box–Muller on uniform doubles in (0, 1] made from the top
// 53 bits of std::mt19937_64, whose output sequence the standard fixes.
class WhiteNoise {
public:
  explicit WhiteNoise(unsigned seed) : engine_(seed) {}

  std::vector<double> samples(std::size_t n) {
    std::vector<double> noise(n);
    for (std::size_t i = 0; i < n; i += 2) {
      const double radius = std::sqrt(-2.0 * std::log(uniform())), angle = 2.0 * std::numbers::pi * uniform();
      noise[i] = radius * std::cos(angle);
      if (i + 1 < n) noise[i + 1] = radius * std::sin(angle);
    }
    return noise;
  }

private:
  double uniform() { return (static_cast<double>(engine_() >> 11) + 1.0) * 0x1.0p-53; }
  std::mt19937_64 engine_;
};

} // namespace

NoiseEstimate estimate_noise(const Signal& measured, double data_cfc) {
  const double interval = require_uniform_sampling(measured, 3, recorded_grid_tolerance, "noise estimate");
  cfc_coefficients(interval, data_cfc); // throws for a class the data's sampling cannot hold
  const double high_cfc = std::min(high_pass_cfc, data_cfc / 2.0);

  // High pass: the curve minus its low-passed version.
  const std::vector<double> low = cfc_filter(measured.values, interval, high_cfc);
  std::vector<double> high(measured.values.size());
  for (std::size_t i = 0; i < high.size(); ++i) high[i] = measured.values[i] - low[i];

  // Robust scale of the high-passed noise, then corrected for the noise power the high pass removed.
  const double centre = median(high);
  std::vector<double> deviation(high.size());
  for (std::size_t i = 0; i < high.size(); ++i) deviation[i] = std::abs(high[i] - centre);
  const double high_passed_sigma = mad_to_sigma * median(deviation);
  return {high_passed_sigma / std::sqrt(high_pass_noise_fraction(interval, data_cfc, high_cfc)), 0.0};
}

NoiseFloor noise_floor_rating(const Signal& measured, double data_cfc, unsigned seed, int realizations, int threads) {
  if (realizations < 1) throw std::invalid_argument("noise_floor_rating: realizations must be at least 1");
  const double sigma = estimate_noise(measured, data_cfc).sigma;
  const double interval = require_uniform_sampling(measured, 3, recorded_grid_tolerance, "noise estimate");
  const std::size_t n = measured.values.size();

  // Proxy of the truth, and its version through the lab's filter (by linearity, cfc_filter(p + a·w)
  // = cfc_filter(p) + a·cfc_filter(w)).
  const std::vector<double> proxy = cfc_filter(measured.values, interval, std::min(high_pass_cfc, data_cfc));
  const std::vector<double> filtered_proxy = cfc_filter(proxy, interval, data_cfc);

  // The noisy copies in sequence (the noise stream is one), then one rating per copy on `threads`.
  WhiteNoise white_noise(seed);
  std::vector<std::vector<double>> copies;
  for (int r = 0; r < realizations; ++r) {
    const std::vector<double> filtered_noise = cfc_filter(white_noise.samples(n), interval, data_cfc);
    const double scale = sigma / standard_deviation(filtered_noise);
    std::vector<double> copy(n);
    for (std::size_t i = 0; i < n; ++i) copy[i] = filtered_proxy[i] + scale * filtered_noise[i];
    copies.push_back(std::move(copy));
  }
  std::vector<double> ratings(copies.size());
  parallel_for(copies.size(), threads, [&](std::size_t r) { ratings[r] = iso18571_rating(copies[r], proxy).overall; });

  // Mean and sample standard deviation of the ratings.
  double mean = 0.0;
  for (const double rating : ratings) mean += rating;
  mean /= static_cast<double>(realizations);
  double squares = 0.0;
  for (const double rating : ratings) squares += (rating - mean) * (rating - mean);
  const double spread = realizations > 1 ? std::sqrt(squares / static_cast<double>(realizations - 1)) : 0.0;
  return {mean, spread, sigma, realizations};
}

} // namespace cvs
