#include "core/seated_equilibrium.hpp"

#include "core/simulate.hpp"
#include "tests/core/test_models.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace cvs {
namespace {

// A body on the floor z = 0 (normal up), its ellipsoid of these semi-axes pressed by a linear
// force-deflection k d; the floor's contact "floor".
Model body_on_floor(const Vec3& semi_axes, double pitch, double stiffness) {
  Model model = test::sphere_over_floor("body_on_floor", 2.0, 0.1, Vec3(0.0, 0.0, -semi_axes.z()), Vec3::Zero(),
                                        test::linear_force_deflection(stiffness));
  model.segments[0].ellipsoids[0].semi_axes = semi_axes;
  model.initial_state[0].relative_rotation = ypr_matrix(0.0, pitch, 0.0);
  model.seating.enabled = true;
  model.solver.end_time = 0.01;
  model.solver.output_interval = 0.001;
  finalize_model(model);
  return model;
}

TEST(SeatedEquilibrium, OneEllipsoidSettlesOnAPlaneWhereItsForceCarriesItsWeightAnalytic) {
  const double stiffness = 2.0e4;
  Model model = body_on_floor(Vec3(0.2, 0.15, 0.1), 0.0, stiffness);
  model.seating.move = {false, true, false};
  const SeatedEquilibrium seated = settle_seated_occupant(model);
  const double weight = 2.0 * standard_gravity;
  EXPECT_NEAR(seated.vertical_contact_force, weight, 1e-8 * weight);
  // F(d) = k d = W: the CG sits W / k below the untouched height.
  EXPECT_NEAR(model.initial_state[0].position.z(), -0.1 + weight / stiffness, 1e-10);
  EXPECT_LT(seated.largest_acceleration, 1e-8 * standard_gravity);
}

TEST(SeatedEquilibrium, AFlatEllipsoidRocksOntoItsShortAxis) {
  // Pitched 10 deg on its long x axis the body rocks back until its short (z) axis is vertical
  // (on a frictionless floor x is neutral, so it stays out of the balance).
  Model model = body_on_floor(Vec3(0.3, 0.2, 0.1), 10.0 * std::numbers::pi / 180.0, 2.0e4);
  model.seating.move = {false, true, true};
  const SeatedEquilibrium seated = settle_seated_occupant(model);
  EXPECT_NEAR(ypr_angles(model.initial_state[0].relative_rotation).y(), 0.0, 1e-7);
  EXPECT_NEAR(seated.root_pitch_change, -10.0 * std::numbers::pi / 180.0, 1e-7);
  EXPECT_LT(seated.largest_acceleration, 1e-6 * standard_gravity);
}

// The body on the floor with a 1 kg bar on a locked pin sticking out 0.2 m (pin to the bar's CG)
// at either end along x, so that their moments on the body cancel; each lock holds m g r.
Model body_with_two_bars(double locked_max_torque) {
  Model model = body_on_floor(Vec3(0.3, 0.3, 0.1), 0.0, 2.0e4);
  for (double side : {1.0, -1.0}) {
    model.segments.push_back(test::make_segment(side > 0 ? "front_bar" : "rear_bar", 1.0, Vec3(0.01, 0.01, 0.001)));
    Joint pin = test::make_joint(side > 0 ? "front_pin" : "rear_pin", JointType::pin, 0,
                                 static_cast<int>(model.segments.size()) - 1, Vec3(0.3 * side, 0.0, -0.1),
                                 Vec3(-0.2 * side, 0.0, 0.0));
    pin.initially_locked[0] = true;
    pin.axes[0].damping.locked_max_torque = locked_max_torque;
    model.joints.push_back(pin);
    model.initial_state.push_back({});
  }
  model.seating.move = {false, true, false};
  finalize_model(model);
  return model;
}

TEST(SeatedEquilibrium, UnsetLockedTorqueBecomesOneAndAHalfTimesTheStaticTorqueAnalytic) {
  Model model = body_with_two_bars(0.0);
  const SeatedEquilibrium seated = settle_seated_occupant(model);
  ASSERT_EQ(seated.locked_torques.size(), 2u);
  for (int j : {1, 2}) {
    EXPECT_NEAR(seated.locked_torques[j - 1].static_torque, 1.0 * standard_gravity * 0.2, 1e-9);
    EXPECT_NEAR(model.joints[j].axes[0].damping.locked_max_torque, 1.5 * standard_gravity * 0.2, 1e-9);
  }
  EXPECT_NEAR(seated.vertical_contact_force, 4.0 * standard_gravity, 1e-8);
  EXPECT_EQ(seated.unlocked_at_start, 0);
}

TEST(SeatedEquilibrium, ATableMaximumBelowTheStaticTorqueBreaksTheLockAndFailsTheStart) {
  const Model model = body_with_two_bars(1.0); // N m, below the 1.96 N m each lock must hold
  Model copy = model;
  const SeatedEquilibrium seated = settle_seated_occupant(copy);
  EXPECT_GE(seated.unlocked_at_start, 1);
  EXPECT_GT(seated.largest_acceleration, 0.05 * standard_gravity);
  try {
    simulate(model);
    FAIL() << "the start was accepted";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("seating equilibrium not accepted"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("locked axes break at the start"), std::string::npos) << error.what();
  }
}

TEST(SeatedEquilibrium, ARunStartsFromTheSettledStateAndSaysItsFigures) {
  Model model = body_on_floor(Vec3(0.2, 0.15, 0.1), 0.0, 2.0e4);
  model.seating.move = {false, true, false};
  model.outputs.push_back(test::output_request("body", OutputRequest::Kind::segment_position, 0, {"z"}));
  const Results results = simulate(model);
  // Settled, the body stays where it rests.
  const Channel* z = results.find_channel("body.z");
  ASSERT_NE(z, nullptr);
  EXPECT_NEAR(z->values.back(), z->values.front(), 1e-9);
  EXPECT_NEAR(z->values.front(), -0.1 + 2.0 * standard_gravity / 2.0e4, 1e-9);
  bool said = false;
  for (const Scalar& scalar : results.scalars) said |= scalar.name == "seating.vertical_force";
  EXPECT_TRUE(said);
}

} // namespace
} // namespace cvs
