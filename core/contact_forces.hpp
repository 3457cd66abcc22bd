// Forces of contacts, ellipsoid against plane (ATB PLSEGF) or against another segment's ellipsoid
// (ATB SEGSEG): the CVS force-deflection function with its R and G memory along the contact
// normal, and friction against the sliding velocity at the contact point, ramping up at low speed.
#pragma once

#include "core/model.hpp"
#include "core/state.hpp"

namespace cvs {

// Sliding speed below which friction ramps up: ATB's 2 in/s, in m/s.
inline constexpr double friction_ramp_speed = 2.0 * 0.0254;

// Friction force per unit (mu |F_n|) for a sliding velocity: -v_t / v*, with v* = |v_t| above
// the ramp speed V and V / (2 - |v_t|/V) below (ATB PLSEGF), i.e. magnitude x (2 - x) with
// x = |v_t| / V: the same parabolic ramp as the joints' Coulomb friction.
Vec3 friction_direction_factor(const Vec3& sliding_velocity, double ramp_speed = friction_ramp_speed);

// Needs compute_kinematics. Fills State::contacts and adds the forces to the segments'
// external forces; adds their power to State::dissipation_power. Allocation-free.
void apply_contact_forces(const Model& model, State& state);

// Deflections of every contact at the current state (kinematics done), without forces.
void compute_contact_deflections(const Model& model, State& state);

// After an accepted integrator step (kinematics done at its end): updates each contact's
// loading memory (ATB UPDATE_FRC_DEF_CURVE).
void accept_contact_step(const Model& model, State& state);

} // namespace cvs
