// Forces of CVS/ATB's standard two-point belts (ATB BELTRT; the belt of the report's run R2049K),
// every right-hand-side evaluation: the path over the ellipsoid through the fixed point
// (core/standard_belt_geometry), the webbing force of its strain, and the two sides' pulls on the
// belt's segment at the tangent points with their reactions at the anchors. Allocation-free.
#pragma once

#include "core/model.hpp"
#include "core/state.hpp"

#include <string>

namespace cvs {

// Each belt's path, strains and side forces from the segments' present positions (needs
// compute_kinematics). Where a trial state has no path (C outside the tangent points, an anchor
// inside the ellipsoid) the last path's forces stay and the workspace's `failure` says why.
void compute_standard_belts(const Model& model, State& state);

// compute_standard_belts, then the forces on the segments; their power goes to
// State::dissipation_power (the webbing's energy is not kept as a potential, as for harnesses).
void apply_standard_belt_forces(const Model& model, State& state);

// At t = 0 (after compute_kinematics): the reference lengths from the slack or the total length,
// L0_i = L_i (1 + slack / L) (ATB BELTRT). Throws std::runtime_error naming the belt when it has
// no path at the start.
void initialize_standard_belts(const Model& model, State& state);

// After an accepted step (after compute_kinematics): the R/G memories, and with friction the
// sides part once the slack is taken up. Returns "" or, when a belt has lost its path, the
// message that stops the run, naming the belt, the time and the failure.
std::string accept_standard_belt_step(const Model& model, State& state);

} // namespace cvs
