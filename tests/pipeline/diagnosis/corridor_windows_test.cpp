#include "pipeline/diagnosis/corridor_windows.hpp"

#include "tests/pipeline/signal_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <numbers>
#include <stdexcept>

namespace cvs {
namespace {

using namespace signal_test;

// A 100 ms half-sine pulse of height 1 starting at 10 ms, over 0.2 s.
double unit_half_sine(double t) { return (t > 0.01 && t < 0.11) ? std::sin(std::numbers::pi * (t - 0.01) / 0.1) : 0.0; }

// A Gaussian bump of height h and standard deviation s centred at c.
double bump(double t, double h, double c, double s) { return h * std::exp(-0.5 * std::pow((t - c) / s, 2)); }

// The bump is above the corridor 0.05 where h·exp(−½((t−c)/s)²) > 0.05: |t − c| < s·√(2 ln(h/0.05)).
TEST(CorridorWindows, OneBumpGivesOneWindowAtTheBumpHoldingAlmostAllTheError) {
  const Signal measured = sampled(0.2, unit_half_sine);
  const Signal simulated = sampled(0.2, [](double t) { return unit_half_sine(t) + bump(t, 0.2, 0.06, 0.002); });
  const auto windows = corridor_exceedances(measured, simulated);
  ASSERT_EQ(windows.size(), 1u);
  const double half_width = 0.002 * std::sqrt(2.0 * std::log(0.2 / 0.05));
  EXPECT_NEAR(windows[0].start, 0.06 - half_width, interval);
  EXPECT_NEAR(windows[0].end, 0.06 + half_width, interval);
  // Outside |t − c| < 1.665·s the Gaussian's squared integral is erfc(1.665) ≈ 1.8 % of the whole.
  EXPECT_GT(windows[0].share_of_error, 0.97);
  EXPECT_LE(windows[0].share_of_error, 1.0);
  EXPECT_NEAR(windows[0].peak_residual, 0.2, 1e-12);
  // Mean of the Gaussian over ±1.665 s: h·√(π/2)·erf(1.665/√2)/1.665 = 0.1354 for h = 0.2.
  EXPECT_NEAR(windows[0].mean_residual, 0.2 * std::sqrt(std::numbers::pi / 2.0) * std::erf(half_width / 0.002 / std::sqrt(2.0)) /
                                            (half_width / 0.002),
              2e-3);
}

TEST(CorridorWindows, EqualCurvesHaveNoWindow) {
  const Signal measured = sampled(0.2, unit_half_sine);
  EXPECT_TRUE(corridor_exceedances(measured, measured).empty());
}

// A residual of constant 0.04 stays inside the 0.05 corridor; raising inner_fraction widens it.
TEST(CorridorWindows, AResidualInsideTheInnerCorridorIsNoWindow) {
  const Signal measured = sampled(0.2, unit_half_sine);
  const Signal simulated = sampled(0.2, [](double t) { return unit_half_sine(t) + 0.04; });
  EXPECT_TRUE(corridor_exceedances(measured, simulated).empty());
  EXPECT_EQ(corridor_exceedances(measured, simulated, 0.03).size(), 1u);
}

// Two bumps: the larger one holds h1²/(h1² + h2²) of the error and comes first; a negative bump
// gives a negative peak residual.
TEST(CorridorWindows, WindowsAreSortedByTheirShareOfTheSquaredError) {
  const Signal measured = sampled(0.2, unit_half_sine);
  const Signal simulated = sampled(0.2, [](double t) { return unit_half_sine(t) + bump(t, 0.1, 0.04, 0.002) + bump(t, -0.3, 0.09, 0.002); });
  const auto windows = corridor_exceedances(measured, simulated);
  ASSERT_EQ(windows.size(), 2u);
  EXPECT_NEAR(windows[0].peak_residual, -0.3, 1e-12);
  EXPECT_NEAR(0.5 * (windows[0].start + windows[0].end), 0.09, interval);
  EXPECT_LT(windows[0].mean_residual, 0.0);
  EXPECT_NEAR(windows[1].peak_residual, 0.1, 1e-12);
  EXPECT_NEAR(0.5 * (windows[1].start + windows[1].end), 0.04, interval);
  // Equal widths s, so the total squared errors are in the ratio h²; the windows hold a little less.
  EXPECT_NEAR(windows[0].share_of_error, 0.9, 0.03);
  EXPECT_NEAR(windows[1].share_of_error, 0.1, 0.03);
  EXPECT_LE(windows[0].share_of_error + windows[1].share_of_error, 1.0);
}

// Two square bumps of 49 and 45 samples (0.0501–0.0549 s and 0.0555–0.0599 s), 0.6 ms apart,
// merge with the default 1 ms gap and stay apart with a 0.2 ms gap.
TEST(CorridorWindows, WindowsCloserThanTheMergeGapMerge) {
  const Signal measured = sampled(0.2, unit_half_sine);
  const auto square = [](double t, double from, double to) { return (t > from && t < to) ? 0.2 : 0.0; };
  const Signal simulated =
      sampled(0.2, [&](double t) { return unit_half_sine(t) + square(t, 0.05005, 0.05495) + square(t, 0.05545, 0.05995); });
  const auto merged = corridor_exceedances(measured, simulated);
  ASSERT_EQ(merged.size(), 1u);
  EXPECT_NEAR(merged[0].start, 0.0501, 1e-9);
  EXPECT_NEAR(merged[0].end, 0.0599, 1e-9);
  EXPECT_NEAR(merged[0].share_of_error, 1.0, 1e-12);
  // 49 + 45 samples of 0.2 over the 99 samples of the merged window.
  EXPECT_NEAR(merged[0].mean_residual, 0.2 * 94.0 / 99.0, 1e-9);
  const auto apart = corridor_exceedances(measured, simulated, 0.05, 2e-4);
  ASSERT_EQ(apart.size(), 2u);
  EXPECT_NEAR(apart[0].share_of_error, 49.0 / 94.0, 1e-9);
  EXPECT_NEAR(apart[1].share_of_error, 45.0 / 94.0, 1e-9);
}

TEST(CorridorWindows, RejectsCurvesNotOnTheSameUniformGrid) {
  const Signal measured = sampled(0.2, unit_half_sine);
  EXPECT_THROW(corridor_exceedances(measured, without_last_sample(measured)), std::invalid_argument);
  EXPECT_THROW(corridor_exceedances(Signal{}, Signal{}), std::invalid_argument);
  EXPECT_THROW(corridor_exceedances(measured, with_time_offset(measured, 0.5 * interval)), std::invalid_argument);
  Signal uneven = measured;
  uneven.time[5] += 0.3 * interval;
  EXPECT_THROW(corridor_exceedances(uneven, uneven), std::invalid_argument);
  EXPECT_THROW(corridor_exceedances(measured, measured, -0.1), std::invalid_argument);
}

} // namespace
} // namespace cvs
