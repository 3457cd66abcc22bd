// What the effects on a joint's springs share: the check that the joint has springs and the
// torque term they add on each spring axis.
#pragma once

#include "core/model.hpp"

#include <string>

namespace cvs {

// Why an effect on a joint's springs cannot attach to `joint`, "" if it can (every joint but a free one).
std::string joint_has_spring(const Model& model, int joint);

// Adds `torque` with `parameters` on every spring axis of `joint` (spring_axis_count of its type).
void add_torque_on_spring_axes(Joint& joint, JointTorqueFunction torque, const EffectParameters& parameters);

// A descriptor's `enable` that adds `torque` on every spring axis of the joint.
template <JointTorqueFunction torque>
void enable_on_spring_axes(Model& model, int joint, const EffectParameters& parameters) {
  add_torque_on_spring_axes(model.joints[joint], torque, parameters);
}

} // namespace cvs
