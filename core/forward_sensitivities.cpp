#include "core/forward_sensitivities.hpp"

#include "core/contact_forces.hpp"
#include "core/joint_events.hpp"
#include "core/kinematics.hpp"
#include "core/simulate.hpp"

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace cvs {

namespace {

void check_sensitivity_call(int flag, const char* call, double time) {
  if (flag < 0)
    throw std::runtime_error(std::string("CVODES ") + call + " failed at t = " + std::to_string(time) +
                             " s: " + CVodeGetReturnFlagName(flag));
}

// Whether `perturbed` has the nominal model's structure, so that one flat state serves both.
std::string mismatch(const Model& nominal, const Model& perturbed) {
  if (perturbed.joints.size() != nominal.joints.size() || perturbed.segments.size() != nominal.segments.size())
    return "its joints or segments differ";
  if (perturbed.contacts.size() != nominal.contacts.size()) return "its contacts differ";
  if (perturbed.outputs.size() != nominal.outputs.size()) return "its outputs differ";
  if (perturbed.solver.analysis != nominal.solver.analysis) return "its analysis differs";
  return "";
}

} // namespace

ForwardSensitivities::ForwardSensitivities(const std::vector<Model>& perturbed, const std::vector<double>& steps)
    : models_(perturbed), steps_(steps) {
  states_.reserve(models_.size());
  results_.resize(models_.size());
  recorders_.reserve(models_.size());
  for (std::size_t i = 0; i < models_.size(); ++i) {
    states_.push_back(make_state(models_[i]));
    results_[i].case_name = models_[i].name;
    recorders_.emplace_back(models_[i], results_[i]);
  }
}

ForwardSensitivities::~ForwardSensitivities() {
  if (solver_) SUNNonlinSolFree(solver_);
  if (vectors_) N_VDestroyVectorArray(vectors_, static_cast<int>(models_.size()));
}

void ForwardSensitivities::attach(const Model& nominal, const State& nominal_state, void* memory, SUNContext context,
                                  bool adams, void* function) {
  const int count = static_cast<int>(models_.size());
  size_ = flat_state_size(nominal_state);
  moved_.assign(static_cast<std::size_t>(size_), 0.0);
  derivative_.assign(static_cast<std::size_t>(size_), 0.0);
  N_Vector prototype = N_VNew_Serial(size_, context);
  vectors_ = N_VCloneVectorArray(count, prototype);
  N_VDestroy(prototype);
  std::vector<double> nominal_y(static_cast<std::size_t>(size_));
  store_state(nominal_state, nominal_y.data());
  // s(0) = (y0 of the perturbed model - y0) / step, its lock states those of the nominal run.
  for (int i = 0; i < count; ++i) {
    State& state = states_[static_cast<std::size_t>(i)];
    if (flat_state_size(state) != size_)
      throw std::invalid_argument("forward sensitivities: perturbed model " + std::to_string(i) +
                                  " has another state size than the nominal one");
    state.locked = nominal_state.locked;
    double* s = N_VGetArrayPointer(vectors_[i]);
    store_state(state, s);
    for (int k = 0; k < size_; ++k) s[k] = (s[k] - nominal_y[static_cast<std::size_t>(k)]) / steps_[static_cast<std::size_t>(i)];
  }
  outputs_need_dynamics_ = any_output_needs_dynamics(nominal);
  check_sensitivity_call(CVodeSensInit(memory, count, CV_STAGGERED, reinterpret_cast<CVSensRhsFn>(function), vectors_),
                         "CVodeSensInit", 0.0);
  // The sensitivities take no part in the step-size control: the nominal run keeps its steps.
  check_sensitivity_call(CVodeSensEEtolerances(memory), "CVodeSensEEtolerances", 0.0);
  check_sensitivity_call(CVodeSetSensErrCon(memory, SUNFALSE), "CVodeSetSensErrCon", 0.0);
  if (adams) {
    // Adams runs iterate the state by fixed point; the sensitivities alike (CVODES's default is Newton).
    solver_ = SUNNonlinSol_FixedPointSens(count, vectors_[0], 0, context);
    check_sensitivity_call(CVodeSetNonlinearSolverSensStg(memory, solver_), "CVodeSetNonlinearSolverSensStg", 0.0);
  }
}

const double* ForwardSensitivities::moved_state(std::size_t i, const double* y, const double* sensitivity) {
  for (int k = 0; k < size_; ++k) moved_[static_cast<std::size_t>(k)] = y[k] + steps_[i] * sensitivity[k];
  return moved_.data();
}

void ForwardSensitivities::load_perturbed(std::size_t i, double time, const double* y, const double* sensitivity) {
  load_state(states_[i], time, moved_state(i, y, sensitivity));
}

void ForwardSensitivities::derivatives(double time, const double* y, const double* ydot, N_Vector* sensitivity,
                                       N_Vector* sensitivity_derivatives) {
  for (std::size_t i = 0; i < models_.size(); ++i) {
    state_derivative(models_[i], states_[i], time, moved_state(i, y, N_VGetArrayPointer(sensitivity[i])), derivative_.data());
    double* ds = N_VGetArrayPointer(sensitivity_derivatives[i]);
    for (int k = 0; k < size_; ++k) ds[k] = (derivative_[static_cast<std::size_t>(k)] - ydot[k]) / steps_[i];
  }
}

void ForwardSensitivities::record(void* memory, double time, const double* y) {
  // Before the first step CVODES has no interpolant: the vectors hold s(0).
  long steps = 0;
  check_sensitivity_call(CVodeGetNumSteps(memory, &steps), "CVodeGetNumSteps", time);
  if (steps > 0)
    check_sensitivity_call(CVodeGetSensDky(memory, time, 0, vectors_), "CVodeGetSensDky", time);
  for (std::size_t i = 0; i < models_.size(); ++i) {
    load_perturbed(i, time, y, N_VGetArrayPointer(vectors_[i]));
    prepare_outputs(models_[i], states_[i], outputs_need_dynamics_);
    recorders_[i].record(models_[i], states_[i], time);
  }
}

void ForwardSensitivities::accept_step(void* memory, double time, const double* y) {
  double reached = time;
  check_sensitivity_call(CVodeGetSens(memory, &reached, vectors_), "CVodeGetSens", time);
  for (std::size_t i = 0; i < models_.size(); ++i) {
    load_perturbed(i, time, y, N_VGetArrayPointer(vectors_[i]));
    compute_kinematics(models_[i], states_[i]);
    accept_contact_step(models_[i], states_[i]);
  }
}

void ForwardSensitivities::apply_events(void* memory, double time, const double* y_before, const double* y_after,
                                        const std::vector<JointEvent>& events, const std::vector<int>& found,
                                        const State& nominal_state) {
  double reached = time;
  check_sensitivity_call(CVodeGetSens(memory, &reached, vectors_), "CVodeGetSens", time);
  for (std::size_t i = 0; i < models_.size(); ++i) {
    double* s = N_VGetArrayPointer(vectors_[i]);
    State& state = states_[i];
    load_perturbed(i, time, y_before, s);
    compute_kinematics(models_[i], state);
    for (std::size_t e = 0; e < events.size(); ++e)
      if (found[e] != 0) apply_joint_event(models_[i], state, events[e]);
    state.locked = nominal_state.locked;
    store_state(state, moved_.data());
    for (int k = 0; k < size_; ++k) s[k] = (moved_[static_cast<std::size_t>(k)] - y_after[k]) / steps_[i];
  }
}

void ForwardSensitivities::reinitialize(void* memory) {
  check_sensitivity_call(CVodeSensReInit(memory, CV_STAGGERED, vectors_), "CVodeSensReInit", 0.0);
}

std::vector<Results> ForwardSensitivities::finish(const Results& nominal) {
  for (std::size_t i = 0; i < models_.size(); ++i) {
    recorders_[i].finish(models_[i]);
    results_[i].scalars = nominal.scalars;
    results_[i].solver = nominal.solver;
    results_[i].messages = nominal.messages;
  }
  return std::move(results_);
}

std::string sensitivities_not_covered(const Model& model) {
  std::string reasons;
  const auto add = [&reasons](const char* reason) { reasons += (reasons.empty() ? "" : "; ") + std::string(reason); };
  if (model.seating.enabled) add("a seated start is not covered yet (it moves the initial state)");
  if (model.solver.analysis == Analysis::quasi_static) add("a quasi-static analysis has no time integration");
  if (!model.harnesses.empty()) add("harness belts are not covered yet (their rebalance has memory)");
  if (!model.standard_belts.empty()) add("standard belts are not covered yet");
  if (model.solver.analysis == Analysis::dynamic && !model.airbags.empty())
    add("air bags in a dynamic run are not covered yet (their full inflation is an event of their own)");
  return reasons;
}

SensitivityRun simulate_with_sensitivities(const Model& nominal, const std::vector<Model>& perturbed,
                                           const std::vector<double>& steps) {
  if (nominal.solver.analysis == Analysis::quasi_static)
    throw std::invalid_argument("forward sensitivities: a quasi-static analysis has no time integration");
  if (steps.size() != perturbed.size())
    throw std::invalid_argument("forward sensitivities: one step per perturbed model is needed");
  for (std::size_t i = 0; i < perturbed.size(); ++i) {
    if (!(steps[i] != 0.0) || !std::isfinite(steps[i]))
      throw std::invalid_argument("forward sensitivities: the step of perturbed model " + std::to_string(i) +
                                  " must be finite and not zero");
    const std::string problem = mismatch(nominal, perturbed[i]);
    if (!problem.empty())
      throw std::invalid_argument("forward sensitivities: perturbed model " + std::to_string(i) + ": " + problem);
  }
  SensitivityRun run;
  if (perturbed.empty()) {
    run.nominal = simulate(nominal);
    return run;
  }
  ForwardSensitivities sensitivities(perturbed, steps);
  run.nominal = simulate(nominal, &sensitivities);
  run.perturbed = sensitivities.finish(run.nominal);
  return run;
}

} // namespace cvs
