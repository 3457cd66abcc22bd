#include "core/forward_dynamics.hpp"

#include "core/joint_torque.hpp"
#include "core/kinematics.hpp"
#include "core/vehicle_motion.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace cvs {

namespace {

// Gravity and the vehicle's non-inertial force, m (g - a_vehicle), at each CG in segment axes.
void apply_gravity_and_vehicle_forces(const Model& model, State& state) {
  state.vehicle_acceleration = vehicle_acceleration(model.vehicle, state.time);
  const Vec3 apparent_gravity = model.gravity - state.vehicle_acceleration;
  for (std::size_t s = 0; s < model.segments.size(); ++s) {
    SegmentWorkspace& segment = state.segments[s];
    segment.external_force.head<3>().setZero();
    segment.external_force.tail<3>() = model.segments[s].mass * (segment.attitude * apparent_gravity);
  }
}

// D^-1 of the symmetric positive-definite joint-space inertia D = S^T I^A S, by the closed forms
// Eigen has for fixed sizes up to 3 and a Cholesky factorization beyond.
void invert_joint_inertia(const SmallMatrix& inertia, SmallMatrix& inverse) {
  switch (inertia.rows()) {
    case 1: inverse(0, 0) = 1.0 / inertia(0, 0); break;
    case 2: inverse = Eigen::Matrix2d(inertia).inverse(); break;
    case 3: inverse = Eigen::Matrix3d(inertia).inverse(); break;
    case 6: inverse = Mat6(inertia).llt().solve(Mat6::Identity()); break;
    default: inverse = inertia.llt().solve(SmallMatrix::Identity(inertia.rows(), inertia.cols())); break;
  }
}

// The three passes of the articulated-body algorithm. With `dynamic_terms` false, velocity
// products and external forces are left out and only `impulse` (on `impulse_joint`) drives it.
void articulated_body_passes(const Model& model, State& state, bool dynamic_terms, int impulse_joint,
                             const Vec6& impulse) {
  const int joint_count = static_cast<int>(model.joints.size());
  // Outward: rigid-body inertia and bias force of each segment.
  for (int j = 0; j < joint_count; ++j) {
    JointWorkspace& work = state.joints[j];
    const SegmentWorkspace& child = state.segments[model.joints[j].child];
    work.articulated_inertia = child.spatial_inertia;
    if (dynamic_terms)
      work.articulated_bias =
          cross_force(child.velocity, child.spatial_inertia * child.velocity) - child.external_force;
    else
      work.articulated_bias.setZero();
  }
  // Inward: articulated inertias and biases.
  for (int j = joint_count - 1; j >= 0; --j) {
    JointWorkspace& work = state.joints[j];
    const int n = work.active_count;
    const Vec6 velocity_product = dynamic_terms ? work.velocity_product : Vec6::Zero();
    work.inertia_times_subspace.noalias() = work.articulated_inertia.lazyProduct(work.subspace);
    work.bias_force.resize(n);
    work.inverse_joint_inertia.resize(n, n);
    if (n > 0) {
      SmallMatrix joint_inertia(n, n);
      joint_inertia.noalias() = work.subspace.transpose().lazyProduct(work.inertia_times_subspace);
      invert_joint_inertia(joint_inertia, work.inverse_joint_inertia);
      for (int c = 0; c < n; ++c) {
        const int dof = work.active_dofs[c];
        const double generalized = dynamic_terms ? work.generalized_force[dof] : (j == impulse_joint ? impulse[dof] : 0.0);
        work.bias_force[c] = generalized - work.subspace.col(c).dot(work.articulated_bias);
      }
    }
    const int parent = model.joints[j].parent;
    if (parent == reference_frame) continue;
    Mat6 transmitted_inertia = work.articulated_inertia;
    Vec6 transmitted_bias = work.articulated_bias + work.articulated_inertia * velocity_product;
    if (n > 0) {
      const MotionSubspace u_d_inverse = work.inertia_times_subspace.lazyProduct(work.inverse_joint_inertia);
      transmitted_inertia.noalias() -= u_d_inverse.lazyProduct(work.inertia_times_subspace.transpose());
      transmitted_bias = work.articulated_bias + transmitted_inertia * velocity_product + u_d_inverse.lazyProduct(work.bias_force);
    }
    JointWorkspace& parent_work = state.joints[model.joint_of_segment[parent]];
    parent_work.articulated_inertia += inertia_to_parent(work.parent_to_child, transmitted_inertia);
    parent_work.articulated_bias += work.parent_to_child.apply_transpose_force(transmitted_bias);
  }
  // Outward: accelerations.
  for (int j = 0; j < joint_count; ++j) {
    JointWorkspace& work = state.joints[j];
    const Joint& joint = model.joints[j];
    const JointLayout& layout = state.layout[j];
    SegmentWorkspace& child = state.segments[joint.child];
    Vec6 acceleration = dynamic_terms ? work.velocity_product : Vec6::Zero();
    if (joint.parent != reference_frame)
      acceleration += work.parent_to_child.apply_motion(state.segments[joint.parent].acceleration);
    auto dof_accelerations = state.accelerations.segment(layout.velocity_offset, layout.velocity_count);
    dof_accelerations.setZero();
    const int n = work.active_count;
    if (n > 0) {
      SmallVector rhs(n);
      rhs.noalias() = work.bias_force - work.inertia_times_subspace.transpose().lazyProduct(acceleration);
      SmallVector joint_acceleration(n);
      joint_acceleration.noalias() = work.inverse_joint_inertia.lazyProduct(rhs);
      acceleration.noalias() += work.subspace.lazyProduct(joint_acceleration);
      for (int c = 0; c < n; ++c) dof_accelerations[work.active_dofs[c]] = joint_acceleration[c];
    }
    child.acceleration = acceleration;
  }
}

// dq/dt from v: quaternions by q' = q (x) (0, w) / 2, positions by the rotated CG velocity.
void compute_position_derivatives(const Model& model, State& state) {
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    const JointLayout& layout = state.layout[j];
    const double* q = state.positions.data() + layout.position_offset;
    const double* v = state.velocities.data() + layout.velocity_offset;
    double* qdot = state.position_derivatives.data() + layout.position_offset;
    auto quaternion_rate = [](const double* quaternion, const double* w, double* out) {
      out[0] = -0.5 * (quaternion[1] * w[0] + quaternion[2] * w[1] + quaternion[3] * w[2]);
      out[1] = 0.5 * (quaternion[0] * w[0] + quaternion[2] * w[2] - quaternion[3] * w[1]);
      out[2] = 0.5 * (quaternion[0] * w[1] + quaternion[3] * w[0] - quaternion[1] * w[2]);
      out[3] = 0.5 * (quaternion[0] * w[2] + quaternion[1] * w[1] - quaternion[2] * w[0]);
    };
    switch (model.joints[j].type) {
      case JointType::free: {
        const Vec3 velocity = state.joints[j].relative_rotation.transpose() * Vec3(v[3], v[4], v[5]);
        qdot[0] = velocity.x();
        qdot[1] = velocity.y();
        qdot[2] = velocity.z();
        quaternion_rate(q + 3, v, qdot + 3);
        break;
      }
      case JointType::ball: quaternion_rate(q, v, qdot); break;
      case JointType::pin: qdot[0] = v[0]; break;
      case JointType::euler:
        for (int i = 0; i < 3; ++i) qdot[i] = v[i];
        break;
    }
  }
}

} // namespace

