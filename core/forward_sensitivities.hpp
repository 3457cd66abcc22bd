// Forward sensitivities of a run (CVODES): how every output moves when one parameter of the model
// does, integrated alongside the state in the same run instead of by a second run per parameter.
//
// A parameter is given as a second model built at the parameter moved by a small `step` (any model
// value: an effect's parameter, a weight, a stiffness, an initial velocity). The sensitivity s =
// dy/dp of the flat state obeys ds/dt = df/dy s + df/dp; its right-hand side is the directional
// difference [f_perturbed(y + step s) - f(y)] / step, exact to first order in `step` and free of
// the step-size noise of differencing two adaptive runs. s(0) is the difference of the two models'
// initial states. The outputs are those of the perturbed model at y + step s.
//
// Where the result is the exact first-order sensitivity and where it is not:
// - exact (to the difference step): smooth right-hand sides, contact onset (a kink of f in y, not a
//   jump), the contacts' loading memory (each perturbed model keeps its own, updated at every
//   accepted step from its own state y + step s);
// - not exact at joint events (unlock, lock, stop impulse): the state's jump is differentiated at the
//   nominal event time (the jump map applied to y + step s), the shift of the event time with the
//   parameter is not; the lock states follow the nominal run (a fit's Jacobian there is approximate).
#pragma once

#include "core/model.hpp"
#include "core/outputs.hpp"
#include "core/results.hpp"
#include "core/state.hpp"

#include <sundials/sundials_context.h>
#include <sundials/sundials_nonlinearsolver.h>
#include <sundials/sundials_nvector.h>

#include <string>
#include <vector>

namespace cvs {

struct JointEvent;

// The run of the nominal model and, per parameter, its first-order run at the parameter moved by
// its step: (perturbed[i] - nominal) / steps[i] is the sensitivity of every output channel.
struct SensitivityRun {
  Results nominal;
  std::vector<Results> perturbed;
};

// Why the forward sensitivities do not cover `model` (each reason, "; " between), "" when they do: a seated start (it moves
// the initial state), a quasi-static analysis (no time integration), harness belts (their
// rebalance has memory). Differences of whole runs serve there instead.
std::string sensitivities_not_covered(const Model& model);

// Runs `nominal` with the forward sensitivities to the models `perturbed` (each the nominal one
// with one parameter moved by steps[i], in whatever unit the caller differentiates in; same
// joints, contacts and outputs). Throws std::invalid_argument for a quasi-static analysis, a zero
// step or models that do not match, and std::runtime_error when CVODES fails.
SensitivityRun simulate_with_sensitivities(const Model& nominal, const std::vector<Model>& perturbed,
                                           const std::vector<double>& steps);

// The perturbed models' workspaces and CVODES's sensitivity vectors during one run; core/simulate
// calls it at the run's stages. Allocation-free after attach().
class ForwardSensitivities {
public:
  ForwardSensitivities(const std::vector<Model>& perturbed, const std::vector<double>& steps);
  ~ForwardSensitivities();
  ForwardSensitivities(const ForwardSensitivities&) = delete;
  ForwardSensitivities& operator=(const ForwardSensitivities&) = delete;

  // The initial sensitivities from the nominal initial state (lock states decided), what the
  // nominal model's outputs need at each sample, then
  // CVodeSensInit on `memory` with the right-hand side `function` (a CVSensRhsFn forwarding to
  // derivatives()).
  void attach(const Model& nominal, const State& nominal_state, void* memory, SUNContext context, bool adams,
              void* function);
  // ds_i/dt into sensitivity_derivatives[i], given f(t, y) = ydot of the nominal model.
  void derivatives(double time, const double* y, const double* ydot, N_Vector* sensitivity,
                   N_Vector* sensitivity_derivatives);
  // Appends every perturbed model's outputs at an output time from the nominal interpolated state.
  void record(void* memory, double time, const double* y);
  // At an accepted step: each perturbed contact remembers its own loading.
  void accept_step(void* memory, double time, const double* y);
  // Carries the nominal run's joint events over: the jump map at y + step s, then CVodeSensReInit.
  // `y_before` is the state before the events, `y_after` after them, `nominal_state` the nominal
  // lock states after them.
  void apply_events(void* memory, double time, const double* y_before, const double* y_after,
                    const std::vector<JointEvent>& events, const std::vector<int>& found, const State& nominal_state);
  // After CVodeReInit of the state: restarts the sensitivities from their current values.
  void reinitialize(void* memory);
  // The perturbed runs' results (solver counters and scalars from `nominal`).
  std::vector<Results> finish(const Results& nominal);

private:
  // y + step_i s_i, in moved_.
  const double* moved_state(std::size_t i, const double* y, const double* sensitivity);
  void load_perturbed(std::size_t i, double time, const double* y, const double* sensitivity);
  const std::vector<Model>& models_;
  std::vector<double> steps_;
  std::vector<State> states_;
  std::vector<Results> results_;
  std::vector<OutputRecorder> recorders_;
  std::vector<double> moved_, derivative_;
  N_Vector* vectors_ = nullptr; // the sensitivities, CVODES's
  SUNNonlinearSolver solver_ = nullptr;
  int size_ = 0;
  bool outputs_need_dynamics_ = true;
};

} // namespace cvs
