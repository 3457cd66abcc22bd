// Forward dynamics of the segment tree by Featherstone's articulated-body algorithm
// ("Rigid Body Dynamics Algorithms", 2008, ch. 7), with the CVS joint torques as generalized
// forces, gravity and the vehicle's non-inertial force on every segment. Locked dofs are welded
// (removed from the motion subspace). Allocation-free: it works in the State's buffers.
#pragma once

#include "core/model.hpp"
#include "core/state.hpp"

namespace cvs {

// From state.time, positions, velocities and locks: kinematics, joint torques, external forces,
// then state.accelerations (dv/dt; zero on locked dofs) and state.position_derivatives (dq/dt).
void forward_dynamics(const Model& model, State& state);

// After forward_dynamics: the force of each parent on its child across every joint
// (JointWorkspace::reaction), by the Newton-Euler backward pass.
void compute_joint_reactions(const Model& model, State& state);

// Velocity change of every dof, into `response` (size velocity_size), for a generalized impulse
// on the dofs of one joint (M^-1 times it, over the dofs unlocked now). The same
// articulated-body passes with velocities, joint torques and external forces left out.
// Needs compute_kinematics at the current configuration; overwrites the ABA workspace.
void impulse_response(const Model& model, State& state, int joint, const Vec6& joint_impulse,
                      Eigen::Ref<Eigen::VectorXd> response);

} // namespace cvs
