// Discrete joint events of CVS (ATB UPDATE_JOINTS, IMPULS, IMPLS2): a locked joint unlocks when
// the torque holding it exceeds its maximum; an unlocked one relocks below its minimum torque or
// speed; entering a stop with a restitution coefficient applies an impulse. Each is a root of a
// function of the state, found by the integrator.
#pragma once

#include "core/model.hpp"
#include "core/state.hpp"

#include <vector>

namespace cvs {

struct JointEvent {
  enum class Kind { unlock, lock_by_torque, lock_by_speed, stop_impulse };
  Kind kind = Kind::unlock;
  int joint = 0;
  int dof = 0;    // ball/pin: 0 (whole joint); Euler: the axis; stop_impulse: the spring axis
  int direction = 0; // CVODE root direction: +1 rising, -1 falling, 0 both
};

// The events that can happen from the current lock states.
std::vector<JointEvent> possible_joint_events(const Model& model, const State& state);

// Root function value of each event; needs forward_dynamics and compute_joint_reactions done.
double joint_event_function(const Model& model, const State& state, const JointEvent& event);

// Torque the lock supplies at a locked joint (or the applied torque at an unlocked one) about
// the joint point, child segment axes.
Vec3 joint_holding_torque(const Model& model, const State& state, int joint);

// The measure of a locked dof's holding torque that its maximum is compared with: |T| for a ball
// joint, the component along the axis for a pin joint or an Euler axis, N m. Needs
// forward_dynamics and compute_joint_reactions done.
double locked_torque_measure(const Model& model, const State& state, int joint, int dof);

// Unlocks every locked dof whose holding torque already exceeds its maximum, repeating until
// none does (CVS tests the lock conditions at the start of every step, a root finder sees only
// crossings: a joint overloaded from the start would otherwise stay locked). Runs the dynamics
// itself; returns how many dofs it unlocked.
int unlock_overloaded_joints(const Model& model, State& state);

// Carries out an event: changes the lock state, and for locking or a stop impulse changes the
// velocities (a momentum-conserving impulse). Needs compute_kinematics at the current state.
void apply_joint_event(const Model& model, State& state, const JointEvent& event);

} // namespace cvs
