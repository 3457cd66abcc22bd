#include "core/kinematics.hpp"

#include "core/rotation.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace cvs {

// CVS/ATB's z-x-z sequence (ATB EULRAD: D = D(S) D(N) D(P), D(N) a turn about x).
Mat3 euler_joint_rotation(const Vec3& angles) {
  return passive_z(angles[2]) * passive_x(angles[1]) * passive_z(angles[0]);
}

namespace {

Mat3 rotation_from_quaternion(const double* wxyz) {
  Eigen::Quaterniond q(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
  q.normalize();
  // The quaternion's matrix has the child axes as columns; R (rows = child axes) is its transpose.
  return q.toRotationMatrix().transpose();
}

// Rotational dof columns [D2^T a; r_c x D2^T a] of the motion subspace, child segment frame.
void set_rotational_column(JointWorkspace& work, int column, const Joint& joint, const Vec3& axis_in_child_joint) {
  const Vec3 axis = joint.frame_in_child.transpose() * axis_in_child_joint;
  work.full_subspace.col(column).head<3>() = axis;
  work.full_subspace.col(column).tail<3>() = joint.location_in_child.cross(axis);
}

} // namespace

void compute_kinematics(const Model& model, State& state) {
  const int joint_count = static_cast<int>(model.joints.size());
  for (int j = 0; j < joint_count; ++j) {
    const Joint& joint = model.joints[j];
    const JointLayout& layout = state.layout[j];
    JointWorkspace& work = state.joints[j];
    const double* q = state.positions.data() + layout.position_offset;
    const auto v = state.velocities.segment(layout.velocity_offset, layout.velocity_count);
    work.full_subspace.setZero();
    work.subspace_derivative_product.setZero();

    if (joint.type == JointType::free) {
      work.relative_rotation = rotation_from_quaternion(q + 3);
      work.parent_to_child.rotation = work.relative_rotation;
      work.parent_to_child.translation = Vec3(q[0], q[1], q[2]);
      work.full_subspace.setIdentity();
    } else {
      switch (joint.type) {
        case JointType::ball:
          work.relative_rotation = rotation_from_quaternion(q);
          for (int c = 0; c < 3; ++c) set_rotational_column(work, c, joint, Vec3::Unit(c));
          break;
        case JointType::pin:
          work.relative_rotation = passive_y(q[0]);
          set_rotational_column(work, 0, joint, Vec3::UnitY());
          break;
        case JointType::euler: {
          const Mat3 spin_turn = passive_z(q[2]);
          const Mat3 nutation_turn = passive_x(q[1]);
          work.relative_rotation = spin_turn * nutation_turn * passive_z(q[0]);
          // Axes in child joint axes: precession (parent z), line of nodes, child z.
          const Vec3 nodes_before_spin = nutation_turn * Vec3::UnitZ();
          const Vec3 precession_axis = spin_turn * nodes_before_spin;
          const Vec3 nutation_axis = spin_turn * Vec3::UnitX();
          set_rotational_column(work, 0, joint, precession_axis);
          set_rotational_column(work, 1, joint, nutation_axis);
          set_rotational_column(work, 2, joint, Vec3::UnitZ());
          // Their rates of change in the child joint frame at the current angle rates
          // (d/dt passive_z(a) = -a' [e_z]x passive_z(a), likewise for x).
          const double precession_rate = v[0], nutation_rate = v[1], spin_rate = v[2];
          const Vec3 precession_axis_rate =
              -spin_rate * Vec3::UnitZ().cross(precession_axis) +
              spin_turn * (-nutation_rate * Vec3::UnitX().cross(nodes_before_spin));
          const Vec3 nutation_axis_rate = -spin_rate * Vec3::UnitZ().cross(nutation_axis);
          const Vec3 angular = joint.frame_in_child.transpose() *
                               (precession_rate * precession_axis_rate + nutation_rate * nutation_axis_rate);
          work.subspace_derivative_product.head<3>() = angular;
          work.subspace_derivative_product.tail<3>() = joint.location_in_child.cross(angular);
          break;
        }
        case JointType::free: break;
      }
      // Parent segment frame to child segment frame through the two joint frames.
      Mat3 turned, rotation;
      turned.noalias() = work.relative_rotation.lazyProduct(joint.frame_in_parent);
      rotation.noalias() = joint.frame_in_child.transpose().lazyProduct(turned);
      work.parent_to_child.rotation = rotation;
      work.parent_to_child.translation = joint.location_in_parent - rotation.transpose() * joint.location_in_child;
    }

    // Columns of the dofs free to move now.
    work.active_count = 0;
    for (int d = 0; d < layout.velocity_count; ++d)
      if (!dof_locked(model, state, j, d)) work.active_dofs[work.active_count++] = d;
    work.subspace.resize(6, work.active_count);
    for (int c = 0; c < work.active_count; ++c) work.subspace.col(c) = work.full_subspace.col(work.active_dofs[c]);

    work.joint_velocity.noalias() = work.full_subspace.leftCols(layout.velocity_count).lazyProduct(v);

    SegmentWorkspace& child = state.segments[joint.child];
    if (joint.parent == reference_frame) {
      child.attitude = work.parent_to_child.rotation;
      child.position = work.parent_to_child.translation;
      child.velocity = work.joint_velocity;
    } else {
      const SegmentWorkspace& parent = state.segments[joint.parent];
      child.attitude = work.parent_to_child.rotation * parent.attitude;
      child.position = parent.position + parent.attitude.transpose() * work.parent_to_child.translation;
      child.velocity = work.parent_to_child.apply_motion(parent.velocity) + work.joint_velocity;
    }
    work.velocity_product = work.subspace_derivative_product + cross_motion(child.velocity, work.joint_velocity);
  }
}

double quaternion_norm_drift(const Model& model, const State& state) {
  double drift = 0.0;
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    const JointType type = model.joints[j].type;
    if (type != JointType::ball && type != JointType::free) continue;
    const int offset = state.layout[j].position_offset + (type == JointType::free ? 3 : 0);
    drift = std::max(drift, std::abs(state.positions.segment<4>(offset).norm() - 1.0));
  }
  return drift;
}

} // namespace cvs
