#include "core/forward_dynamics.hpp"

#include "core/joint_torque.hpp"
#include "core/kinematics.hpp"
#include "core/contact_forces.hpp"
#include "core/airbag_forces.hpp"
#include "core/harness_forces.hpp"
#include "core/standard_belt_forces.hpp"
#include "core/vehicle_motion.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <stdexcept>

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

// The joint-space part of the articulated-body algorithm for a joint with N free dofs, on
// fixed-size maps of the workspace (N = 1, 2, 3 for pin, Euler and ball joints, 6 for free ones):
// U = I^A S, D = S^T U, u = tau - S^T p^A; and what passes to the parent,
// I^a = I^A - U D^-1 U^T, p^a = p^A + I^a c + U D^-1 u.
template <int N>
void joint_space_inward(JointWorkspace& work, const Eigen::Matrix<double, N, 1>& generalized, const Vec6& velocity_product,
                        bool has_parent, Mat6& transmitted_inertia, Vec6& transmitted_bias) {
  using Subspace = Eigen::Matrix<double, 6, N>;
  using Square = Eigen::Matrix<double, N, N>;
  work.inertia_times_subspace.resize(6, N);
  work.inverse_joint_inertia.resize(N, N);
  work.bias_force.resize(N);
  const Eigen::Map<const Subspace> subspace(work.subspace.data());
  Eigen::Map<Subspace> inertia_times_subspace(work.inertia_times_subspace.data());
  Eigen::Map<Square> inverse_joint_inertia(work.inverse_joint_inertia.data());
  Eigen::Map<Eigen::Matrix<double, N, 1>> bias_force(work.bias_force.data());
  inertia_times_subspace.noalias() = work.articulated_inertia * subspace;
  const Square joint_inertia = subspace.transpose() * inertia_times_subspace;
  bias_force.noalias() = generalized - subspace.transpose() * work.articulated_bias;
  if constexpr (N <= 3) {
    inverse_joint_inertia = joint_inertia.inverse();
  } else {
    // A free joint: keep the Cholesky factor and solve with vectors (no explicit inverse)
    // unless the joint has a parent to pass its articulated inertia to.
    work.free_joint_factor.compute(joint_inertia);
    if (!has_parent) return;
    inverse_joint_inertia = work.free_joint_factor.solve(Square::Identity());
  }
  if (!has_parent) return;
  const Subspace u_d_inverse = inertia_times_subspace * inverse_joint_inertia;
  // I^a = I^A - U D^-1 U^T, made exactly symmetric: the rounding's antisymmetric part,
  // left in, grows along a chain (a straight 64-segment ball chain's root accelerations were noise).
  transmitted_inertia = work.articulated_inertia;
  transmitted_inertia.noalias() -= u_d_inverse * inertia_times_subspace.transpose();
  const Mat6 symmetric = 0.5 * (transmitted_inertia + transmitted_inertia.transpose());
  transmitted_inertia = symmetric;
  transmitted_bias = work.articulated_bias + transmitted_inertia * velocity_product;
  transmitted_bias.noalias() += u_d_inverse * bias_force;
}

// The joint accelerations qdd = D^-1 (u - U^T a') and a = a' + S qdd, for N free dofs.
template <int N>
void joint_space_outward(const JointWorkspace& work, Vec6& acceleration, double* joint_acceleration) {
  using Subspace = Eigen::Matrix<double, 6, N>;
  const Eigen::Map<const Subspace> subspace(work.subspace.data());
  const Eigen::Map<const Subspace> inertia_times_subspace(work.inertia_times_subspace.data());
  const Eigen::Map<const Eigen::Matrix<double, N, N>> inverse_joint_inertia(work.inverse_joint_inertia.data());
  const Eigen::Map<const Eigen::Matrix<double, N, 1>> bias_force(work.bias_force.data());
  Eigen::Matrix<double, N, 1> result;
  if constexpr (N <= 3)
    result.noalias() = inverse_joint_inertia * (bias_force - inertia_times_subspace.transpose() * acceleration);
  else
    result = work.free_joint_factor.solve(Eigen::Matrix<double, N, 1>(bias_force - inertia_times_subspace.transpose() * acceleration));
  acceleration.noalias() += subspace * result;
  Eigen::Map<Eigen::Matrix<double, N, 1>> out(joint_acceleration);
  out = result;
}

// Generalized forces of the joint's active dofs, in active order.
template <int N>
Eigen::Matrix<double, N, 1> active_forces(const JointWorkspace& work, const Vec6& forces) {
  Eigen::Matrix<double, N, 1> active;
  for (int c = 0; c < N; ++c) active[c] = forces[work.active_dofs[c]];
  return active;
}

void inward_step(JointWorkspace& work, const Vec6& forces, const Vec6& velocity_product, bool has_parent,
                 Mat6& transmitted_inertia, Vec6& transmitted_bias) {
  switch (work.active_count) {
    case 0:
      work.inertia_times_subspace.resize(6, 0);
      work.inverse_joint_inertia.resize(0, 0);
      work.bias_force.resize(0);
      transmitted_inertia = work.articulated_inertia;
      transmitted_bias = work.articulated_bias + work.articulated_inertia * velocity_product;
      break;
    case 1: joint_space_inward<1>(work, active_forces<1>(work, forces), velocity_product, has_parent, transmitted_inertia, transmitted_bias); break;
    case 2: joint_space_inward<2>(work, active_forces<2>(work, forces), velocity_product, has_parent, transmitted_inertia, transmitted_bias); break;
    case 3: joint_space_inward<3>(work, active_forces<3>(work, forces), velocity_product, has_parent, transmitted_inertia, transmitted_bias); break;
    case 6: joint_space_inward<6>(work, active_forces<6>(work, forces), velocity_product, has_parent, transmitted_inertia, transmitted_bias); break;
    default: throw std::logic_error("a joint with 4 or 5 free dofs does not exist");
  }
}

void outward_step(const JointWorkspace& work, Vec6& acceleration, double* joint_acceleration) {
  switch (work.active_count) {
    case 0: break;
    case 1: joint_space_outward<1>(work, acceleration, joint_acceleration); break;
    case 2: joint_space_outward<2>(work, acceleration, joint_acceleration); break;
    case 3: joint_space_outward<3>(work, acceleration, joint_acceleration); break;
    case 6: joint_space_outward<6>(work, acceleration, joint_acceleration); break;
    default: throw std::logic_error("a joint with 4 or 5 free dofs does not exist");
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
  const Vec6 no_force = Vec6::Zero();
  for (int j = joint_count - 1; j >= 0; --j) {
    JointWorkspace& work = state.joints[j];
    const int parent = model.joints[j].parent;
    const Vec6& forces = dynamic_terms ? work.generalized_force : (j == impulse_joint ? impulse : no_force);
    const Vec6 velocity_product = dynamic_terms ? work.velocity_product : Vec6::Zero();
    Mat6 transmitted_inertia;
    Vec6 transmitted_bias;
    inward_step(work, forces, velocity_product, parent != reference_frame, transmitted_inertia, transmitted_bias);
    if (parent == reference_frame) continue;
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
    double active_accelerations[6];
    outward_step(work, acceleration, active_accelerations);
    auto dof_accelerations = state.accelerations.segment(layout.velocity_offset, layout.velocity_count);
    dof_accelerations.setZero();
    for (int c = 0; c < work.active_count; ++c) dof_accelerations[work.active_dofs[c]] = active_accelerations[c];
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
  apply_contact_forces(model, state);
  apply_harness_forces(model, state);
  apply_standard_belt_forces(model, state);
  apply_airbag_forces(model, state);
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
