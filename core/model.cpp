#include "core/model.hpp"

#include <stdexcept>

namespace cvs {

int spring_axis_count(JointType type) {
  switch (type) {
    case JointType::free: return 0;
    case JointType::ball: return 2;
    case JointType::pin: return 1;
    case JointType::euler: return 3;
  }
  return 0;
}

void finalize_model(Model& model) {
  const int segment_count = static_cast<int>(model.segments.size());
  for (auto& segment : model.segments) {
    if (!(segment.mass > 0.0)) throw std::invalid_argument("segment " + segment.name + ": mass must be positive");
    // I = P^T diag(I_principal) P, with P's rows the principal axes in segment axes.
    segment.inertia = segment.principal_axes.transpose() * segment.principal_moments.asDiagonal() *
                      segment.principal_axes;
  }
  model.joint_of_segment.assign(segment_count, -1);
  std::vector<bool> placed(segment_count, false);
  for (int j = 0; j < static_cast<int>(model.joints.size()); ++j) {
    const Joint& joint = model.joints[j];
    if (joint.child < 0 || joint.child >= segment_count)
      throw std::invalid_argument("joint " + joint.name + ": child segment out of range");
    if (joint.parent != reference_frame && (joint.parent < 0 || joint.parent >= segment_count))
      throw std::invalid_argument("joint " + joint.name + ": parent segment out of range");
    if (model.joint_of_segment[joint.child] != -1)
      throw std::invalid_argument("joint " + joint.name + ": segment " + model.segments[joint.child].name +
                                  " already has a joint (closed loops are not supported)");
    if (joint.parent != reference_frame && !placed[joint.parent])
      throw std::invalid_argument("joint " + joint.name + ": parent " + model.segments[joint.parent].name +
                                  " must come before its child in tree order");
    model.joint_of_segment[joint.child] = j;
    placed[joint.child] = true;
  }
  for (int s = 0; s < segment_count; ++s)
    if (model.joint_of_segment[s] == -1)
      throw std::invalid_argument("segment " + model.segments[s].name + " has no joint");
  if (model.initial_state.size() != model.joints.size()) model.initial_state.resize(model.joints.size());
}

} // namespace cvs
