#include "core/joint_torque.hpp"

#include "core/joint_characteristics.hpp"

#include <algorithm>
#include <cmath>

namespace cvs {

namespace {

// Sum of the enabled effects' torques on one axis of a joint (Model hooks, core/effects/).
double effect_torque(const Joint& joint, int axis, const JointAxisMotion& motion) {
  double torque = 0.0;
  for (const JointTorqueTerm& term : joint.torque_terms)
    if (term.axis == axis) torque += term.torque(term.parameters, motion);
  return torque;
}

// Below this sine of the flexure angle the flexure direction is undefined and its torque zero.
constexpr double smallest_flexure_sine = 1e-12;

// Ball joint: T = CV*w + (flexure torque / sin)*t + torsion torque*z_d on the parent, in parent
// joint axes, with w the child-minus-parent angular velocity (ATB writes -CV*(w_p - w_d)).
void ball_joint_torque(const Joint& joint, JointWorkspace& work, const Eigen::Ref<const Eigen::VectorXd>& v) {
  const Mat3& rotation = work.relative_rotation;
  const Vec3 relative_velocity_child = v.head<3>();
  const Vec3 relative_velocity = rotation.transpose() * relative_velocity_child;
  const Vec3 child_z = rotation.row(2).transpose();
  const Vec3 flexure_direction = Vec3::UnitZ().cross(child_z);
  const double sine = flexure_direction.norm();

  // atan2 of the sine and cosine, not acos of the cosine: acos resolves no flexure below about
  // 1e-8 rad (1 - cos rounds to 0), which made the spring's torque noisy near a straight joint.
  const double flexure = std::atan2(sine, rotation(2, 2));
  const double azimuth = std::atan2(rotation(2, 1), rotation(2, 0));
  const double torsion = std::atan2(rotation(0, 1) - rotation(1, 0), rotation(0, 0) + rotation(1, 1));
  const double flexure_rate = sine > smallest_flexure_sine ? relative_velocity.dot(flexure_direction) / sine : 0.0;
  const double torsion_rate = relative_velocity.dot(child_z);
  work.angles = Vec3(flexure, azimuth, torsion);
  work.spring_rates = Vec3(flexure_rate, 0.0, torsion_rate);

  const JointSpring& flexure_spring = joint.axes[0].spring;
  const JointSpring& torsion_spring = joint.axes[1].spring;
  double flexure_torque = spring_torque(flexure_spring, flexure, flexure_rate);
  double torsion_torque = spring_torque(torsion_spring, torsion, torsion_rate);
  if (!joint.torque_terms.empty()) {
    const double flexure_extra = effect_torque(joint, 0, {flexure, flexure_rate, azimuth, flexure_torque});
    torsion_torque += effect_torque(joint, 1, {torsion, torsion_rate, 0.0, torsion_torque});
    flexure_torque += flexure_extra;
  }
  const double damping = damping_coefficient(joint.axes[0].damping, relative_velocity.norm());

  Vec3 torque_on_parent = torsion_torque * child_z + damping * relative_velocity;
  if (sine > smallest_flexure_sine) torque_on_parent += (flexure_torque / sine) * flexure_direction;

  const Vec3 torque_on_child_joint = -(rotation * torque_on_parent);
  work.torque_on_child = joint.frame_in_child.transpose() * torque_on_child_joint;
  work.generalized_force.head<3>() = torque_on_child_joint;
  work.spring_energy = spring_potential(flexure_spring, flexure) + spring_potential(torsion_spring, torsion);
  const double power_on_segments = torque_on_child_joint.dot(relative_velocity_child);
  // CVS's torsion rate w.z_d is not the time derivative of its torsion angle (alpha + gamma of
  // the z-y-z rotation) once the joint is flexed, so the torsion spring does non-conservative
  // work; the energy books use the true rate, (w.z_p + w.z_d) / (1 + cos(flexure)).
  const double true_torsion_rate =
      (relative_velocity.z() + relative_velocity.dot(child_z)) / std::max(1.0 + rotation(2, 2), 1e-12);
  const double spring_energy_rate = spring_loading_torque(flexure_spring, flexure) * flexure_rate +
                                    spring_loading_torque(torsion_spring, torsion) * true_torsion_rate;
  work.dissipation_power = -(power_on_segments + spring_energy_rate);
}

// Pin joint: the same characteristics about the joint y axis, with a signed angle.
void pin_joint_torque(const Joint& joint, JointWorkspace& work, double angle, double rate) {
  const JointAxis& axis = joint.axes[0];
  const double spring = spring_torque(axis.spring, angle, rate);
  double torque = spring + damping_coefficient(axis.damping, rate) * rate;
  if (!joint.torque_terms.empty()) torque += effect_torque(joint, 0, {angle, rate, 0.0, spring});
  work.angles = Vec3(angle, 0.0, 0.0);
  work.spring_rates = Vec3(rate, 0.0, 0.0);
  work.generalized_force[0] = -torque;
  work.torque_on_child = -torque * work.full_subspace.col(0).head<3>();
  work.spring_energy = spring_potential(axis.spring, angle);
  work.dissipation_power = -(-torque * rate + spring_loading_torque(axis.spring, angle) * rate);
}

// Euler joint: for each axis FE = spring(angle - centre) + VISCOS * rate, and T = sum FE * axis on
// the parent (ATB EJOINT_TORQUE), so the generalized forces are the projections of -T.
void euler_joint_torque(const Joint& joint, JointWorkspace& work, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& v) {
  Vec3 torque_on_parent = Vec3::Zero();
  Vec3 relative_velocity = Vec3::Zero();
  double spring_energy_rate = 0.0;
  work.spring_energy = 0.0;
  for (int axis_index = 0; axis_index < 3; ++axis_index) {
    const JointAxis& axis = joint.axes[axis_index];
    const double angle = q[axis_index] - joint.symmetry_center[axis_index];
    const double rate = v[axis_index];
    const double spring = spring_torque(axis.spring, angle, rate);
    double torque = spring + damping_coefficient(axis.damping, rate) * rate;
    if (!joint.torque_terms.empty()) torque += effect_torque(joint, axis_index, {angle, rate, 0.0, spring});
    const Vec3 direction = work.full_subspace.col(axis_index).head<3>();
    torque_on_parent += torque * direction;
    relative_velocity += rate * direction;
    work.spring_energy += spring_potential(axis.spring, angle);
    spring_energy_rate += spring_loading_torque(axis.spring, angle) * rate;
  }
  work.angles = q.head<3>();
  work.spring_rates = v.head<3>();
  work.torque_on_child = -torque_on_parent;
  for (int axis_index = 0; axis_index < 3; ++axis_index)
    work.generalized_force[axis_index] = work.full_subspace.col(axis_index).head<3>().dot(work.torque_on_child);
  work.dissipation_power = -(work.torque_on_child.dot(relative_velocity) + spring_energy_rate);
}

} // namespace

void compute_joint_torques(const Model& model, State& state) {
  state.dissipation_power = 0.0;
  const int joint_count = static_cast<int>(model.joints.size());
  for (int j = 0; j < joint_count; ++j) {
    const Joint& joint = model.joints[j];
    const JointLayout& layout = state.layout[j];
    JointWorkspace& work = state.joints[j];
    const auto q = state.positions.segment(layout.position_offset, layout.position_count);
    const auto v = state.velocities.segment(layout.velocity_offset, layout.velocity_count);
    work.generalized_force.setZero();
    work.torque_on_child.setZero();
    work.spring_energy = 0.0;
    work.dissipation_power = 0.0;
    switch (joint.type) {
      case JointType::free: work.angles.setZero(); break;
      case JointType::ball: ball_joint_torque(joint, work, v); break;
      case JointType::pin: pin_joint_torque(joint, work, q[0], v[0]); break;
      case JointType::euler: euler_joint_torque(joint, work, q, v); break;
    }
    state.dissipation_power += work.dissipation_power;
  }
}

} // namespace cvs
