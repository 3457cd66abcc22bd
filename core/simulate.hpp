// Time integration of a model with CVODES (SUNDIALS' CVODE with sensitivities): Adams with fixed-point iteration for
// smooth problems, BDF with Newton and a dense difference-quotient Jacobian for stiff ones.
// Joint events are roots of the state found by CVODE; at each, the state changes and CVODE is
// re-initialised. Outputs are interpolated to the output times from CVODE's dense output.
#pragma once

#include "core/model.hpp"
#include "core/results.hpp"
#include "core/state.hpp"

namespace cvs {

class ForwardSensitivities;

// Runs the model from its initial state to solver.end_time (a quasi-static analysis goes to
// core/quasi_static). Throws std::runtime_error when
// CVODE fails (with its flag name and the time reached). With `sensitivities`, CVODES integrates
// the forward sensitivities alongside (core/forward_sensitivities: use simulate_with_sensitivities).
Results simulate(const Model& model, ForwardSensitivities* sensitivities = nullptr);

// The integrator's right-hand side over a flat state y = [q, v, dissipated energy]:
// fills dy/dt. Allocation-free; exposed for benchmarks and tests.
void state_derivative(const Model& model, State& state, double time, const double* y, double* dydt);

// Fills what the outputs read at the state loaded in `state`: the dynamics and the joint reactions,
// or (outputs of positions and velocities only) the kinematics.
void prepare_outputs(const Model& model, State& state, bool with_dynamics);

// Copies between the flat integrator vector and the State.
void load_state(State& state, double time, const double* y);
void store_state(const State& state, double* y);
int flat_state_size(const State& state);

} // namespace cvs
