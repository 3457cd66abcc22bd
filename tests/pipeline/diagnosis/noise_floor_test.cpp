#include "pipeline/diagnosis/noise_floor.hpp"

#include "pipeline/signal/cfc_filter.hpp"
#include "tests/pipeline/signal_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace cvs {
namespace {

using namespace signal_test;

constexpr std::size_t default_samples = 2001; // 0.2 s, unless a test asks for more

// A half-sine pulse of 100 (say m/s²) and `duration` s from 20 ms, over `samples` samples (0.2 s by default).
std::vector<double> half_sine_values(double duration, std::size_t samples = default_samples) {
  std::vector<double> values(samples, 0.0);
  for (std::size_t k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) * interval - 0.02;
    if (t > 0.0 && t < duration) values[k] = 100.0 * std::sin(std::numbers::pi * t / duration);
  }
  return values;
}

double standard_deviation(const std::vector<double>& values) {
  double mean = 0.0, squares = 0.0;
  for (const double value : values) mean += value;
  mean /= static_cast<double>(values.size());
  for (const double value : values) squares += (value - mean) * (value - mean);
  return std::sqrt(squares / static_cast<double>(values.size()));
}

// A lab's measurement: the pulse plus white noise of σw, filtered at data_cfc; returns the data and
// the σ of the noise in it (the filtered noise alone), the truth the estimate must recover.
struct LabData {
  Signal measured;
  double noise_sigma;
};
LabData lab_data(double duration, double white_sigma, double data_cfc, std::size_t samples = default_samples) {
  std::vector<double> noise = white_noise(samples, 42);
  for (double& value : noise) value *= white_sigma;
  const std::vector<double> filtered_noise = cfc_filter(noise, interval, data_cfc);
  const std::vector<double> filtered_pulse = cfc_filter(half_sine_values(duration, samples), interval, data_cfc);
  std::vector<double> data(samples);
  for (std::size_t k = 0; k < samples; ++k) data[k] = filtered_pulse[k] + filtered_noise[k];
  return {on_time_base(data), standard_deviation(filtered_noise)};
}

TEST(NoiseFloor, RecoversTheSigmaOfKnownWhiteNoiseAfterCfc1000) {
  for (const double white_sigma : {0.5, 2.0, 8.0}) {
    const LabData lab = lab_data(0.06, white_sigma, 1000.0);
    const NoiseEstimate estimate = estimate_noise(lab.measured, 1000.0);
    EXPECT_NEAR(estimate.sigma, lab.noise_sigma, 0.15 * lab.noise_sigma) << "white σ " << white_sigma;
    EXPECT_EQ(estimate.offset_hint, 0.0);
  }
}

// Data at CFC 600 keep the high pass at CFC 180; data at CFC 60 use one at CFC 30, which keeps
// the noise between about 50 and 100 Hz: a band so narrow that 0.2 s hold only some 40 independent
// noise samples, so that case takes a 1 s record.
TEST(NoiseFloor, RecoversTheSigmaOfNoiseFilteredAtLowerClasses) {
  const LabData at_600 = lab_data(0.06, 2.0, 600.0);
  EXPECT_NEAR(estimate_noise(at_600.measured, 600.0).sigma, at_600.noise_sigma, 0.15 * at_600.noise_sigma);
  const LabData at_60 = lab_data(0.15, 2.0, 60.0, 10001);
  EXPECT_NEAR(estimate_noise(at_60.measured, 60.0).sigma, at_60.noise_sigma, 0.15 * at_60.noise_sigma);
}

// Without noise only the pulse's corners leak through the high pass, and the median ignores them.
TEST(NoiseFloor, ANoiseFreePulseHasANearZeroSigma) {
  const Signal clean = on_time_base(cfc_filter(half_sine_values(0.06), interval, 1000.0));
  EXPECT_LT(estimate_noise(clean, 1000.0).sigma, 1e-3);
}

TEST(NoiseFloor, RatingIsNearOneForTinyNoise) {
  const LabData lab = lab_data(0.06, 0.01, 1000.0);
  const NoiseFloor floor = noise_floor_rating(lab.measured, 1000.0);
  EXPECT_GT(floor.rating, 0.98);
  EXPECT_LE(floor.rating, 1.0);
  EXPECT_EQ(floor.realizations, 8);
  EXPECT_GE(floor.spread, 0.0);
  EXPECT_LT(floor.spread, 0.01);
}

TEST(NoiseFloor, RatingDecreasesAsNoiseGrows) {
  double previous_rating = 1.0, previous_sigma = 0.0;
  for (const double white_sigma : {0.5, 2.0, 8.0, 32.0}) {
    const NoiseFloor floor = noise_floor_rating(lab_data(0.06, white_sigma, 1000.0).measured, 1000.0, 1, 4);
    EXPECT_LT(floor.rating, previous_rating) << "white σ " << white_sigma;
    EXPECT_GT(floor.sigma, previous_sigma) << "white σ " << white_sigma;
    previous_rating = floor.rating;
    previous_sigma = floor.sigma;
  }
  EXPECT_LT(previous_rating, 0.8);
}

// The same seed gives the same numbers; another seed, other copies but a rating within the spread.
TEST(NoiseFloor, RatingIsDeterministicForASeed) {
  const Signal measured = lab_data(0.06, 4.0, 1000.0).measured;
  const NoiseFloor first = noise_floor_rating(measured, 1000.0, 3, 4);
  const NoiseFloor again = noise_floor_rating(measured, 1000.0, 3, 4);
  const NoiseFloor other = noise_floor_rating(measured, 1000.0, 4, 4);
  EXPECT_EQ(first.rating, again.rating);
  EXPECT_EQ(first.spread, again.spread);
  EXPECT_NE(first.rating, other.rating);
  EXPECT_NEAR(first.rating, other.rating, 4.0 * (first.spread + other.spread) + 1e-3);
  EXPECT_EQ(first.sigma, other.sigma);
}

TEST(NoiseFloor, RejectsBadInput) {
  const Signal measured = lab_data(0.06, 1.0, 1000.0).measured;
  EXPECT_THROW(noise_floor_rating(measured, 1000.0, 1, 0), std::invalid_argument);
  EXPECT_THROW(estimate_noise(Signal{}), std::invalid_argument);
  EXPECT_THROW(estimate_noise(measured, -1.0), std::invalid_argument);
  EXPECT_THROW(estimate_noise(measured, 5000.0), std::invalid_argument); // beyond what 10 kHz can hold
  Signal uneven = measured;
  uneven.time[100] += 0.4 * interval;
  EXPECT_THROW(estimate_noise(uneven), std::invalid_argument);
}

} // namespace
} // namespace cvs
