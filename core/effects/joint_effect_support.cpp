#include "core/effects/joint_effect_support.hpp"

namespace cvs {

std::string joint_has_spring(const Model& model, int joint) {
  return model.joints[joint].type == JointType::free ? "a free joint has no spring" : "";
}

void add_torque_on_spring_axes(Joint& joint, JointTorqueFunction torque, const EffectParameters& parameters) {
  for (int axis = 0; axis < spring_axis_count(joint.type); ++axis) joint.torque_terms.push_back({axis, torque, parameters});
}

} // namespace cvs
