// Torques of the CVS joint characteristics (springs, viscous and Coulomb friction) on the
// segments they join, after ATB VISPR (ball, pin) and EJOINT (Euler); see the report's
// Section 3.2 and the project's notes on ATB semantics.
#pragma once

#include "core/model.hpp"
#include "core/state.hpp"

namespace cvs {

// Needs compute_kinematics first. Fills each JointWorkspace's angles, torque_on_child,
// generalized_force, spring_energy and dissipation_power, and State::dissipation_power.
void compute_joint_torques(const Model& model, State& state);

} // namespace cvs
