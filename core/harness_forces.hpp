// Forces of harness belts on the segments (ATB HBELT), every right-hand-side evaluation: the
// points stay where the last rebalance (core/harness_rebalance) left them on their segments,
// each stretch pulls with the webbing force of its strain, and each point passes on to its
// segment what friction lets it (core/belt_geometry). Allocation-free.
#pragma once

#include "core/model.hpp"
#include "core/state.hpp"

namespace cvs {

// Webbing tension of a stretch at `strain` and `strain_rate` (1/s): the belt's force-strain
// function with the stretch's R/G memory, or its rate-dependent form F1 + F2 F3 + F4; never
// negative, 0 while slack. `slope` gets dF/d(strain) on the branch used.
double webbing_force(const HarnessBelt& belt, const ForceDeflectionHistory& history, double strain, double strain_rate,
                     double& slope);

// Tension of a stretch at `strain` (L / L0 - 1) with the belt's series compliances
// (HarnessBelt::compliance_terms) in it: the webbing's own strain e_w and the compliances' extra
// length c(T) over the belt's reference length `belt_reference` (m) add up to it,
// strain = e_w + c(T(e_w)) / belt_reference, solved for e_w (c(0) = 0, c rising). Without
// compliances, webbing_force. `slope` gets dT/d(strain) of the series, `webbing_strain` e_w.
double stretch_force(const HarnessBelt& belt, const ForceDeflectionHistory& history, double strain, double strain_rate,
                     double belt_reference, double& slope, double& webbing_strain);

// Positions and velocities of every point and tie, and each stretch in play's length, strain,
// direction and tension (a limiter that can still stroke caps its stretch's tension), of one
// harness or of all. Needs compute_kinematics.
void compute_harness_geometry(const Model& model, State& state, int harness);
void compute_harness_geometry(const Model& model, State& state);

// The same, then each point's friction-limited force on its segment and the anchors' reactions,
// added to the segments' external forces; their power is added to State::dissipation_power.
void apply_harness_forces(const Model& model, State& state);

} // namespace cvs
