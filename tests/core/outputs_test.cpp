#include "core/outputs.hpp"

#include "core/effects/effect.hpp"
#include "core/forward_dynamics.hpp"
#include "core/simulate.hpp"
#include "core/vehicle_motion.hpp"
#include "tests/core/test_models.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace cvs {
namespace {

TEST(PointAcceleration, SpinningPendulumPointHasCentripetalAndTangentialParts) {
  // Pin pendulum at rest angle 0 turning at w: a point a distance d below the pivot accelerates
  // w^2 d towards the pivot and alpha d sideways (alpha from the dynamics).
  const double m = 3.0, i = 0.2, r = 0.4, w = 2.0, angle = 0.3;
  const Model model = test::pin_pendulum(m, i, r, angle, w);
  State state = make_state(model);
  forward_dynamics(model, state);
  const double alpha = state.accelerations[0];
  const Vec3 point(0.0, 0.0, 0.1); // 0.1 m below the CG: d = r + 0.1 from the pivot
  const double d = r + 0.1;
  const Vec3 acceleration = point_acceleration(state, 0, point); // segment axes
  EXPECT_NEAR(acceleration.z(), -w * w * d, 1e-10);
  // A positive rate about y turns z into x: a point below the pivot (+z) moves towards +x.
  EXPECT_NEAR(acceleration.x(), alpha * d, 1e-10);
}

TEST(Accelerometer, ReadsTheAccelerationAlongItsOwnPitchedAxes) {
  // A body falling freely reads (0,0,g) in reference axes; an accelerometer pitched 6 deg
  // (the chest accelerometer of the report's run 8) reads it rotated.
  Model model;
  model.segments.push_back(test::make_segment("body", 2.0, Vec3(0.3, 0.2, 0.1)));
  model.joints.push_back(test::make_joint("free", JointType::free, reference_frame, 0, Vec3::Zero(), Vec3::Zero()));
  model.initial_state.resize(1);
  OutputRequest sensor = test::output_request("chest", OutputRequest::Kind::accelerometer, 0, {"x", "z", "r"});
  sensor.sensor_axes = ypr_matrix(0.0, 6.0 * degree, 0.0);
  model.outputs.push_back(sensor);
  model.solver.end_time = 0.01;
  model.solver.output_interval = 0.01;
  finalize_model(model);
  const Results results = simulate(model);
  const double g = standard_gravity;
  EXPECT_NEAR(results.find_channel("chest.x")->values[0], -g * std::sin(6.0 * degree), 1e-9);
  EXPECT_NEAR(results.find_channel("chest.z")->values[0], g * std::cos(6.0 * degree), 1e-9);
  EXPECT_NEAR(results.find_channel("chest.r")->values[0], g, 1e-9);
}

// Sensors do not act on the dynamics: a sensor effect (a ringing mode, a rotated mount) applied
// to a finished run's rigid-body records gives the run made with it, sample for sample.
TEST(Accelerometer, SensorEffectsAppliedAfterTheRunEqualARunWithThem) {
  Model model = test::pin_pendulum(3.0, 0.2, 0.4, 0.6, 2.0);
  model.outputs.push_back(test::output_request("arm", OutputRequest::Kind::accelerometer, 0, {"x", "z", "r"}));
  model.outputs.back().point = Vec3(0.0, 0.0, 0.1);
  model.outputs.push_back(test::output_request("angle", OutputRequest::Kind::joint_angle, 0, {"flexure"}));
  model.solver.end_time = 0.3;
  model.solver.output_interval = 1e-3;
  const Results plain = simulate(model);
  Model sensed = model;
  EffectParameters ring{};
  ring[0] = 40.0; // Hz
  ring[1] = 0.05;
  ring[2] = 0.8;
  enable_effect(sensed, {"structural_mode", "body", ring});
  enable_effect(sensed, {"sensor_misalignment", "arm", {0.0, 0.1, 0.0, 0.0, 0.0, 0.0}});
  const Results direct = simulate(sensed);
  Results after = plain;
  apply_sensor_terms(sensed, after);
  for (const char* name : {"arm.x", "arm.z", "arm.r", "angle.flexure"}) {
    const std::vector<double>& expected = direct.find_channel(name)->values;
    const std::vector<double>& got = after.find_channel(name)->values;
    ASSERT_EQ(got.size(), expected.size()) << name;
    for (std::size_t k = 0; k < got.size(); ++k) EXPECT_NEAR(got[k], expected[k], 1e-12 * (1.0 + std::abs(expected[k]))) << name << " " << k;
  }
  // The effects did change the reading, and applying the plain model's (none) restores it.
  EXPECT_GT(std::abs(after.find_channel("arm.x")->values[100] - plain.find_channel("arm.x")->values[100]), 1e-3);
  apply_sensor_terms(model, after);
  EXPECT_EQ(after.find_channel("arm.x")->values, plain.find_channel("arm.x")->values);
}

// A run whose outputs are positions and orientations only skips the dynamics at each sample; its
// channels are the ones a run that also records an accelerometer gives, sample for sample.
TEST(OutputRecorder, KinematicOutputsAloneRecordWhatTheyRecordBesideDynamicOnes) {
  Model kinematic = test::pin_pendulum(3.0, 0.2, 0.4, 0.6, 2.0);
  kinematic.outputs.push_back(test::output_request("body", OutputRequest::Kind::segment_orientation, 0, {"pitch"}));
  kinematic.outputs.push_back(test::output_request("cg", OutputRequest::Kind::segment_position, 0, {"x", "z"}));
  kinematic.solver.end_time = 0.3;
  kinematic.solver.output_interval = 1e-3;
  Model both = kinematic;
  both.outputs.push_back(test::output_request("arm", OutputRequest::Kind::accelerometer, 0, {"x"}));
  ASSERT_FALSE(output_needs_dynamics(OutputRequest::Kind::segment_orientation));
  ASSERT_TRUE(output_needs_dynamics(OutputRequest::Kind::accelerometer));
  ASSERT_TRUE(output_needs_dynamics(OutputRequest::Kind::joint_angle)) << "joint angles come with the joint torques";
  const Results alone = simulate(kinematic), beside = simulate(both);
  for (const char* name : {"body.pitch", "cg.x", "cg.z"}) {
    ASSERT_NE(alone.find_channel(name), nullptr) << name;
    EXPECT_EQ(alone.find_channel(name)->values, beside.find_channel(name)->values) << name;
  }
  EXPECT_GT(std::abs(alone.find_channel("body.pitch")->values.back() - alone.find_channel("body.pitch")->values.front()), 0.05)
      << "the pendulum swings";
}

TEST(VehicleMotion, HalfSineRemovesTheInitialSpeedOverItsDuration) {
  VehicleMotion vehicle;
  vehicle.kind = VehicleMotion::Kind::half_sine;
  vehicle.initial_speed = 13.4;
  vehicle.duration = 0.1;
  // Trapezoid integral of the acceleration equals the closed-form velocity change.
  double integral = 0.0;
  const int n = 100000;
  for (int k = 0; k < n; ++k) {
    const double t0 = 0.1 * k / n, t1 = 0.1 * (k + 1) / n;
    integral += 0.5 * (vehicle_acceleration(vehicle, t0).x() + vehicle_acceleration(vehicle, t1).x()) * (t1 - t0);
  }
  EXPECT_NEAR(integral, -13.4, 1e-6);
  EXPECT_NEAR(vehicle_velocity_change(vehicle, 0.1).x(), -13.4, 1e-12);
  EXPECT_NEAR(vehicle_velocity_change(vehicle, 0.05).x(), -6.7, 1e-12);
  EXPECT_EQ(vehicle_acceleration(vehicle, 0.2).norm(), 0.0);
  EXPECT_NEAR(vehicle_acceleration(vehicle, 0.05).x(), -std::numbers::pi * 13.4 / 0.2, 1e-9);
}

TEST(VehicleMotion, FreeBodyInADeceleratingVehicleMovesForwardRelativeToIt) {
  // No gravity: a free body stays at rest inertially, so relative to a vehicle decelerating
  // at a(t) it gains exactly the vehicle's lost speed, and its inertial acceleration is zero.
  Model model;
  model.gravity.setZero();
  model.segments.push_back(test::make_segment("body", 2.0, Vec3(0.3, 0.2, 0.1)));
  model.joints.push_back(test::make_joint("free", JointType::free, reference_frame, 0, Vec3::Zero(), Vec3::Zero()));
  model.initial_state.resize(1);
  model.vehicle.kind = VehicleMotion::Kind::table;
  model.vehicle.table_time = {0.0, 0.02, 0.08, 0.1};
  model.vehicle.table_deceleration = {0.0, 20.0 * standard_gravity, 20.0 * standard_gravity, 0.0};
  using Kind = OutputRequest::Kind;
  model.outputs = {test::output_request("v", Kind::segment_velocity, 0, {"x"}),
                   test::output_request("a", Kind::segment_acceleration, 0, {"x"})};
  model.solver.method = IntegrationMethod::adams;
  model.solver.end_time = 0.12;
  model.solver.output_interval = 0.01;
  model.solver.max_step = 0.001;
  finalize_model(model);
  const Results results = simulate(model);
  const auto& v = results.find_channel("v.x")->values;
  for (std::size_t k = 0; k < results.time.size(); ++k) {
    EXPECT_NEAR(v[k], -vehicle_velocity_change(model.vehicle, results.time[k]).x(), 1e-6) << results.time[k];
    EXPECT_NEAR(results.find_channel("a.x")->values[k], 0.0, 1e-9);
  }
  EXPECT_NEAR(v.back(), 0.08 * 20.0 * standard_gravity, 1e-6);
}

} // namespace
} // namespace cvs

