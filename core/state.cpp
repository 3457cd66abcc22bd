#include "core/state.hpp"

#include <Eigen/Geometry>

namespace cvs {

int position_count_of(JointType type) {
  switch (type) {
    case JointType::free: return 7;
    case JointType::ball: return 4;
    case JointType::pin: return 1;
    case JointType::euler: return 3;
  }
  return 0;
}

int velocity_count_of(JointType type) {
  switch (type) {
    case JointType::free: return 6;
    case JointType::ball: return 3;
    case JointType::pin: return 1;
    case JointType::euler: return 3;
  }
  return 0;
}

namespace {
// Quaternion (w, x, y, z) of the rotation whose matrix has the child axes as columns.
Eigen::Vector4d quaternion_of_axes(const Mat3& columns_are_child_axes) {
  const Eigen::Quaterniond q(columns_are_child_axes);
  return {q.w(), q.x(), q.y(), q.z()};
}
} // namespace

State make_state(const Model& model) {
  State state;
  const int joint_count = static_cast<int>(model.joints.size());
  state.layout.resize(joint_count);
  int position_offset = 0, velocity_offset = 0;
  for (int j = 0; j < joint_count; ++j) {
    JointLayout& layout = state.layout[j];
    layout.position_offset = position_offset;
    layout.position_count = position_count_of(model.joints[j].type);
    layout.velocity_offset = velocity_offset;
    layout.velocity_count = velocity_count_of(model.joints[j].type);
    position_offset += layout.position_count;
    velocity_offset += layout.velocity_count;
  }
  state.position_size = position_offset;
  state.velocity_size = velocity_offset;
  state.positions = Eigen::VectorXd::Zero(position_offset);
  state.velocities = Eigen::VectorXd::Zero(velocity_offset);
  state.position_derivatives = Eigen::VectorXd::Zero(position_offset);
  state.accelerations = Eigen::VectorXd::Zero(velocity_offset);
  state.locked.assign(joint_count, {false, false, false});
  state.joints.resize(joint_count);
  state.segments.resize(model.segments.size());
  for (std::size_t s = 0; s < model.segments.size(); ++s)
    state.segments[s].spatial_inertia = spatial_inertia_at_cg(model.segments[s].mass, model.segments[s].inertia);

  for (const Plane& plane : model.planes)
    state.planes.push_back(plane_from_points(plane.corner_1, plane.corner_2, plane.corner_3));
  state.contacts.resize(model.contacts.size());
  state.contact_histories.resize(model.contacts.size());

  for (int j = 0; j < joint_count; ++j) {
    const Joint& joint = model.joints[j];
    const JointInitialState& initial = model.initial_state[j];
    const JointLayout& layout = state.layout[j];
    auto q = state.positions.segment(layout.position_offset, layout.position_count);
    auto v = state.velocities.segment(layout.velocity_offset, layout.velocity_count);
    switch (joint.type) {
      case JointType::free: {
        q.head<3>() = initial.position;
        q.tail<4>() = quaternion_of_axes(initial.relative_rotation.transpose());
        v.head<3>() = initial.relative_rotation * initial.angular_velocity;
        v.tail<3>() = initial.relative_rotation * initial.linear_velocity;
        break;
      }
      case JointType::ball:
        q = quaternion_of_axes(initial.relative_rotation.transpose());
        v = initial.rates;
        state.locked[j][0] = joint.initially_locked[0];
        break;
      case JointType::pin:
        q[0] = initial.angles[0];
        v[0] = initial.rates[0];
        state.locked[j][0] = joint.initially_locked[0];
        break;
      case JointType::euler:
        q = initial.angles;
        v = initial.rates;
        state.locked[j] = joint.initially_locked;
        break;
    }
    // A locked dof does not move relative to its parent.
    for (int d = 0; d < layout.velocity_count; ++d)
      if (dof_locked(model, state, j, d)) v[d] = 0.0;
  }
  return state;
}

} // namespace cvs