void forward_dynamics(const Model& model, State& state) {
  compute_kinematics(model, state);
  apply_gravity_and_vehicle_forces(model, state);
  compute_joint_torques(model, state);
  articulated_body_passes(model, state, true, -1, Vec6::Zero());
  compute_position_derivatives(model, state);
}

void compute_joint_reactions(const Model& model, State& state) {
  const int joint_count = static_cast<int>(model.joints.size());
  for (int j = 0; j < joint_count; ++j) {
    const SegmentWorkspace& child = state.segments[model.joints[j].child];
    state.joints[j].reaction = child.spatial_inertia * child.acceleration +
                               cross_force(child.velocity, child.spatial_inertia * child.velocity) -
                               child.external_force;
  }
  for (int j = joint_count - 1; j >= 0; --j) {
    const int parent = model.joints[j].parent;
    if (parent == reference_frame) continue;
    JointWorkspace& parent_work = state.joints[model.joint_of_segment[parent]];
    parent_work.reaction += state.joints[j].parent_to_child.apply_transpose_force(state.joints[j].reaction);
  }
}

void impulse_response(const Model& model, State& state, int joint, const Vec6& joint_impulse,
                      Eigen::Ref<Eigen::VectorXd> response) {
  articulated_body_passes(model, state, false, joint, joint_impulse);
  response = state.accelerations;
}

} // namespace cvs
