// The numerical spread (pipeline/diagnosis/numerical_spread): the model at half its tolerances,
// the sum of squares of the residuals' difference, and the caution above a tenth of the noise's
// residual.
#include "pipeline/diagnosis/numerical_spread.hpp"

#include <gtest/gtest.h>

namespace cvs {
namespace {

TEST(NumericalSpread, HalvesTheSolverAndBeltTolerancesAndDoublesTheBalancePasses) {
  Model model;
  model.solver.relative_tolerance = 1e-3;
  model.solver.absolute_tolerance = 1e-6;
  Harness harness;
  harness.tolerance = 1e-3;
  harness.max_iterations = 60;
  model.harnesses = {harness, harness};
  const Model finer = with_halved_tolerances(model);
  EXPECT_EQ(finer.solver.relative_tolerance, 5e-4);
  EXPECT_EQ(finer.solver.absolute_tolerance, 5e-7);
  for (const Harness& each : finer.harnesses) {
    EXPECT_EQ(each.tolerance, 5e-4);
    EXPECT_EQ(each.max_iterations, 120);
  }
  EXPECT_EQ(model.solver.relative_tolerance, 1e-3) << "the model itself is left as it was";
}

TEST(NumericalSpread, IsTheSumOfSquaresOfTheResidualsDifference) {
  EXPECT_DOUBLE_EQ(residual_spread({1.0, 2.0, -1.0}, {1.5, 2.0, 1.0}), 0.25 + 4.0);
  EXPECT_EQ(residual_spread({0.3, 0.4}, {0.3, 0.4}), 0.0);
  EXPECT_THROW(residual_spread({1.0}, {1.0, 2.0}), std::invalid_argument);
}

TEST(NumericalSpread, CautionsAboveATenthOfTheNoisesResidualOnly) {
  EXPECT_TRUE(numerical_spread_caution(0.099e-3, 1e-3).empty());
  const std::string caution = numerical_spread_caution(44e-3, 1e-3);
  EXPECT_NE(caution.find("moves its curves by 44 times the noise's residual"), std::string::npos) << caution;
  EXPECT_FALSE(numerical_spread_caution(1e-3, 0.0).empty()) << "noise-free data: any spread limits the fits";
  EXPECT_TRUE(numerical_spread_caution(0.0, 0.0).empty());
}

} // namespace
} // namespace cvs
