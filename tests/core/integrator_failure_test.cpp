// A run CVODE cannot continue stops with a message that names the time, the step and the states
// that blew up, and keeps its results up to there: a ball dropped from 0.1 m onto a floor whose
// contact force is not a number (a force term gone wrong) fails where it lands, at sqrt(2 h / g).
#include "core/integrator_failure.hpp"

#include "core/simulate.hpp"
#include "tests/core/test_models.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace cvs {
namespace {

TEST(IntegratorFailure, StatesAreNamedByJointSegmentAndCoordinate) {
  Model model = test::mixed_chain(3);
  finalize_model(model);
  const State state = make_state(model);
  EXPECT_EQ(describe_state_component(model, state, 0), "position 1 of 7 of joint root (segment s0)");
  EXPECT_EQ(describe_state_component(model, state, state.position_size + 6), "velocity 1 of 3 of joint j1 (segment s1)");
  EXPECT_EQ(describe_state_component(model, state, state.position_size + state.velocity_size), "the dissipated energy");
}

double infinite_force(const EffectParameters&, const ContactMotion&) { return std::numeric_limits<double>::infinity(); }

TEST(IntegratorFailure, BallOnAFloorWhoseForceIsInfiniteStopsWhereItLandsKeepingItsResultsAnalytic) {
  const double radius = 0.05, drop = 0.1;
  Model model = test::sphere_over_floor("ball_on_broken_floor", 1.0, radius, Vec3(0.0, 0.0, -(drop + radius)), Vec3::Zero(),
                                        test::linear_force_deflection(1.0e4));
  model.contacts[0].force_terms.push_back({infinite_force, {}});
  model.solver.end_time = 0.3;
  model.solver.output_interval = 1e-3;
  model.solver.relative_tolerance = 1e-8;
  model.solver.absolute_tolerance = 1e-10;
  model.solver.max_step = 1e-3; // free fall is a polynomial: without it one step jumps the floor
  model.outputs.push_back(test::output_request("ball.position", OutputRequest::Kind::segment_position, 0, {"z"}));
  finalize_model(model);
  const double landing = std::sqrt(2.0 * drop / model.gravity.norm());
  const Results results = simulate(model);
  const std::string& stop = results.solver.stopped_early;
  ASSERT_FALSE(stop.empty()) << "the run went through to " << results.time.back() << " s";
  EXPECT_NE(stop.find("the integrator (CVODE) failed with CV_"), std::string::npos) << stop;
  EXPECT_NE(stop.find("of joint free (segment ball)"), std::string::npos) << stop;
  EXPECT_NE(stop.find("keeps its results up to then"), std::string::npos);
  EXPECT_NE(std::find(results.messages.begin(), results.messages.end(), stop), results.messages.end());
  // It stopped where the ball landed, its fall kept: z = -(h + r) + g t^2 / 2 (Z down).
  ASSERT_GT(results.time.size(), 10u);
  EXPECT_NEAR(results.time.back(), landing, 2e-3);
  const Channel* z = results.find_channel("ball.position.z");
  ASSERT_NE(z, nullptr);
  ASSERT_EQ(z->values.size(), results.time.size());
  for (std::size_t k = 0; k < results.time.size(); k += 40)
    EXPECT_NEAR(z->values[k], -(drop + radius) + 0.5 * model.gravity.norm() * results.time[k] * results.time[k], 1e-6);
}

} // namespace
} // namespace cvs
