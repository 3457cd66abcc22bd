#include "core/contact_forces.hpp"

#include "core/simulate.hpp"
#include "tests/core/test_models.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace cvs {
namespace {

constexpr double radius = 0.05, mass = 2.0;

// A sphere on a free joint above a floor z = 0 whose normal faces up (-z, Z is down).
Model sphere_above_floor(double height, const Vec3& launch_velocity, const ForceFunction& force) {
  Model model = test::sphere_over_floor("sphere", mass, radius, Vec3(0, 0, -radius - height), launch_velocity, force);
  using Kind = OutputRequest::Kind;
  model.outputs = {test::output_request("ball.position", Kind::segment_position, 0, {"x", "z"}),
                   test::output_request("ball.velocity", Kind::segment_velocity, 0, {"x", "z"}),
                   test::output_request("floor", Kind::contact, 0, {"deflection", "force"}),
                   test::output_request("energy", Kind::energy, -1, {"total", "dissipated"})};
  test::use_precise_adams(model.solver);
  model.solver.max_step = 1e-4;
  model.solver.output_interval = 1e-4;
  finalize_model(model);
  return model;
}

TEST(Contact, FloorNormalFacesUpAndFrictionRampsParabolically) {
  const PlaneGeometry floor = plane_from_points(Vec3(-10, -10, 0), Vec3(-10, 10, 0), Vec3(10, -10, 0));
  EXPECT_NEAR((floor.normal - Vec3(0, 0, -1)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(friction_direction_factor(Vec3(1.0, 0, 0)).x(), -1.0, 1e-15);
  const double half = 0.5 * friction_ramp_speed;
  EXPECT_NEAR(friction_direction_factor(Vec3(half, 0, 0)).x(), -0.5 * (2.0 - 0.5), 1e-12);
  EXPECT_NEAR(friction_direction_factor(Vec3(friction_ramp_speed, 0, 0)).x(), -1.0, 1e-12);
}

TEST(Contact, ElasticSphereBouncesBackToItsDropHeight) {
  // A linear spring contact with R = 1 and no friction returns all the energy: the sphere
  // climbs back to the height it fell from, and the contact's work returns to zero.
  const double height = 0.2;
  Model model = sphere_above_floor(height, Vec3::Zero(), test::linear_force_deflection(2e5));
  model.solver.end_time = 0.45;
  const Results results = simulate(model);
  const auto& z = results.find_channel("ball.position.z")->values;
  const auto& deflection = results.find_channel("floor.deflection")->values;
  const std::size_t impact = static_cast<std::size_t>(std::find_if(deflection.begin(), deflection.end(), [](double d) { return d > 0; }) - deflection.begin());
  ASSERT_LT(impact, z.size());
  const double apex = *std::min_element(z.begin() + impact, z.end()); // Z down: highest = most negative
  EXPECT_NEAR(-radius - apex, height, 1e-4 * height);
  const double fall_time = std::sqrt(2.0 * height / standard_gravity);
  EXPECT_NEAR(results.scalars.at(0).value, fall_time, 1e-6);
  const auto& dissipated = results.find_channel("energy.dissipated")->values;
  EXPECT_NEAR(dissipated.back(), 0.0, 1e-6 * mass * standard_gravity * height);
}

// Drops the sphere at v0 onto a linear contact k d with R and G; returns the kinetic energy it
// keeps when unloading ends (at z = -radius + G d_max), the maximum deflection, and the results.
struct Rebound {
  double kinetic_energy = 0.0;
  double maximum_deflection = 0.0;
  Results results;
};
Rebound drop_with_r_and_g(double k, double r, double g_factor, double v0) {
  Model model = sphere_above_floor(0.0, Vec3(0, 0, v0), test::linear_force_deflection(k));
  model.contacts[0].has_energy_absorption = true;
  model.contacts[0].energy_absorption = constant_function(r);
  model.contacts[0].has_permanent_set = true;
  model.contacts[0].permanent_set = constant_function(g_factor);
  model.solver.end_time = 0.05;
  Rebound rebound;
  rebound.results = simulate(model);
  const auto& deflection = rebound.results.find_channel("floor.deflection")->values;
  const double vz = rebound.results.find_channel("ball.velocity.z")->values.back();
  const double z = rebound.results.find_channel("ball.position.z")->values.back();
  rebound.maximum_deflection = *std::max_element(deflection.begin(), deflection.end());
  // Kinetic energy now, plus the gravity work since unloading ended, = its value then.
  rebound.kinetic_energy = 0.5 * mass * vz * vz - mass * standard_gravity * (z - (-radius + g_factor * rebound.maximum_deflection));
  EXPECT_LT(vz, 0.0);
  return rebound;
}

TEST(Contact, RAndGSetTheEnergyTheReboundKeeps) {
  // Linear loading k d, R = 0.3, G = 0.6 (consistent: 2Rq <= 1 - G <= 3Rq with q = 1/2):
  // unloading returns R (1/2) k d_max^2 while rising (1 - G) d_max against gravity.
  const double k = 2e5, r = 0.3, g_factor = 0.6, v0 = 3.0;
  const Rebound rebound = drop_with_r_and_g(k, r, g_factor, v0);
  const double d = rebound.maximum_deflection;
  const double expected = r * 0.5 * k * d * d - mass * standard_gravity * (1.0 - g_factor) * d;
  EXPECT_NEAR(rebound.kinetic_energy, expected, 1e-3 * expected);
  EXPECT_NEAR(0.5 * mass * v0 * v0 + mass * standard_gravity * d, 0.5 * k * d * d, 1e-3 * 0.5 * k * d * d);
  EXPECT_TRUE(rebound.results.messages.empty());
}

TEST(Contact, InconsistentRAndGFallBackAndTheRunSaysWhichRWasUsed) {
  // G = 0.5 with R = 0.3 needs a1 < 0: the zero-slope quadratic returns Y2 (1 - G) d_max / 3
  // instead of R times the loading energy (the report: such inputs silently change R).
  const double k = 2e5, r = 0.3, g_factor = 0.5, v0 = 3.0;
  const Rebound rebound = drop_with_r_and_g(k, r, g_factor, v0);
  const double d = rebound.maximum_deflection;
  const double expected = k * d * (1.0 - g_factor) * d / 3.0 - mass * standard_gravity * (1.0 - g_factor) * d;
  EXPECT_NEAR(rebound.kinetic_energy, expected, 1e-3 * expected);
  ASSERT_EQ(rebound.results.messages.size(), 1u);
  EXPECT_NE(rebound.results.messages[0].find("zero-slope quadratic"), std::string::npos) << rebound.results.messages[0];
  EXPECT_NE(rebound.results.messages[0].find("R = 0.3333"), std::string::npos) << rebound.results.messages[0];
}

TEST(Contact, FrictionTurnsASlidingSphereIntoARollingOneAtFiveSevenths) {
  // A sphere launched sliding at v0 on a floor with friction mu: friction decelerates it at
  // mu g and spins it up until it rolls, at 5/7 v0 (angular momentum about the contact point
  // is conserved), after t = 2 v0 / (7 mu g).
  const double k = 2e5, mu = 0.3, v0 = 2.0;
  const double resting = mass * standard_gravity / k;
  Model model = sphere_above_floor(-resting, Vec3(v0, 0, 0), constant_function(0.0));
  model.contacts[0].force_deflection = test::linear_force_deflection(k);
  model.contacts[0].friction = constant_function(mu);
  model.solver.end_time = 0.4;
  const Results results = simulate(model);
  const auto& vx = results.find_channel("ball.velocity.x")->values;
  const double transition = 2.0 * v0 / (7.0 * mu * standard_gravity);
  for (std::size_t i = 0; i < results.time.size(); ++i) {
    const double t = results.time[i];
    if (t < 0.9 * transition) {
      EXPECT_NEAR(vx[i], v0 - mu * standard_gravity * t, 2e-3 * v0) << t;
    }
    if (t > 1.2 * transition) {
      EXPECT_NEAR(vx[i], 5.0 / 7.0 * v0, 2e-3 * v0) << t;
    }
  }
}

} // namespace
} // namespace cvs

namespace cvs {
namespace {

TEST(EllipsoidContact, EqualSpheresExchangeTheirVelocitiesInAnElasticHeadOnCollision) {
  // Two free spheres of equal mass, no gravity, a linear elastic contact between them: the
  // moving one stops and the other leaves with its speed (momentum and energy conserved).
  Model model;
  model.gravity.setZero();
  for (int s = 0; s < 2; ++s) {
    const Segment sphere = test::sphere_segment(s == 0 ? "a" : "b", mass, radius);
    model.segments.push_back(sphere);
    model.joints.push_back(test::make_joint(sphere.name + ".free", JointType::free, reference_frame, s, Vec3::Zero(), Vec3::Zero()));
  }
  JointInitialState a, b;
  a.position = Vec3(-0.2, 0, 0);
  a.linear_velocity = Vec3(2.0, 0, 0);
  b.position = Vec3(0.2, 0, 0);
  model.initial_state = {a, b};
  Contact contact;
  contact.name = "collision";
  contact.target = Contact::Target::ellipsoid;
  contact.segment = 0;
  contact.other_segment = 1;
  contact.force_deflection = test::linear_force_deflection(2e5);
  model.contacts.push_back(contact);
  model.outputs = {test::output_request("b.velocity", OutputRequest::Kind::segment_velocity, 1, {"x"}),
                   test::output_request("a.velocity", OutputRequest::Kind::segment_velocity, 0, {"x"})};
  test::use_precise_adams(model.solver);
  model.solver.max_step = 1e-4;
  model.solver.end_time = 0.3;
  model.solver.output_interval = 1e-3;
  finalize_model(model);
  const Results results = simulate(model);
  // Contact begins when the gap of 0.3 m closes at 2 m/s.
  EXPECT_NEAR(results.scalars.at(0).value, 0.3 / 2.0, 1e-6);
  EXPECT_NEAR(results.find_channel("b.velocity.x")->values.back(), 2.0, 1e-6);
  EXPECT_NEAR(results.find_channel("a.velocity.x")->values.back(), 0.0, 1e-6);
}

} // namespace
} // namespace cvs
