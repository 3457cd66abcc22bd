// Air bags in a dynamic run (ATB AIRBAG, AIRBG3; report Section 5.2), every right-hand side: the
// bag's size and place (deploying from its gas supply, or full), what the bodies press into it
// (core/airbag_penetration), its gauge pressure (zero while deploying; core/airbag_gas_law once
// full), and the pressure times the contact area on each body, at its deepest point, along the
// penetration direction, with the fabric's friction. A bag fixed in the vehicle leaves the
// reactions to the vehicle (the panels' loads are the pressure on their contact areas); a bag with
// a body (Airbag::body_segment) takes them on that body, with its panels' and its tie spring's.
// Allocation-free.
#pragma once

#include "core/model.hpp"
#include "core/state.hpp"

#include <string>

namespace cvs {

// Geometry, penetrations and pressure of every bag (needs compute_kinematics).
void compute_airbags(const Model& model, State& state);

// compute_airbags, then the forces on the bodies; their power goes to State::dissipation_power.
void apply_airbag_forces(const Model& model, State& state);

// The full-inflation root of bag `b`: the volume the deploying bag must enclose over its full
// volume, less 1 (crosses zero upwards when it becomes full; -1 once full). Needs compute_airbags.
double airbag_inflation_root(const Model& model, const State& state, int b);

// At t = 0 (after compute_kinematics): a pre-inflated bag is full at its initial gauge pressure.
void initialize_airbags(const Model& model, State& state);

// At the root: the bag is full from `time`; its gas keeps the ambient specific volume it has then.
void fill_airbag(const Model& model, State& state, int b, double time);

// After an accepted step of `interval` s (after compute_airbags): the vent's explicit update of
// the gas let out (ATB AIRBAG) and, while deploying, the penetration the bag accommodates.
void accept_airbag_step(const Model& model, State& state, double interval);

} // namespace cvs
