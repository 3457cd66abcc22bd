#include "core/harness_forces.hpp"

#include "core/simulate.hpp"
#include "tests/core/harness_test_models.hpp"
#include "tests/test_support/result_channels.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cvs {
namespace {

TEST(HarnessForces, RateDependentWebbingIsExactlyF1PlusF2F3PlusF4) {
  HarnessBelt belt;
  belt.webbing = test::linear_webbing(2.0e4);
  belt.rate_dependent = true;
  belt.rate_factor = table_function({0.0, 0.1}, {1.0, 3.0});        // F2(e)
  belt.rate_function = table_function({-10.0, 10.0}, {-50.0, 150.0}); // F3(de/dt), N
  belt.rate_force = table_function({-10.0, 10.0}, {-20.0, 20.0});     // F4(de/dt), N
  const ForceDeflectionHistory history;
  double slope = 0.0;
  const double e = 0.05, rate = 4.0;
  const double f1 = 2.0e4 * e, f2 = 1.0 + 20.0 * e, f3 = 50.0 + 10.0 * rate, f4 = 2.0 * rate;
  EXPECT_NEAR(webbing_force(belt, history, e, rate, slope), f1 + f2 * f3 + f4, 1e-9);
  EXPECT_NEAR(slope, 2.0e4 + 20.0 * f3, 1e-9);
  EXPECT_EQ(webbing_force(belt, history, -0.01, rate, slope), 0.0) << "a slack belt pulls nothing";
}

// A 1 kg sphere of radius 5 cm moving at 2 m/s into a frictionless elastic belt stretched across
// its path between vehicle anchors, one point of the belt on its front; no gravity.
Model sphere_into_belt(const ForceLimiter& limiter) {
  Model model = test::sphere_over_floor("sphere_into_belt", 1.0, 0.05, Vec3::Zero(), Vec3(2.0, 0.0, 0.0),
                                        test::linear_force_deflection(1.0));
  model.gravity = Vec3::Zero();
  model.planes.clear();
  model.contacts.clear();
  HarnessBelt belt;
  belt.name = "lap";
  belt.first = test::vehicle_anchor(Vec3(0.05, -0.3, 0.0));
  belt.first.limiter = limiter;
  belt.last = test::vehicle_anchor(Vec3(0.05, 0.3, 0.0));
  belt.points = test::body_points({Vec3(0.05, 0.0, 0.0)}, 0.0, 0.0);
  belt.webbing = test::linear_webbing(2.0e4);
  model.harnesses.push_back({"restraint", {belt}, {}, 15, 0.001});
  model.solver.method = IntegrationMethod::bdf;
  model.solver.relative_tolerance = 1e-8;
  model.solver.absolute_tolerance = 1e-10;
  model.solver.end_time = 0.15;
  model.solver.output_interval = 1e-3;
  model.outputs.push_back(test::output_request("ball.velocity", OutputRequest::Kind::segment_velocity, 0, {"x"}));
  model.outputs.push_back(test::belt_output("lap", 0, {"force", "points_in_play"}));
  finalize_model(model);
  return model;
}

TEST(HarnessForces, SphereRestrainedByAnElasticFrictionlessBeltReboundsAtItsSpeedAnalytic) {
  const Results results = simulate(sphere_into_belt({}));
  const auto& velocity = test::channel(results, "ball.velocity.x");
  const auto& force = test::channel(results, "lap.force");
  double peak = 0.0;
  for (double f : force) peak = std::max(peak, f);
  // The belt stores k L0 e^2 / 2 at the stop: e = sqrt(2 E / (k L0)) with E = 2 J, L0 = 0.6 m.
  const double stop_strain = std::sqrt(2.0 * 2.0 / (2.0e4 * 0.6));
  EXPECT_NEAR(peak, 2.0e4 * stop_strain, 2e-3 * 2.0e4 * stop_strain) << "the belt stopped it";
  EXPECT_LT(velocity.back(), 0.0) << "and threw it back";
  EXPECT_NEAR(velocity.back(), -2.0, 2e-3) << "with the energy it came in with";
  EXPECT_EQ(force.back(), 0.0) << "then let it go";
  EXPECT_EQ(test::channel(results, "lap.points_in_play").back(), 0.0) << "the belt left the sphere";
}

TEST(HarnessForces, LimiterNeverReachedLeavesTheRunBitIdentical) {
  const Results plain = simulate(sphere_into_belt({}));
  const Results limited = simulate(sphere_into_belt({1.0e6, 0.1}));
  ASSERT_EQ(plain.channels.size(), limited.channels.size());
  for (std::size_t c = 0; c < plain.channels.size(); ++c) EXPECT_EQ(plain.channels[c].values, limited.channels[c].values);
}

TEST(HarnessForces, LimiterCapsItsStretchAndTakesEnergyOutOfTheRebound) {
  // A limiter at 200 N on the first anchor (the elastic peak is 365 N): that stretch holds 200 N
  // while it strokes, and the stroke it keeps takes energy out of the rebound.
  const Results results = simulate(sphere_into_belt({200.0, 1.0}));
  double peak = 0.0;
  for (double f : test::channel(results, "lap.force")) peak = std::max(peak, f);
  EXPECT_NEAR(peak, 200.0, 1e-6 * 200.0);
  const auto& velocity = test::channel(results, "ball.velocity.x");
  EXPECT_GT(velocity.back(), -2.0 + 0.1) << "the limiter took energy out";
}

} // namespace
} // namespace cvs
