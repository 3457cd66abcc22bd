// The quasi-static balance of harness belts (ATB HBPLAY, HPTURB), at every belt update (each
// Harness::update_interval, where the integrator stops and restarts) and at the start: which
// points lie on their surfaces, the webbing slipping through the points, the points and ties
// sliding on the surfaces, the limiters stroking, and each stretch's R/G memory. The right-hand
// side (core/harness_forces) then holds them fixed on their segments until the next update.
// Works in the State's prepared workspaces: allocation-free.
#pragma once

#include "core/model.hpp"
#include "core/state.hpp"

namespace cvs {

// At t = 0, kinematics done: puts the points where the belts wrap their surfaces, sets each
// stretch's reference length from the belt's slack and balances the belts (pretension).
void initialize_harnesses(const Model& model, State& state);

// At a belt update, `interval` s after the last (kinematics done at its time).
void accept_harness_step(const Model& model, State& state, double interval);

// One harness's balance alone, in at most `max_iterations` passes: the webbing slips through each
// point whose pull along the belt exceeds its friction (the slips of a belt solved together, as a
// tridiagonal system), each point slides across the belt against its friction and along it to
// where the belt's two stretches make equal angles with the surface, each tie slides within its
// friction cone. Returns the passes taken; `relative_move` gets the last pass's largest move over
// the length of the stretches it touches.
int rebalance_harness(const Model& model, State& state, int harness, int max_iterations, double tolerance,
                      double& relative_move);

} // namespace cvs
