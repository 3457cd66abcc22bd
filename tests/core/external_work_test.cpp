// The vehicle's work (core/external_work) against closed forms: a free ball left behind by a
// decelerating vehicle gains, in the vehicle's axes, exactly the kinetic energy the vehicle's
// velocity change gives it, W(t) = m |dv(t)|^2 / 2; with gravity, a floor and a rolling ball the
// balance E(t) - E(0) = W(t) still closes; and a quaternion's drift is its | |q| - 1 |.
#include "core/external_work.hpp"

#include "core/kinematics.hpp"
#include "core/simulate.hpp"
#include "core/vehicle_motion.hpp"
#include "tests/core/test_models.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cvs {
namespace {

constexpr double ball_mass = 3.0, ball_radius = 0.1, crash_speed = 13.4, pulse = 0.1;

Model ball_in_a_vehicle(bool with_gravity_and_floor) {
  Model model = test::sphere_over_floor("ball_in_a_vehicle", ball_mass, ball_radius, Vec3(0.0, 0.0, -ball_radius - 0.05),
                                        Vec3(0.3, 0.0, 0.0), test::linear_force_deflection(5e4));
  if (!with_gravity_and_floor) {
    model.contacts.clear();
    model.planes.clear();
    model.gravity = Vec3::Zero();
  }
  model.vehicle.kind = VehicleMotion::Kind::half_sine;
  model.vehicle.initial_speed = crash_speed;
  model.vehicle.duration = pulse;
  using Kind = OutputRequest::Kind;
  model.outputs = {test::output_request("energy", Kind::energy, -1, {"kinetic", "total", "external_work"}),
                   test::output_request("ball.velocity", Kind::segment_velocity, 0, {"x", "y", "z"})};
  test::use_precise_adams(model.solver);
  model.solver.end_time = 0.15;
  model.solver.output_interval = 1e-3;
  finalize_model(model);
  return model;
}

double scalar_of(const Results& results, const std::string& name) {
  if (const Scalar* scalar = results.find_scalar(name)) return scalar->value;
  ADD_FAILURE() << "no scalar " << name;
  return 0.0;
}

TEST(ExternalWork, AFreeBallLeftBehindByTheVehicleGainsHalfMDeltaVSquaredClosedForm) {
  const Model model = ball_in_a_vehicle(false);
  const Results results = simulate(model);
  const auto& work = results.find_channel("energy.external_work")->values;
  const auto& kinetic = results.find_channel("energy.kinetic")->values;
  const double initial_kinetic = 0.5 * ball_mass * 0.3 * 0.3;
  const double full = 0.5 * ball_mass * crash_speed * crash_speed;
  for (std::size_t k = 0; k < results.time.size(); ++k) {
    // In the vehicle the ball's velocity is v0 - dv(t); the inertial force's work is the change of
    // its kinetic energy, m (|v0 - dv|^2 - |v0|^2) / 2.
    const Vec3 relative = Vec3(0.3, 0.0, 0.0) - vehicle_velocity_change(model.vehicle, results.time[k]);
    const double expected = 0.5 * ball_mass * relative.squaredNorm() - initial_kinetic;
    ASSERT_NEAR(work[k], expected, 1e-7 * full) << "t = " << results.time[k];
    ASSERT_NEAR(kinetic[k] - initial_kinetic, expected, 1e-7 * full) << "t = " << results.time[k];
  }
  EXPECT_NEAR(work.back(), 0.5 * ball_mass * ((0.3 + crash_speed) * (0.3 + crash_speed) - 0.3 * 0.3), 1e-7 * full);
  EXPECT_LT(scalar_of(results, "energy.largest_imbalance"), 1e-7 * full);
  EXPECT_NEAR(scalar_of(results, "energy.balance_scale"), kinetic.back(), 1e-7 * full) << "the largest energy at play";
}

TEST(ExternalWork, WithGravityAndABouncingContactTheBalanceStillCloses) {
  const Results results = simulate(ball_in_a_vehicle(true));
  const auto& work = results.find_channel("energy.external_work")->values;
  const auto& total = results.find_channel("energy.total")->values;
  // The ball is thrown forward at the vehicle's deceleration and the work is of the order of the
  // closed form above; the floor's contact books its own work as dissipated energy.
  EXPECT_GT(work.back(), 0.5 * 0.5 * ball_mass * crash_speed * crash_speed);
  for (std::size_t k = 0; k < results.time.size(); ++k)
    ASSERT_NEAR(total[k] - total[0], work[k], 1e-6 * work.back()) << "t = " << results.time[k];
  EXPECT_LT(scalar_of(results, "energy.largest_imbalance"), 1e-6 * scalar_of(results, "energy.balance_scale"));
}

TEST(ExternalWork, WithoutAVehicleThereIsNoWork) {
  Model model = ball_in_a_vehicle(true);
  model.vehicle.kind = VehicleMotion::Kind::none;
  const Results results = simulate(model);
  for (double value : results.find_channel("energy.external_work")->values) ASSERT_EQ(value, 0.0);
}

TEST(QuaternionNormDrift, IsTheLargestDepartureFromUnitLength) {
  Model model = ball_in_a_vehicle(false);
  State state = make_state(model);
  EXPECT_NEAR(quaternion_norm_drift(model, state), 0.0, 1e-15);
  // The free joint's quaternion follows its three position coordinates.
  state.positions.segment<4>(3) *= 1.02;
  EXPECT_NEAR(quaternion_norm_drift(model, state), 0.02, 1e-12);
  state.positions.segment<4>(3) *= 0.97 / 1.02;
  EXPECT_NEAR(quaternion_norm_drift(model, state), 0.03, 1e-12);
}

} // namespace
} // namespace cvs
