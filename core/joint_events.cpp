#include "core/joint_events.hpp"

#include "core/forward_dynamics.hpp"
#include "core/kinematics.hpp"

#include <Eigen/LU>

#include <cmath>

namespace cvs {

namespace {

bool whole_joint(const Joint& joint) { return joint.type == JointType::ball || joint.type == JointType::pin; }

const JointDamping& damping_of(const Joint& joint, int dof) { return joint.axes[whole_joint(joint) ? 0 : dof].damping; }

// The joint's measure compared with its lock and unlock thresholds: |T| for a ball joint, the
// component along the axis for a pin joint or an Euler axis.
double torque_measure(const Model& model, const State& state, int joint, int dof, const Vec3& torque) {
  const Joint& j = model.joints[joint];
  if (j.type == JointType::ball) return torque.norm();
  return std::abs(state.joints[joint].full_subspace.col(j.type == JointType::pin ? 0 : dof).head<3>().dot(torque));
}

double speed_measure(const Model& model, const State& state, int joint, int dof) {
  const JointLayout& layout = state.layout[joint];
  const auto v = state.velocities.segment(layout.velocity_offset, layout.velocity_count);
  if (model.joints[joint].type == JointType::ball) return v.norm();
  return std::abs(v[model.joints[joint].type == JointType::pin ? 0 : dof]);
}

// Generalized direction of a stop impulse: along the spring axis that entered its stop.
Vec6 stop_direction(const Model& model, const State& state, int joint, int axis) {
  Vec6 direction = Vec6::Zero();
  const Joint& j = model.joints[joint];
  const JointWorkspace& work = state.joints[joint];
  if (j.type == JointType::ball) {
    const Mat3& rotation = work.relative_rotation;
    if (axis == 0) {
      const Vec3 flexure = Vec3::UnitZ().cross(Vec3(rotation.row(2).transpose()));
      if (flexure.norm() > 0.0) direction.head<3>() = rotation * flexure.normalized();
    } else {
      direction[2] = 1.0;
    }
  } else {
    direction[j.type == JointType::pin ? 0 : axis] = 1.0;
  }
  return direction;
}

double signed_spring_angle(const Model& model, const State& state, int joint, int axis) {
  const Joint& j = model.joints[joint];
  const Vec3& angles = state.joints[joint].angles;
  if (j.type == JointType::ball) return axis == 0 ? angles[0] : angles[2];
  if (j.type == JointType::pin) return angles[0];
  return angles[axis] - j.symmetry_center[axis];
}

// Momentum-conserving impulse that brings the relative velocity of the given dofs to zero
// (ATB IMPLS2): v += M^-1 E lambda with E^T v_new = 0.
void lock_dofs(const Model& model, State& state, int joint, const std::vector<int>& dofs) {
  const JointLayout& layout = state.layout[joint];
  const int n = static_cast<int>(dofs.size());
  Eigen::MatrixXd responses(state.velocity_size, n);
  for (int k = 0; k < n; ++k) {
    Vec6 unit = Vec6::Zero();
    unit[dofs[k]] = 1.0;
    impulse_response(model, state, joint, unit, responses.col(k));
  }
  Eigen::MatrixXd coupling(n, n);
  Eigen::VectorXd relative(n);
  for (int k = 0; k < n; ++k) {
    relative[k] = state.velocities[layout.velocity_offset + dofs[k]];
    for (int m = 0; m < n; ++m) coupling(k, m) = responses(layout.velocity_offset + dofs[k], m);
  }
  const Eigen::VectorXd multipliers = coupling.fullPivLu().solve(-relative);
  state.velocities += responses * multipliers;
  for (int k = 0; k < n; ++k) state.velocities[layout.velocity_offset + dofs[k]] = 0.0;
}

} // namespace

std::vector<JointEvent> possible_joint_events(const Model& model, const State& state) {
  std::vector<JointEvent> events;
  for (int j = 0; j < static_cast<int>(model.joints.size()); ++j) {
    const Joint& joint = model.joints[j];
    if (joint.type == JointType::free) continue;
    const int lock_units = whole_joint(joint) ? 1 : 3;
    for (int d = 0; d < lock_units; ++d) {
      if (!whole_joint(joint) && joint.permanently_locked[d]) continue;
      const JointDamping& damping = damping_of(joint, d);
      const bool locked = state.locked[j][d];
      if (locked && damping.locked_max_torque > 0.0) events.push_back({JointEvent::Kind::unlock, j, d, +1});
      if (!locked && damping.unlocked_min_torque > 0.0)
        events.push_back({JointEvent::Kind::lock_by_torque, j, d, -1});
      else if (!locked && damping.unlocked_min_speed > 0.0)
        events.push_back({JointEvent::Kind::lock_by_speed, j, d, -1});
    }
    // Stops with a restitution impulse, on unlocked spring axes.
    for (int a = 0; a < spring_axis_count(joint.type); ++a) {
      const int lock_unit = whole_joint(joint) ? 0 : a;
      if (state.locked[j][lock_unit] || (!whole_joint(joint) && joint.permanently_locked[a])) continue;
      if (damping_of(joint, a).restitution > 0.0 && joint.axes[a].spring.stop > 0.0)
        events.push_back({JointEvent::Kind::stop_impulse, j, a, +1});
    }
  }
  return events;
}

Vec3 joint_holding_torque(const Model& model, const State& state, int joint) {
  const JointWorkspace& work = state.joints[joint];
  const Vec3& r = model.joints[joint].location_in_child;
  // Moment of the parent on the child about the joint point, less the joint's own torque.
  const Vec3 moment_about_joint = work.reaction.head<3>() - r.cross(Vec3(work.reaction.tail<3>()));
  return moment_about_joint - work.torque_on_child;
}

double joint_event_function(const Model& model, const State& state, const JointEvent& event) {
  const Joint& joint = model.joints[event.joint];
  const JointDamping& damping = damping_of(joint, event.dof);
  switch (event.kind) {
    case JointEvent::Kind::unlock:
      return torque_measure(model, state, event.joint, event.dof, joint_holding_torque(model, state, event.joint)) -
             damping.locked_max_torque;
    case JointEvent::Kind::lock_by_torque:
      return torque_measure(model, state, event.joint, event.dof, state.joints[event.joint].torque_on_child) -
             damping.unlocked_min_torque;
    case JointEvent::Kind::lock_by_speed:
      return speed_measure(model, state, event.joint, event.dof) - damping.unlocked_min_speed;
    case JointEvent::Kind::stop_impulse:
      return std::abs(signed_spring_angle(model, state, event.joint, event.dof)) - joint.axes[event.dof].spring.stop;
  }
  return 1.0;
}

double locked_torque_measure(const Model& model, const State& state, int joint, int dof) {
  return torque_measure(model, state, joint, dof, joint_holding_torque(model, state, joint));
}

int unlock_overloaded_joints(const Model& model, State& state) {
  int unlocked = 0;
  for (;;) {
    forward_dynamics(model, state);
    compute_joint_reactions(model, state);
    bool changed = false;
    for (const JointEvent& event : possible_joint_events(model, state)) {
      if (event.kind != JointEvent::Kind::unlock || joint_event_function(model, state, event) <= 0.0) continue;
      state.locked[event.joint][event.dof] = false;
      ++unlocked;
      changed = true;
      break;
    }
    if (!changed) return unlocked;
  }
}

void apply_joint_event(const Model& model, State& state, const JointEvent& event) {
  const Joint& joint = model.joints[event.joint];
  switch (event.kind) {
    case JointEvent::Kind::unlock:
      state.locked[event.joint][event.dof] = false;
      break;
    case JointEvent::Kind::lock_by_torque:
    case JointEvent::Kind::lock_by_speed: {
      std::vector<int> dofs;
      if (whole_joint(joint))
        for (int d = 0; d < state.layout[event.joint].velocity_count; ++d) dofs.push_back(d);
      else
        dofs.push_back(event.dof);
      lock_dofs(model, state, event.joint, dofs);
      state.locked[event.joint][event.dof] = true;
      break;
    }
    case JointEvent::Kind::stop_impulse: {
      // ATB IMPULS: alpha = -2 CREST (t . v_rel) / (t . dv_rel), v += alpha dv.
      const Vec6 direction = stop_direction(model, state, event.joint, event.dof);
      Eigen::VectorXd response(state.velocity_size);
      impulse_response(model, state, event.joint, direction, response);
      const JointLayout& layout = state.layout[event.joint];
      const int n = layout.velocity_count;
      const double approach = direction.head(n).dot(state.velocities.segment(layout.velocity_offset, n));
      const double mobility = direction.head(n).dot(response.segment(layout.velocity_offset, n));
      if (mobility > 0.0) {
        const double crest = damping_of(joint, event.dof).restitution;
        state.velocities += (-2.0 * crest * approach / mobility) * response;
      }
      break;
    }
  }
  compute_kinematics(model, state);
}

} // namespace cvs
