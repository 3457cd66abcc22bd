#include "core/joint_events.hpp"

#include "core/forward_dynamics.hpp"
#include "core/kinematics.hpp"
#include "core/simulate.hpp"
#include "tests/core/test_models.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cvs {
namespace {

OutputRequest pitch_rate_output(int segment) {
  return test::output_request("body.angular_velocity", OutputRequest::Kind::segment_angular_velocity, segment, {"y"});
}

TEST(JointEvents, LockedPinUnlocksWhenItsHoldingTorqueReachesTheMaximum) {
  // A body locked on a pin under a vehicle deceleration growing as c*t: the lock holds
  // m * c * t * r about y (gravity acts along the arm), so it breaks at t* = T_max / (m c r).
  const double m = 2.0, r = 0.3, c = 50.0, maximum = 6.0;
  Model model = test::pin_pendulum(m, 0.05, r, 0.0, 0.0);
  model.joints[0].initially_locked[0] = true;
  model.joints[0].axes[0].damping.locked_max_torque = maximum;
  model.vehicle.kind = VehicleMotion::Kind::table;
  model.vehicle.table_time = {0.0, 1.0};
  model.vehicle.table_deceleration = {0.0, c};
  model.solver.end_time = 0.5;
  model.solver.output_interval = 1e-3;
  model.outputs.push_back(pitch_rate_output(0));
  const Results results = simulate(model);
  EXPECT_EQ(results.solver.events, 1);
  const double unlock_time = maximum / (m * c * r);
  const auto& rate = results.find_channel("body.angular_velocity.y")->values;
  for (std::size_t i = 0; i < results.time.size(); ++i) {
    if (results.time[i] < unlock_time - 1e-3) {
      EXPECT_EQ(rate[i], 0.0) << "t = " << results.time[i];
    }
    if (results.time[i] > unlock_time + 2e-3) {
      EXPECT_NE(rate[i], 0.0) << "t = " << results.time[i];
    }
  }
}

TEST(JointEvents, LockingConservesMomentumAndStopsTheRelativeMotion) {
  // Two free-floating bodies on a ball joint; locking it is a plastic impulse (ATB IMPLS2).
  Model model;
  model.segments.push_back(test::make_segment("a", 3.0, Vec3(0.1, 0.2, 0.15)));
  model.segments.push_back(test::make_segment("b", 1.0, Vec3(0.02, 0.03, 0.01), Vec3(0.3, 0.1, 0.0)));
  model.gravity.setZero();
  model.joints.push_back(test::make_joint("free", JointType::free, reference_frame, 0, Vec3::Zero(), Vec3::Zero()));
  model.joints.push_back(test::make_joint("ab", JointType::ball, 0, 1, Vec3(0.1, 0, -0.2), Vec3(0, 0.02, 0.15)));
  model.joints[1].axes[0].damping.unlocked_min_speed = 0.5;
  JointInitialState root, ball;
  root.angular_velocity = Vec3(0.3, 1.0, -0.5);
  root.linear_velocity = Vec3(0.2, 0.0, 0.1);
  ball.rates = Vec3(2.0, -1.0, 3.0);
  model.initial_state = {root, ball};
  finalize_model(model);
  State state = make_state(model);
  compute_kinematics(model, state);
  auto momentum = [&] {
    Vec3 linear = Vec3::Zero(), angular = Vec3::Zero();
    for (int s = 0; s < 2; ++s) {
      const SegmentWorkspace& segment = state.segments[s];
      const Vec3 velocity = segment.attitude.transpose() * segment.velocity.tail<3>();
      const Vec3 spin = segment.attitude.transpose() * (model.segments[s].inertia * segment.velocity.head<3>());
      linear += model.segments[s].mass * velocity;
      angular += spin + segment.position.cross(model.segments[s].mass * velocity);
    }
    return std::pair{linear, angular};
  };
  const auto before = momentum();
  apply_joint_event(model, state, {JointEvent::Kind::lock_by_speed, 1, 0, -1});
  const auto after = momentum();
  EXPECT_TRUE(state.locked[1][0]);
  EXPECT_LT(state.velocities.tail<3>().norm(), 1e-14);
  EXPECT_LT((before.first - after.first).norm(), 1e-12);
  EXPECT_LT((before.second - after.second).norm(), 1e-12);
}

TEST(JointEvents, StopImpulseReversesTheRateWithTheRestitutionCoefficient) {
  // A pin pendulum without gravity turns at w0 into a 20 deg stop with CREST = (1 + e)/2;
  // the impulse leaves it turning back at -e w0 (ATB IMPULS).
  const double w0 = 2.0, e = 0.5, stop = 20.0 * degree;
  Model model = test::pin_pendulum(2.0, 0.05, 0.3, 0.0, w0);
  model.gravity.setZero();
  model.joints[0].axes[0].spring.stop = stop;
  model.joints[0].axes[0].damping.restitution = (1.0 + e) / 2.0;
  model.solver.end_time = 0.3;
  model.solver.output_interval = 1e-3;
  model.solver.relative_tolerance = 1e-10;
  model.solver.absolute_tolerance = 1e-12;
  model.outputs.push_back(pitch_rate_output(0));
  const Results results = simulate(model);
  EXPECT_EQ(results.solver.events, 1);
  const double impact = stop / w0;
  const auto& rate = results.find_channel("body.angular_velocity.y")->values;
  for (std::size_t i = 0; i < results.time.size(); ++i) {
    if (results.time[i] < impact - 1e-3) {
      EXPECT_NEAR(rate[i], w0, 1e-9);
    }
    if (results.time[i] > impact + 1e-3) {
      EXPECT_NEAR(rate[i], -e * w0, 1e-9);
    }
  }
}

TEST(JointEvents, DampedPinRelocksWhenItsSpeedFallsBelowTheMinimum) {
  // No gravity, viscous damping c: the rate decays as w0 exp(-c t / J) with J = I + m r^2, so
  // the joint relocks at t* = (J / c) ln(w0 / w_min) and stays still afterwards.
  const double m = 2.0, i = 0.05, r = 0.3, c = 0.4, w0 = 3.0, minimum = 0.5;
  Model model = test::pin_pendulum(m, i, r, 0.0, w0);
  model.gravity.setZero();
  model.joints[0].axes[0].damping.viscous = c;
  model.joints[0].axes[0].damping.unlocked_min_speed = minimum;
  model.solver.end_time = 2.0; // relocks near 1.03 s
  model.solver.output_interval = 1e-3;
  model.solver.relative_tolerance = 1e-10;
  model.solver.absolute_tolerance = 1e-12;
  model.outputs.push_back(pitch_rate_output(0));
  const Results results = simulate(model);
  EXPECT_EQ(results.solver.events, 1);
  const double inertia = i + m * r * r;
  const double lock_time = inertia / c * std::log(w0 / minimum);
  const auto& rate = results.find_channel("body.angular_velocity.y")->values;
  for (std::size_t k = 0; k < results.time.size(); ++k) {
    const double t = results.time[k];
    if (t < lock_time - 1e-3) {
      EXPECT_NEAR(rate[k], w0 * std::exp(-c * t / inertia), 1e-7) << t;
    }
    if (t > lock_time + 1e-3) {
      EXPECT_EQ(rate[k], 0.0) << t;
    }
  }
}

} // namespace
} // namespace cvs
