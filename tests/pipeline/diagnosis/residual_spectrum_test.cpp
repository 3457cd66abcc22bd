#include "pipeline/diagnosis/residual_spectrum.hpp"

#include "tests/pipeline/signal_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <stdexcept>

namespace cvs {
namespace {

using namespace signal_test;

constexpr double two_pi = 2.0 * std::numbers::pi;

// 5000 samples (0.5 s) pad to N = 32768: grid step 10 kHz/32768 = 0.305 Hz, resolution 2 Hz.
constexpr std::size_t samples = 5000;
constexpr double grid_step = 1.0 / (32768 * interval);

TEST(ResidualSpectrum, FindsTheFrequencyAndAmplitudeOfAnAnalyticSine) {
  const Signal residual =
      sampled_count(samples, [](double t) { return 2.0 * std::sin(two_pi * 100.0 * t) + std::sin(two_pi * 37.0 * t + 0.3); });
  const auto peaks = residual_spectrum_peaks(residual);
  ASSERT_GE(peaks.size(), 2u);
  EXPECT_NEAR(peaks[0].frequency, 100.0, grid_step);
  EXPECT_NEAR(peaks[0].amplitude, 2.0, 0.05 * 2.0);
  EXPECT_NEAR(peaks[1].frequency, 37.0, grid_step);
  EXPECT_NEAR(peaks[1].amplitude, 1.0, 0.05 * 1.0);
}

// The Hann sidelobes of the two sines (−31 dB and below) are local maxima far above the median of
// an otherwise empty band, but leakage, not peaks. The powers are in the ratio A²: 4 : 1.
TEST(ResidualSpectrum, ReportsOnlyTheTwoSinesNotTheirWindowSidelobesWithSharesAsTheirPowers) {
  const Signal residual =
      sampled_count(samples, [](double t) { return 2.0 * std::sin(two_pi * 100.0 * t) + std::sin(two_pi * 37.0 * t + 0.3); });
  const auto peaks = residual_spectrum_peaks(residual);
  ASSERT_EQ(peaks.size(), 2u);
  EXPECT_NEAR(peaks[0].share, 0.8, 0.01);
  EXPECT_NEAR(peaks[1].share, 0.2, 0.01);
}

// The spectrum runs from 0 to Nyquist on the padded grid, and a sine on a grid frequency
// (k = 2048: 625 Hz) shows its amplitude exactly there.
TEST(ResidualSpectrum, AmplitudeSpectrumShowsASineOfAmplitudeAAsA) {
  const double frequency = 2048 * grid_step;
  const Spectrum spectrum = amplitude_spectrum(sampled_count(samples, [&](double t) { return 3.0 * std::cos(two_pi * frequency * t); }));
  ASSERT_EQ(spectrum.frequency.size(), 32768u / 2 + 1);
  EXPECT_DOUBLE_EQ(spectrum.frequency.front(), 0.0);
  EXPECT_NEAR(spectrum.frequency.back(), 5000.0, 1e-9);
  EXPECT_NEAR(spectrum.frequency[1], grid_step, 1e-12);
  const auto largest = std::max_element(spectrum.amplitude.begin(), spectrum.amplitude.end()) - spectrum.amplitude.begin();
  EXPECT_EQ(largest, 2048);
  EXPECT_NEAR(spectrum.amplitude[2048], 3.0, 3e-3);
}

// Three sines of amplitudes 1, 3, 2: the first two by amplitude are 3 then 2.
TEST(ResidualSpectrum, PeaksAreSortedByAmplitudeAndLimitedToMaxPeaks) {
  const Signal residual = sampled_count(samples, [](double t) {
    return std::sin(two_pi * 50.0 * t) + 3.0 * std::sin(two_pi * 210.0 * t) + 2.0 * std::sin(two_pi * 430.0 * t);
  });
  const auto peaks = residual_spectrum_peaks(residual, 5.0, 1000.0, 2);
  ASSERT_EQ(peaks.size(), 2u);
  EXPECT_NEAR(peaks[0].frequency, 210.0, grid_step);
  EXPECT_NEAR(peaks[1].frequency, 430.0, grid_step);
  EXPECT_GT(peaks[0].amplitude, peaks[1].amplitude);
}

// A 2 Hz and a 1500 Hz sine lie outside [5, 1000] Hz; only the 300 Hz one is reported.
TEST(ResidualSpectrum, IgnoresSinesOutsideTheBand) {
  const Signal residual = sampled_count(samples, [](double t) {
    return 5.0 * std::sin(two_pi * 2.0 * t) + 5.0 * std::sin(two_pi * 1500.0 * t) + 0.5 * std::sin(two_pi * 300.0 * t);
  });
  const auto peaks = residual_spectrum_peaks(residual);
  ASSERT_EQ(peaks.size(), 1u);
  EXPECT_NEAR(peaks[0].frequency, 300.0, grid_step);
  EXPECT_NEAR(peaks[0].amplitude, 0.5, 0.025);
}

// White Gaussian noise: spectral amplitudes are Rayleigh, P(A > 4·median) = 2^−16 per independent
// bin, so a flat spectrum of some 500 resolution bins in the band has (almost surely) no peak; a
// sine of amplitude 0.5, 14× the noise's rms spectral amplitude 2·√(0.375·n)/(n/2) = 0.035, stands
// out of it.
TEST(ResidualSpectrum, FlatNoiseHasNoPeakAndASineStandsOutOfIt) {
  const std::vector<double> noise = white_noise(samples, 7);
  std::size_t k = 0;
  const Signal flat = sampled_count(samples, [&](double) { return noise[k++]; });
  EXPECT_TRUE(residual_spectrum_peaks(flat).empty());
  k = 0;
  const Signal with_sine = sampled_count(samples, [&](double t) { return noise[k++] + 0.5 * std::sin(two_pi * 160.0 * t); });
  const auto peaks = residual_spectrum_peaks(with_sine);
  ASSERT_EQ(peaks.size(), 1u);
  EXPECT_NEAR(peaks[0].frequency, 160.0, grid_step);
}

TEST(ResidualSpectrum, ZeroResidualHasNoPeaks) {
  EXPECT_TRUE(residual_spectrum_peaks(sampled_count(samples, [](double) { return 0.0; })).empty());
}

TEST(ResidualSpectrum, RejectsNonUniformShortOrMalformedInput) {
  Signal uneven = sampled_count(1000, [](double t) { return std::sin(two_pi * 50.0 * t); });
  uneven.time[500] += 0.5 * interval;
  EXPECT_THROW(amplitude_spectrum(uneven), std::invalid_argument);
  EXPECT_THROW(amplitude_spectrum(Signal{}), std::invalid_argument);
  EXPECT_THROW(amplitude_spectrum(sampled_count(3, [](double) { return 1.0; })), std::invalid_argument);
  EXPECT_THROW(amplitude_spectrum(Signal{{0.0, 1e-4, 2e-4, 3e-4}, {1.0}}), std::invalid_argument);
  const Signal fine = sampled_count(1000, [](double t) { return std::sin(two_pi * 50.0 * t); });
  EXPECT_THROW(residual_spectrum_peaks(fine, 100.0, 50.0), std::invalid_argument);
  EXPECT_THROW(residual_spectrum_peaks(fine, 6000.0, 7000.0), std::invalid_argument);
  EXPECT_THROW(residual_spectrum_peaks(fine, -1.0, 100.0), std::invalid_argument);
}

} // namespace
} // namespace cvs
