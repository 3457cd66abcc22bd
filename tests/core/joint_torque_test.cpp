// Joint torques' angles near their singular points (core/joint_torque).
#include "core/forward_dynamics.hpp"
#include "tests/core/test_models.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cvs {
namespace joint_torque_test {

// A ball joint flexed by `angle` about its x axis, with a linear flexure spring.
Model flexed_ball(double angle) {
  Model model;
  model.segments.push_back(test::make_segment("body", 2.0, Vec3(0.02, 0.02, 0.01)));
  Joint joint = test::make_joint("ball", JointType::ball, reference_frame, 0, Vec3::Zero(), Vec3(0.0, 0.0, -0.1));
  joint.axes[0].spring.linear = 10.0;
  model.joints.push_back(joint);
  JointInitialState initial;
  initial.relative_rotation = passive_x(angle);
  model.initial_state.push_back(initial);
  finalize_model(model);
  return model;
}

// The flexure is atan2 of its sine and cosine: acos of the cosine alone reads 0 below about
// 1e-8 rad and 1.5e-8 rad just above, a step in the spring's torque near a straight joint.
TEST(BallJointTorque, FlexureIsResolvedDownToTinyAngles) {
  for (double angle : {1e-10, 3e-9, 1e-6, 0.3, 2.5}) {
    const Model model = flexed_ball(angle);
    State state = make_state(model);
    forward_dynamics(model, state);
    EXPECT_NEAR(state.joints[0].angles[0], angle, 1e-12 * angle) << angle;
    // The spring's torque on the body, 10 N m/rad times the flexure, about the flexure axis.
    EXPECT_NEAR(state.joints[0].torque_on_child.norm(), 10.0 * angle, 1e-10 * angle) << angle;
  }
}

} // namespace joint_torque_test
} // namespace cvs
