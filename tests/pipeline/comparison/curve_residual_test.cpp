// The residual and corridors a comparison's overlay draws.
#include "pipeline/comparison/curve_residual.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cvs {
namespace {

TEST(CurveResidual, OnASharedGridItIsSampleBySample) {
  CurveComparison comparison;
  comparison.measured = {{0.0, 0.1, 0.2, 0.3}, {1.0, -4.0, 2.0, 0.5}};
  comparison.simulated = {{0.0, 0.1, 0.2, 0.3}, {1.5, -3.0, 2.0, 0.0}};
  add_residual_and_corridors(comparison);
  EXPECT_EQ(comparison.residual.time, comparison.measured.time);
  const std::vector<double> expected{0.5, 1.0, 0.0, -0.5};
  EXPECT_EQ(comparison.residual.values, expected);
  EXPECT_DOUBLE_EQ(comparison.inner_corridor, 0.2) << "0.05 of max|measured| = 4";
  EXPECT_DOUBLE_EQ(comparison.outer_corridor, 2.0);
}

TEST(CurveResidual, InterpolatesTheSimulatedCurveInsideItsRange) {
  const Signal measured{{0.0, 0.5, 1.0, 1.5, 2.5}, {0.0, 0.0, 1.0, 0.0, 0.0}};
  const Signal simulated{{0.5, 1.5, 2.0}, {1.0, 3.0, 5.0}};
  const Signal residual = residual_at_measured_times(measured, simulated);
  const std::vector<double> times{0.5, 1.0, 1.5}, values{1.0, 1.0, 3.0};
  EXPECT_EQ(residual.time, times) << "measured times outside the simulated range are left out";
  EXPECT_EQ(residual.values, values);
}

TEST(CurveResidual, LeavesOutSamplesThatAreNotFinite) {
  CurveComparison comparison;
  comparison.measured = {{0.0, 1.0, 2.0}, {1.0, std::nan(""), -8.0}};
  comparison.simulated = {{0.0, 1.0, 2.0}, {2.0, 2.0, 2.0}};
  add_residual_and_corridors(comparison);
  const std::vector<double> times{0.0, 2.0}, values{1.0, 10.0};
  EXPECT_EQ(comparison.residual.time, times);
  EXPECT_EQ(comparison.residual.values, values);
  EXPECT_DOUBLE_EQ(comparison.inner_corridor, 0.4);
  EXPECT_TRUE(residual_at_measured_times(comparison.measured, Signal{}).time.empty());
}

} // namespace
} // namespace cvs
