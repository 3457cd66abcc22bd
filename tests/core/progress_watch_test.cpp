// A run that cannot make progress within its budgets stops with a message that says which budget,
// where the run got to, how CVODE fared and which states limited the step, and keeps its results
// up to there: a ball dropped onto a stiff floor, given too few steps, too little wall time, a
// minimum step its max_step forbids it to reach, or a pace that cannot end within its steps.
#include "core/progress_watch.hpp"

#include "core/simulate.hpp"
#include "tests/core/test_models.hpp"

#include <gtest/gtest.h>

#include <string>

namespace cvs {
namespace progress_watch_test {

Model ball_on_stiff_floor() {
  Model model = test::sphere_over_floor("ball_on_stiff_floor", 1.0, 0.05, Vec3(0.0, 0.0, -0.15), Vec3::Zero(),
                                        test::linear_force_deflection(1.0e6));
  model.solver.end_time = 0.3;
  model.solver.output_interval = 1e-3;
  model.solver.relative_tolerance = 1e-8;
  model.solver.absolute_tolerance = 1e-10;
  model.solver.max_step = 1e-3;
  model.outputs.push_back(test::output_request("ball.position", OutputRequest::Kind::segment_position, 0, {"z"}));
  return model;
}

// Expects a stop before the end that names `budget`, the ball's free joint and the kept results.
void expect_stopped_by(const Results& results, const std::string& budget) {
  const std::string& stop = results.solver.stopped_early;
  ASSERT_FALSE(stop.empty()) << "the run went through to " << results.time.back() << " s";
  EXPECT_NE(stop.find(budget), std::string::npos) << stop;
  EXPECT_NE(stop.find(" reached t = "), std::string::npos) << stop;
  EXPECT_NE(stop.find("error-test and "), std::string::npos) << stop;
  EXPECT_NE(stop.find("of joint free (segment ball)"), std::string::npos) << stop;
  EXPECT_NE(stop.find("Try looser tolerances"), std::string::npos) << stop;
  EXPECT_NE(stop.find("keeps its results up to then"), std::string::npos) << stop;
  ASSERT_NE(results.find_channel("ball.position.z"), nullptr);
  EXPECT_EQ(results.find_channel("ball.position.z")->values.size(), results.time.size());
  EXPECT_LT(results.time.back(), 0.3);
}

TEST(ProgressWatch, WithinItsBudgetsTheBallRunsToTheEnd) {
  Model model = ball_on_stiff_floor();
  finalize_model(model);
  const Results results = simulate(model);
  EXPECT_TRUE(results.solver.stopped_early.empty()) << results.solver.stopped_early;
  EXPECT_NEAR(results.time.back(), 0.3, 1e-12);
  EXPECT_GT(results.solver.steps, 300);
}

TEST(ProgressWatch, AStepBudgetStopsAfterThatManyAcceptedSteps) {
  Model model = ball_on_stiff_floor();
  model.solver.max_steps = 120;
  finalize_model(model);
  const Results results = simulate(model);
  expect_stopped_by(results, "the run exceeded its step budget: 120 accepted steps (solver.max_steps)");
  EXPECT_EQ(results.solver.steps, 120);
}

TEST(ProgressWatch, AWallBudgetStopsTheRun) {
  Model model = ball_on_stiff_floor();
  model.solver.max_wall_seconds = 1e-9; // exceeded by the first step, whatever the machine
  finalize_model(model);
  expect_stopped_by(simulate(model), "the run exceeded its wall-time budget: 1e-09 s (solver.max_wall_seconds)");
}

TEST(ProgressWatch, StepsShorterThanTheMinimumInARowAreACollapse) {
  // max_step 10 µs against a minimum of 0.1 ms: every step is "collapsed"; the 100th stops the run at 1 ms.
  Model model = ball_on_stiff_floor();
  model.solver.max_step = 1e-5;
  model.solver.min_step = 1e-4;
  finalize_model(model);
  const Results results = simulate(model);
  expect_stopped_by(results, "the step size collapsed: 100 accepted steps in a row shorter than 0.0001 s (solver.min_step)");
  EXPECT_LE(results.time.back(), 100 * 1e-5 + 1e-12);
}

TEST(ProgressWatch, APaceThatCannotFinishWithinTheStepBudgetStopsAfterTwoBlocks) {
  // max_step 1 µs over 0.3 s needs 300,000 steps against a budget of 100,000: seen after 2 blocks of 1000.
  Model model = ball_on_stiff_floor();
  model.solver.max_step = 1e-6;
  model.solver.max_steps = 100000;
  finalize_model(model);
  const Results results = simulate(model);
  expect_stopped_by(results, "at its pace the run would need about 3e+05 more accepted steps (the last 1000 took 1e-06 s each");
  EXPECT_EQ(results.solver.steps, 2 * pace_block_steps);
  // The same pace within a budget that allows it is no stall.
  model.solver.end_time = 0.05;
  finalize_model(model);
  EXPECT_TRUE(simulate(model).solver.stopped_early.empty());
}

} // namespace progress_watch_test
} // namespace cvs
