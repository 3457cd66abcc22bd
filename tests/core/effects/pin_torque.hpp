// The torque of a model's first joint, a pin, as the joint effects' tests measure it.
#pragma once

#include "core/joint_torque.hpp"
#include "core/kinematics.hpp"
#include "core/model.hpp"
#include "core/state.hpp"

namespace cvs::test {

// The pin's torque on its axis (resisting a positive angle) at the state's angle and rate.
inline double pin_torque_now(const Model& model, State& state) {
  compute_kinematics(model, state);
  compute_joint_torques(model, state);
  return -state.joints[0].generalized_force[0];
}

// The same at `angle` and `rate`.
inline double pin_torque_at(const Model& model, State& state, double angle, double rate) {
  state.positions[0] = angle;
  state.velocities[0] = rate;
  return pin_torque_now(model, state);
}

// The same at the model's initial state.
inline double initial_pin_torque(const Model& model) {
  State state = make_state(model);
  return pin_torque_now(model, state);
}

} // namespace cvs::test