namespace cvs {
namespace {

TEST(PlaneForces, SumTheContactsOnOnePlaneAndSplitThemOnItsNormal) {
  // A sphere resting on the floor (seated there by the balance) with friction: the floor's summed
  // force is its weight, straight up (Z down: along the floor's normal, -z).
  Model model = test::sphere_over_floor("resting", 2.0, 0.1, Vec3(0.0, 0.0, -0.1), Vec3::Zero(),
                                        test::linear_force_deflection(2.0e4));
  model.contacts[0].friction = constant_function(0.3);
  model.seating.enabled = true;
  model.seating.move = {false, true, false};
  model.solver.end_time = 0.01;
  model.solver.output_interval = 0.005;
  OutputRequest floor;
  floor.name = "floor";
  floor.kind = OutputRequest::Kind::plane_forces;
  floor.plane = 0;
  floor.components = {"normal", "tangential", "total", "z"};
  model.outputs.push_back(floor);
  finalize_model(model);
  const Results results = simulate(model);
  const double weight = 2.0 * standard_gravity;
  EXPECT_NEAR(results.find_channel("floor.normal")->values.back(), weight, 1e-6 * weight);
  EXPECT_NEAR(results.find_channel("floor.total")->values.back(), weight, 1e-6 * weight);
  EXPECT_NEAR(results.find_channel("floor.z")->values.back(), -weight, 1e-6 * weight);
  EXPECT_LT(results.find_channel("floor.tangential")->values.back(), 1e-9 * weight);
}

} // namespace
} // namespace cvs
