// The corridor of replicate tests against closed forms: the mean and sample standard deviation of
// offset copies of one curve, the range the tests share, and ISO/TS 18571's corridor rating with
// its half-widths widened by the spread (equal to ISO's Z at zero spread).
#include "pipeline/metrics/replicate_corridor.hpp"

#include "pipeline/metrics/iso18571.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace cvs {
namespace replicate_corridor_test {

constexpr double interval = 1e-3;

// sin(2πt)·10 plus `offset`, sampled at `interval` from `start` to `end`.
Signal offset_wave(double offset, double start = 0.0, double end = 1.0) {
  Signal signal;
  for (int k = 0; start + k * interval <= end + 1e-12; ++k) {
    const double t = start + k * interval;
    signal.time.push_back(t);
    signal.values.push_back(10.0 * std::sin(2.0 * std::numbers::pi * t) + offset);
  }
  return signal;
}

TEST(ReplicateCorridor, MeanAndSampleStandardDeviationOfOffsetCopiesAreTheClosedForms) {
  // Offsets −1, 0, 2: mean offset 1/3, sample variance ((4/3)² + (1/3)² + (5/3)²)/2 = 7/3.
  const ReplicateCorridor corridor = replicate_corridor({offset_wave(-1.0), offset_wave(0.0), offset_wave(2.0)}, interval);
  ASSERT_EQ(corridor.mean.time.size(), 1001u);
  ASSERT_EQ(corridor.tests.size(), 3u);
  for (std::size_t k = 0; k < corridor.mean.time.size(); k += 97) {
    const double t = corridor.mean.time[k];
    EXPECT_NEAR(corridor.mean.values[k], 10.0 * std::sin(2.0 * std::numbers::pi * t) + 1.0 / 3.0, 1e-12);
    EXPECT_NEAR(corridor.spread[k], std::sqrt(7.0 / 3.0), 1e-12);
  }
}

TEST(ReplicateCorridor, TakesTheRangeEveryTestCovers) {
  const ReplicateCorridor corridor = replicate_corridor({offset_wave(0.0, 0.0, 1.0), offset_wave(1.0, 0.1, 1.2)}, interval);
  EXPECT_NEAR(corridor.mean.time.front(), 0.1, 1e-12);
  EXPECT_NEAR(corridor.mean.time.back(), 1.0, 1e-9);
  EXPECT_EQ(corridor.tests[0].time.size(), corridor.tests[1].time.size());
  // Two tests 1 apart: s = 1/√2 everywhere.
  EXPECT_NEAR(corridor.spread[400], std::sqrt(0.5), 1e-12);
}

TEST(ReplicateCorridor, RejectsOneTestAndTestsWithoutASharedRange) {
  EXPECT_THROW(replicate_corridor({offset_wave(0.0)}, interval), std::invalid_argument);
  EXPECT_THROW(replicate_corridor({offset_wave(0.0, 0.0, 0.4), offset_wave(0.0, 0.5, 1.0)}, interval), std::invalid_argument);
}

TEST(SpreadCorridorRating, AtZeroSpreadEqualsIsoCorridorRating) {
  const Signal test = offset_wave(0.0), cae = offset_wave(1.7);
  const std::vector<double> zero(test.values.size(), 0.0);
  EXPECT_NEAR(spread_corridor_rating(test.values, zero, cae.values), iso18571_rating(test.values, cae.values).corridor, 1e-12);
}

TEST(SpreadCorridorRating, WidensBothCorridorsByTheSpreadClosedForm) {
  // max|mean| = 10: ISO's inner 0.5, outer 5. A simulated curve 3 off the mean everywhere.
  const Signal mean = offset_wave(0.0), cae = offset_wave(3.0);
  const double peak = 10.0; // the grid holds t = 0.25
  // A spread of 2.6 puts 3 inside the inner corridor (0.5 + 2.6): rated 1.
  EXPECT_NEAR(spread_corridor_rating(mean.values, std::vector<double>(mean.values.size(), 2.6), cae.values), 1.0, 1e-12);
  // A spread of 1: inner 1.5, outer 6; ((6 − 3)/(6 − 1.5))² = 4/9.
  const double inner = 0.05 * peak + 1.0, outer = 0.5 * peak + 1.0;
  EXPECT_NEAR(spread_corridor_rating(mean.values, std::vector<double>(mean.values.size(), 1.0), cae.values),
              std::pow((outer - 3.0) / (outer - inner), 2.0), 1e-12);
  // No spread: ((5 − 3)/4.5)², less than with the spread.
  EXPECT_LT(spread_corridor_rating(mean.values, std::vector<double>(mean.values.size(), 0.0), cae.values), 4.0 / 9.0);
}

TEST(SpreadCorridorRating, ZeroMeanAndSpreadRatesTheEqualSamples) {
  const std::vector<double> zero(4, 0.0);
  EXPECT_DOUBLE_EQ(spread_corridor_rating(zero, zero, {0.0, 1.0, 0.0, 0.0}), 0.75);
  EXPECT_THROW(spread_corridor_rating(zero, {0.0}, zero), std::invalid_argument);
}

} // namespace replicate_corridor_test
} // namespace cvs
