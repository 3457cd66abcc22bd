// Morris elementary effects (pipeline/study/elementary_effects) against closed forms: a linear
// output c1 x1 + c2 x2 + 0 x3 has every effect c_i (b_i - a_i), sigma 0; the product x1 x2 has
// effects that depend on where the other input stands, so sigma > 0, and x3 none.
#include "pipeline/study/elementary_effects.hpp"

#include "pipeline/study/study_design.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

namespace cvs {
namespace {

std::vector<StudyInput> three_uniform_inputs() {
  std::vector<StudyInput> inputs(3);
  const double ranges[][2] = {{0.0, 1.0}, {-1.0, 1.0}, {5.0, 6.0}};
  for (int i = 0; i < 3; ++i) {
    inputs[i].low = ranges[i][0];
    inputs[i].high = ranges[i][1];
  }
  return inputs;
}

std::vector<double> morris_outputs(int trajectories, int levels, const std::function<double(const std::vector<double>&)>& f) {
  StudyDesign design;
  design.kind = StudyDesign::Kind::morris;
  design.samples = trajectories;
  design.levels = levels;
  design.seed = 8;
  std::vector<double> outputs;
  for (const auto& run : design_runs(three_uniform_inputs(), design)) outputs.push_back(f(run));
  return outputs;
}

TEST(ElementaryEffects, ALinearOutputHasEveryEffectItsSlopeTimesTheRangeClosedForm) {
  const auto outputs = morris_outputs(20, 4, [](const std::vector<double>& x) { return 3.0 * x[0] - 2.0 * x[1] + 0.0 * x[2]; });
  const ElementaryEffects effects = elementary_effects(outputs, 20, 3, 4, 8);
  const double exact[] = {3.0 * 1.0, -2.0 * 2.0, 0.0};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(effects.mean[i], exact[i], 1e-12) << "input " << i;
    EXPECT_NEAR(effects.mean_absolute[i].value, std::fabs(exact[i]), 1e-12);
    EXPECT_NEAR(effects.mean_absolute[i].low, std::fabs(exact[i]), 1e-12) << "every trajectory agrees";
    EXPECT_NEAR(effects.standard_deviation[i], 0.0, 1e-12);
    EXPECT_EQ(effects.effects_used[i], 20);
  }
}

TEST(ElementaryEffects, AnInteractionShowsAsSpreadAndAFailedRunDropsOnlyItsSteps) {
  auto outputs = morris_outputs(40, 4, [](const std::vector<double>& x) { return x[0] * x[1]; });
  const ElementaryEffects effects = elementary_effects(outputs, 40, 3, 4, 8);
  // x1's effect is x2 (range 1): between -1 and 1; x2's is 2 x1: between 0 and 2.
  EXPECT_GT(effects.standard_deviation[0], 0.2);
  EXPECT_GT(effects.standard_deviation[1], 0.2);
  EXPECT_NEAR(effects.mean_absolute[2].value, 0.0, 1e-15);
  EXPECT_LE(effects.mean_absolute[0].low, effects.mean_absolute[0].value);
  EXPECT_GE(effects.mean_absolute[0].high, effects.mean_absolute[0].value);
  for (int i = 0; i < 2; ++i) EXPECT_LE(std::fabs(effects.mean[i]), effects.mean_absolute[i].value + 1e-15);
  // Trajectory 3's second run fails: the steps into it and out of it count no more.
  outputs[3 * 4 + 1] = std::numeric_limits<double>::quiet_NaN();
  const ElementaryEffects fewer = elementary_effects(outputs, 40, 3, 4, 8);
  int dropped = 0;
  for (int i = 0; i < 3; ++i) dropped += 40 - fewer.effects_used[i];
  EXPECT_EQ(dropped, 2);
  EXPECT_THROW(elementary_effects(outputs, 40, 2, 4, 8), std::invalid_argument) << "sizes that do not match";
  EXPECT_THROW(elementary_effects(outputs, 40, 3, 5, 8), std::invalid_argument) << "odd levels";
}

} // namespace
} // namespace cvs
