// contact_wall_friction: a Coulomb force along the contact normal, against the deflection rate,
// with the total normal force kept from pulling.
#include "core/effects/effect_library.hpp"

#include "core/simulate.hpp"
#include "tests/core/test_models.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace cvs {
namespace {

constexpr double ball_radius = 0.05, ball_mass = 2.0;
constexpr double stiffness = 2e5;   // N/m, linear force-deflection, R = 1
constexpr double wall_force = 100.0; // N
constexpr double full_speed = 1e-3;  // m/s, tiny against the 3 m/s impact (bounds 0.01 to 100 in/s)
constexpr double impact_speed = 3.0; // m/s

// A sphere on a free joint, no gravity, touching a floor z = 0 (normal up, -z) and moving into it
// at v0; a linear elastic contact k d with the wall friction enabled on it.
Model sphere_into_floor(double force, double speed) {
  Model model = test::sphere_over_floor("wall_friction", ball_mass, ball_radius, Vec3(0, 0, -ball_radius), Vec3(0, 0, impact_speed),
                                        test::linear_force_deflection(stiffness));
  model.gravity = Vec3::Zero();
  model.outputs = {test::output_request("ball.velocity", OutputRequest::Kind::segment_velocity, 0, {"z"}),
                   test::output_request("floor", OutputRequest::Kind::contact, 0, {"deflection", "force"})};
  test::use_precise_adams(model.solver);
  model.solver.max_step = 1e-5;
  model.solver.output_interval = 1e-5;
  model.solver.end_time = 0.015; // the contact lasts about pi sqrt(m/k) = 10 ms
  finalize_model(model);
  enable_effect(model, {"contact_wall_friction", "floor", test::effect_parameters({force, speed})});
  return model;
}

TEST(ContactWallFriction, MaximumDeflectionAndReboundSpeedFollowTheFrictionWork) {
  // Loading: 1/2 m v0^2 = 1/2 k d^2 + F d. Unloading the net push-out force is max(0, k x - F)
  // (the total never pulls), so 1/2 m v1^2 = 1/2 k (d - F/k)^2 = 1/2 k d^2 - F d + F^2 / (2 k):
  // the sphere leaves the spring's force behind at x = F/k and coasts out.
  const Model model = sphere_into_floor(wall_force, full_speed);
  const Results results = simulate(model);
  const auto& deflection = results.find_channel("floor.deflection")->values;
  const double measured_deflection = *std::max_element(deflection.begin(), deflection.end());
  const double kinetic = 0.5 * ball_mass * impact_speed * impact_speed;
  const double expected_deflection =
      (-wall_force + std::sqrt(wall_force * wall_force + 2.0 * stiffness * kinetic)) / stiffness;
  EXPECT_NEAR(measured_deflection, expected_deflection, 1e-3 * expected_deflection);
  RecordProperty("deflection_relative_error", ::testing::PrintToString(measured_deflection / expected_deflection - 1.0));
  // Without the friction it would be v0 sqrt(m/k) = 9.49 mm, here 9.00 mm.
  EXPECT_LT(measured_deflection, 0.96 * impact_speed * std::sqrt(ball_mass / stiffness));

  const double rebound = -results.find_channel("ball.velocity.z")->values.back(); // moving up: -z
  const double expected_rebound = std::sqrt(stiffness / ball_mass) * (expected_deflection - wall_force / stiffness);
  EXPECT_NEAR(rebound, expected_rebound, 1e-3 * expected_rebound);
  RecordProperty("rebound_relative_error", ::testing::PrintToString(rebound / expected_rebound - 1.0));
  // 2.688 m/s; 1/2 k d^2 - F d alone (ignoring the no-pull clamp) would give 2.683 m/s.
  EXPECT_GT(std::abs(rebound - std::sqrt(2.0 * (0.5 * stiffness * expected_deflection * expected_deflection -
                                               wall_force * expected_deflection) / ball_mass)),
            1e-3 * expected_rebound);
}

TEST(ContactWallFriction, NormalForceIsSpringPlusOrMinusFrictionAndNeverPulls) {
  // While penetrating faster than V: k d + F; withdrawing: max(0, k d - F); never negative.
  const Model model = sphere_into_floor(wall_force, full_speed);
  const Results results = simulate(model);
  const auto& deflection = results.find_channel("floor.deflection")->values;
  const auto& force = results.find_channel("floor.force")->values;
  const auto& velocity = results.find_channel("ball.velocity.z")->values; // deflection rate: +z in
  int loading = 0, unloading = 0, clamped = 0;
  for (std::size_t k = 0; k < force.size(); ++k) {
    EXPECT_GE(force[k], 0.0) << "t = " << results.time[k];
    if (deflection[k] <= 0.0) {
      EXPECT_EQ(force[k], 0.0);
      continue;
    }
    const double spring = stiffness * deflection[k];
    if (velocity[k] > full_speed) {
      EXPECT_NEAR(force[k], spring + wall_force, 1e-9 * (spring + wall_force));
      ++loading;
    } else if (velocity[k] < -full_speed) {
      EXPECT_NEAR(force[k], std::max(0.0, spring - wall_force), 1e-9 * spring + 1e-9);
      ++unloading;
      if (spring < wall_force) ++clamped;
    }
  }
  EXPECT_GT(loading, 100);
  EXPECT_GT(unloading, 100);
  EXPECT_GT(clamped, 5); // the last 0.5 mm out: the friction alone would pull
}

TEST(ContactWallFriction, ForceTermIsTheParabolicRampOfTheDeflectionRate) {
  // F_w x (2 - x) sign(d'), x = min(1, |d'| / V); independent of the deflection and normal force.
  const Model model = sphere_into_floor(wall_force, 0.02);
  ASSERT_EQ(model.contacts[0].force_terms.size(), 1u);
  const ContactForceTerm& term = model.contacts[0].force_terms[0];
  const auto force = [&term](double rate) { return term.force(term.parameters, {0.003, rate, 600.0}); };
  EXPECT_EQ(force(0.0), 0.0);
  EXPECT_NEAR(force(0.01), 0.75 * wall_force, 1e-12);
  EXPECT_NEAR(force(-0.01), -0.75 * wall_force, 1e-12);
  EXPECT_NEAR(force(0.02), wall_force, 1e-12);
  EXPECT_NEAR(force(3.0), wall_force, 1e-12);
  EXPECT_NEAR(force(-3.0), -wall_force, 1e-12);
  // The descriptor's default: 100 lb over the CVS ramp speed of 2 in/s (ATB PLSEGF).
  const EffectDescriptor& descriptor = *find_effect("contact_wall_friction");
  EXPECT_NEAR(descriptor.parameters[0].default_value, 444.822, 1e-3);
  EXPECT_NEAR(descriptor.parameters[1].default_value, 0.0508, 1e-12);
}

TEST(ContactWallFriction, ZeroForceLeavesTheElasticBounce) {
  // F = 0: the elastic contact returns the impact speed, d = v0 sqrt(m/k).
  const Results results = simulate(sphere_into_floor(0.0, full_speed));
  const auto& deflection = results.find_channel("floor.deflection")->values;
  const double expected = impact_speed * std::sqrt(ball_mass / stiffness);
  EXPECT_NEAR(*std::max_element(deflection.begin(), deflection.end()), expected, 1e-3 * expected);
  EXPECT_NEAR(-results.find_channel("ball.velocity.z")->values.back(), impact_speed, 1e-4 * impact_speed);
}

} // namespace
} // namespace cvs
