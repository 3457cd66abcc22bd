#include "pipeline/signal/cfc_filter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace cvs {
namespace {

// Gain (dB) of the two-pass filter at `frequency`: a sinusoid of about 40 periods (at least 0.2 s)
// is filtered and its amplitude measured over the middle half. For a sampled sinusoid y,
// y[k]² + ((y[k+1] − y[k−1])/(2·sin ωT))² is exactly the amplitude squared at every sample.
double gain_in_decibels(double cfc, double sampling_interval, double frequency) {
  const double duration = std::max(0.2, 40.0 / frequency);
  const auto n = static_cast<std::size_t>(duration / sampling_interval);
  const double omega = 2.0 * std::numbers::pi * frequency;
  std::vector<double> input(n);
  for (std::size_t k = 0; k < n; ++k) input[k] = std::sin(omega * static_cast<double>(k) * sampling_interval);
  const std::vector<double> output = cfc_filter(input, sampling_interval, cfc);
  const double quadrature = 2.0 * std::sin(omega * sampling_interval);
  double squared_amplitude = 0.0;
  std::size_t count = 0;
  for (std::size_t k = n / 4; k < 3 * n / 4; ++k, ++count) {
    const double derivative = (output[k + 1] - output[k - 1]) / quadrature;
    squared_amplitude += output[k] * output[k] + derivative * derivative;
  }
  return 10.0 * std::log10(squared_amplitude / static_cast<double>(count));
}

// Frequency (Hz) where the two-pass gain crosses −3.0103 dB (half power), by bisection on [CFC, 3·CFC].
double half_power_frequency(double cfc, double sampling_interval) {
  const double half_power = 10.0 * std::log10(0.5);
  double low = cfc, high = 3.0 * cfc;
  for (int iteration = 0; iteration < 30; ++iteration) {
    const double middle = 0.5 * (low + high);
    (gain_in_decibels(cfc, sampling_interval, middle) > half_power ? low : high) = middle;
  }
  return 0.5 * (low + high);
}

// The coefficient table of the notes (section 3), computed with the J211 factor at T = 1e-4 s.
TEST(CfcFilter, CoefficientsAt10kHzMatchTheTable) {
  struct Row {
    double cfc, a0, b1, b2;
  };
  const Row table[] = {{60, 1.45237e-3, 1.889343, -0.895153},
                       {180, 1.17963e-2, 1.670117, -0.717303},
                       {600, 9.71846e-2, 0.945574, -0.334313},
                       {1000, 0.219231, 0.311897, -0.188822}};
  for (const Row& row : table) {
    const CfcCoefficients c = cfc_coefficients(1e-4, row.cfc);
    // Five significant digits.
    EXPECT_NEAR(c.a0, row.a0, 5e-5 * row.a0) << "CFC " << row.cfc;
    EXPECT_NEAR(c.b1, row.b1, 5e-5 * std::abs(row.b1)) << "CFC " << row.cfc;
    EXPECT_NEAR(c.b2, row.b2, 5e-5 * std::abs(row.b2)) << "CFC " << row.cfc;
    EXPECT_DOUBLE_EQ(c.a1, 2.0 * c.a0);
    EXPECT_DOUBLE_EQ(c.a2, c.a0);
    // Unit gain at DC: (a0 + a1 + a2)/(1 − b1 − b2) = 1.
    EXPECT_NEAR((c.a0 + c.a1 + c.a2) / (1.0 - c.b1 - c.b2), 1.0, 1e-12);
  }
}

// SAE J211-1's corridor: flat within ±0.5 dB up to CFC, −3 dB at 5/3·CFC. The classes are tested
// where CFC·T is small (60 and 180 at 10 kHz, 600 and 1000 at 100 kHz); the bilinear warping
// moves the two-pass −3 dB point up as CFC·T grows (next test).
TEST(CfcFilter, HalfPowerAtFiveThirdsCfcAndFlatPassBand) {
  struct Case {
    double cfc, sampling_interval;
  };
  for (const Case c : {Case{60, 1e-4}, Case{180, 1e-4}, Case{600, 1e-5}, Case{1000, 1e-5}}) {
    for (double fraction : {0.1, 0.25, 0.5, 0.75, 1.0}) {
      const double gain = gain_in_decibels(c.cfc, c.sampling_interval, fraction * c.cfc);
      EXPECT_LE(std::abs(gain), 0.5) << "CFC " << c.cfc << " at " << fraction << "·CFC";
    }
    const double corner = half_power_frequency(c.cfc, c.sampling_interval);
    EXPECT_NEAR(corner / (5.0 / 3.0 * c.cfc), 1.0, 0.02) << "CFC " << c.cfc << ": −3 dB at " << corner << " Hz";
    // Four poles: −24 dB per octave above the corner, so well below −20 dB at 4·CFC.
    EXPECT_LT(gain_in_decibels(c.cfc, c.sampling_interval, 4.0 * c.cfc), -20.0) << "CFC " << c.cfc;
  }
}

// At CFC 1000 and 10 kHz the design keeps the single-pass corner at 2.0775·CFC in warped
// frequency, so the two-pass −3 dB point is where tan(πfT) = (√2 − 1)^(1/4)·tan(π·2.0775·CFC·T):
// 1751 Hz, 5 % above 5/3·CFC. The pass band is still flat.
TEST(CfcFilter, Cfc1000At10kHzHalfPowerFollowsTheWarpedDesign) {
  const double sampling_interval = 1e-4, cfc = 1000.0;
  const double expected = std::atan(std::pow(std::numbers::sqrt2 - 1.0, 0.25) *
                                    std::tan(std::numbers::pi * 2.0775 * cfc * sampling_interval)) /
                          (std::numbers::pi * sampling_interval);
  EXPECT_NEAR(expected, 1751.0, 1.0);
  EXPECT_NEAR(half_power_frequency(cfc, sampling_interval), expected, 0.002 * expected);
  EXPECT_LE(std::abs(gain_in_decibels(cfc, sampling_interval, cfc)), 0.5);
}

// Zero phase: a symmetric pulse keeps its peak time (to within one sample) and its symmetry.
TEST(CfcFilter, SymmetricPulsesKeepTheirPeakTime) {
  const double sampling_interval = 1e-4;
  const std::size_t n = 2001, centre = 700; // peak off the middle, so the ends are not symmetric
  std::vector<double> gaussian(n, 0.0), half_sine(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = (static_cast<double>(k) - static_cast<double>(centre)) * sampling_interval;
    gaussian[k] = std::exp(-0.5 * (t / 0.002) * (t / 0.002));
    if (std::abs(t) <= 0.005) half_sine[k] = std::cos(std::numbers::pi * t / 0.010); // 10 ms half sine
  }
  for (double cfc : {60.0, 180.0, 600.0, 1000.0}) {
    for (const std::vector<double>* pulse : {&gaussian, &half_sine}) {
      const std::vector<double> filtered = cfc_filter(*pulse, sampling_interval, cfc);
      const auto peak = static_cast<std::size_t>(std::max_element(filtered.begin(), filtered.end()) - filtered.begin());
      EXPECT_LE(std::abs(static_cast<double>(peak) - static_cast<double>(centre)), 1.0) << "CFC " << cfc;
      EXPECT_NEAR(filtered[centre - 50], filtered[centre + 50], 1e-3) << "CFC " << cfc;
    }
  }
}

// A constant passes unchanged at every sample, the ends included (padding and steady-state start).
TEST(CfcFilter, ConstantPassesUnchanged) {
  for (std::size_t n : {1u, 2u, 10u, 150u, 3001u}) {
    const std::vector<double> constant(n, 7.25);
    for (double cfc : {60.0, 180.0, 600.0, 1000.0}) {
      const std::vector<double> filtered = cfc_filter(constant, 1e-4, cfc);
      ASSERT_EQ(filtered.size(), n);
      for (double v : filtered) EXPECT_NEAR(v, 7.25, 1e-12) << "n " << n << ", CFC " << cfc;
    }
  }
}

// The odd reflection extends a straight line as itself, so a ramp keeps its ends: no droop
// towards zero and no ringing (pyisomme's SAE path leaves its end samples at 0).
TEST(CfcFilter, RampKeepsItsEnds) {
  const std::size_t n = 1001;
  std::vector<double> ramp(n);
  for (std::size_t k = 0; k < n; ++k) ramp[k] = 3.0 + 0.01 * static_cast<double>(k);
  for (double cfc : {60.0, 180.0, 600.0, 1000.0}) {
    const std::vector<double> filtered = cfc_filter(ramp, 1e-4, cfc);
    double worst = 0.0;
    for (std::size_t k = 0; k < n; ++k) worst = std::max(worst, std::abs(filtered[k] - ramp[k]));
    EXPECT_LT(worst, 1e-3 * (ramp.back() - ramp.front())) << "CFC " << cfc;
  }
}

TEST(CfcFilter, SignalOverloadUsesTheSamplingInterval) {
  Signal signal;
  for (int k = 0; k < 500; ++k) {
    signal.time.push_back(0.02 + 1e-4 * k);
    signal.values.push_back(std::sin(2.0 * std::numbers::pi * 1500.0 * 1e-4 * k));
  }
  const Signal filtered = cfc_filter(signal, 180.0);
  EXPECT_EQ(filtered.time, signal.time);
  EXPECT_EQ(filtered.values, cfc_filter(signal.values, 1e-4, 180.0));
  signal.time[250] += 3e-5;
  EXPECT_THROW(cfc_filter(signal, 180.0), std::invalid_argument);
}

// ωd·T/2 ≥ π/2 (CFC·T ≥ 0.24067, the corner 2.0775·CFC at Nyquist) would make tan negative and
// the filter unstable.
TEST(CfcFilter, RejectsUnstableAndInvalidSettings) {
  EXPECT_THROW(cfc_coefficients(1e-3, 1000.0), std::invalid_argument);   // CFC 1000 at 1 kHz
  EXPECT_THROW(cfc_coefficients(2.5e-4, 1000.0), std::invalid_argument);  // 4 kHz: CFC·T = 0.25
  EXPECT_NO_THROW(cfc_coefficients(2.4e-4, 1000.0));                     // 4.17 kHz: CFC·T = 0.24
  EXPECT_THROW(cfc_coefficients(1e-4, 0.0), std::invalid_argument);
  EXPECT_THROW(cfc_coefficients(1e-4, -60.0), std::invalid_argument);
  EXPECT_THROW(cfc_coefficients(0.0, 60.0), std::invalid_argument);
  EXPECT_THROW(cfc_filter(std::vector<double>{1.0, 2.0}, 1e-3, 1000.0), std::invalid_argument);
  // Any positive class is accepted, e.g. CFC 20 (ISO-MME filter code L).
  EXPECT_NO_THROW(cfc_coefficients(1e-4, 20.0));
}

} // namespace
} // namespace cvs
