#include "pipeline/metrics/curve_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace cvs {
namespace {

// Whole periods of sin(ωt − phase), so the energy and cross integrals are exact.
std::vector<double> sine_samples(std::size_t n, double periods, double phase, double amplitude = 1.0) {
  std::vector<double> values(n);
  for (std::size_t k = 0; k < n; ++k)
    values[k] = amplitude * std::sin(2.0 * std::numbers::pi * periods * static_cast<double>(k) / static_cast<double>(n - 1) - phase);
  return values;
}

TEST(CurveMetrics, RelativeError) {
  EXPECT_DOUBLE_EQ(relative_error(10.0, 11.0), 0.1);
  EXPECT_DOUBLE_EQ(relative_error(-10.0, -11.0), -0.1);
  EXPECT_DOUBLE_EQ(relative_error(0.0, 0.0), 0.0);
  EXPECT_THROW(relative_error(0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(relative_error(1.0, std::nan("")), std::invalid_argument);
}

// Peaks are the largest |value|: a negative pulse of −50 at 20 ms against −55 at 23 ms, on a
// trend of 5·t (so the peaks are −49.9 and −54.885).
TEST(CurveMetrics, PeakValueAndTimeOfPeakErrors) {
  Signal test, cae;
  for (int k = 0; k <= 1000; ++k) {
    const double t = k * 1e-4;
    test.time.push_back(t);
    cae.time.push_back(t);
    test.values.push_back(-50.0 * std::exp(-std::pow((t - 0.020) / 0.005, 2)) + 5.0 * t);
    cae.values.push_back(-55.0 * std::exp(-std::pow((t - 0.023) / 0.005, 2)) + 5.0 * t);
  }
  const Peak peak = peak_of(test);
  EXPECT_NEAR(peak.time, 0.020, 1e-4);
  EXPECT_NEAR(peak.value, -49.9, 0.01);
  EXPECT_NEAR(peak_value_error(test, cae), 54.885 / 49.9 - 1.0, 1e-4);
  EXPECT_NEAR(time_of_peak_error(test, cae), 0.003, 1e-4 + 1e-12);
  EXPECT_DOUBLE_EQ(peak_value_error(test, test), 0.0);
  EXPECT_DOUBLE_EQ(time_of_peak_error(test, test), 0.0);
  EXPECT_THROW(peak_of(Signal{}), std::invalid_argument);
}

TEST(CurveMetrics, SpragueGeersIdenticalIsZero) {
  const std::vector<double> curve = sine_samples(2001, 3.0, 0.4, 12.0);
  const SpragueGeersErrors e = sprague_geers(curve, curve);
  EXPECT_NEAR(e.magnitude, 0.0, 1e-12);
  EXPECT_NEAR(e.phase, 0.0, 1e-7); // acos near 1 amplifies rounding: acos(1 − ε) ≈ √(2ε)
  EXPECT_NEAR(e.comprehensive, 0.0, 1e-7);
}

// M = √(I_cc/I_mm) − 1 = √1.44 − 1 = 0.2 (not 0.44 as without the square root); P = 0; C = 0.2.
TEST(CurveMetrics, SpragueGeersScaledByOnePointTwo) {
  std::vector<double> test(1500), cae(1500);
  for (std::size_t k = 0; k < test.size(); ++k) {
    test[k] = std::exp(-std::pow((static_cast<double>(k) - 600.0) / 150.0, 2)) - 0.2;
    cae[k] = 1.2 * test[k];
  }
  const SpragueGeersErrors e = sprague_geers(test, cae);
  EXPECT_NEAR(e.magnitude, 0.2, 1e-12);
  EXPECT_NEAR(e.phase, 0.0, 1e-7);
  EXPECT_NEAR(e.comprehensive, 0.2, 1e-7);
}

// sin(ωt) against sin(ωt − φ) over whole periods: I_mc/√(I_mm·I_cc) = cos φ, so P = φ/π, M = 0.
TEST(CurveMetrics, SpragueGeersShiftedSine) {
  for (double phase : {0.3, 1.0, std::numbers::pi / 2.0, 2.5}) {
    const SpragueGeersErrors e = sprague_geers(sine_samples(4001, 5.0, 0.0), sine_samples(4001, 5.0, phase));
    EXPECT_NEAR(e.phase, phase / std::numbers::pi, 1e-9) << "phase " << phase;
    EXPECT_NEAR(e.magnitude, 0.0, 1e-9) << "phase " << phase;
    EXPECT_NEAR(e.comprehensive, std::hypot(e.magnitude, e.phase), 1e-15);
  }
  // Opposite sign: P = 1.
  EXPECT_NEAR(sprague_geers(sine_samples(1001, 2.0, 0.0), sine_samples(1001, 2.0, std::numbers::pi)).phase, 1.0, 1e-7);
}

TEST(CurveMetrics, SpragueGeersZeroCurves) {
  const std::vector<double> zero(100, 0.0), curve = sine_samples(100, 1.0, 0.0);
  const SpragueGeersErrors both = sprague_geers(zero, zero);
  EXPECT_EQ(both.magnitude, 0.0);
  EXPECT_EQ(both.phase, 0.0);
  const SpragueGeersErrors zero_cae = sprague_geers(curve, zero);
  EXPECT_DOUBLE_EQ(zero_cae.magnitude, -1.0);
  EXPECT_DOUBLE_EQ(zero_cae.phase, 0.5);
  EXPECT_THROW(sprague_geers(zero, curve), std::invalid_argument);
  EXPECT_THROW(sprague_geers(curve, std::vector<double>(99, 0.0)), std::invalid_argument);
}

// An offset of 0.1 on a unit sine (peak-to-peak range 2): RMS 0.1, NRMSE 0.05.
TEST(CurveMetrics, NormalizedRmsError) {
  const std::vector<double> test = sine_samples(2001, 4.0, 0.0);
  std::vector<double> cae = test;
  for (double& v : cae) v += 0.1;
  EXPECT_NEAR(normalized_rms_error(test, cae), 0.05, 1e-6);
  EXPECT_DOUBLE_EQ(normalized_rms_error(test, test), 0.0);
  const std::vector<double> constant(10, 3.0);
  EXPECT_DOUBLE_EQ(normalized_rms_error(constant, constant), 0.0);
  EXPECT_THROW(normalized_rms_error(constant, std::vector<double>(10, 4.0)), std::invalid_argument);
  EXPECT_THROW(normalized_rms_error(test, constant), std::invalid_argument);
}

} // namespace
} // namespace cvs
