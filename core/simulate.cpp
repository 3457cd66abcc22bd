#include "core/simulate.hpp"

#include "core/forward_dynamics.hpp"
#include "core/forward_sensitivities.hpp"
#include "core/joint_events.hpp"
#include "core/kinematic_frames.hpp"
#include "core/kinematics.hpp"
#include "core/outputs.hpp"
#include "core/quasi_static.hpp"
#include "core/airbag_forces.hpp"
#include "core/contact_forces.hpp"
#include "core/contact_pass_through.hpp"
#include "core/external_work.hpp"
#include "core/harness_rebalance.hpp"
#include "core/integrator_failure.hpp"
#include "core/joint_block_preconditioner.hpp"
#include "core/progress_watch.hpp"
#include "core/restart_jacobian.hpp"
#include "core/seated_equilibrium.hpp"
#include "core/standard_belt_forces.hpp"
#include "core/unloading_fallbacks.hpp"

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_spgmr.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

namespace cvs {

int flat_state_size(const State& state) { return state.position_size + state.velocity_size + 1; }

void load_state(State& state, double time, const double* y) {
  state.time = time;
  state.positions = Eigen::Map<const Eigen::VectorXd>(y, state.position_size);
  state.velocities = Eigen::Map<const Eigen::VectorXd>(y + state.position_size, state.velocity_size);
  state.dissipated_energy = y[state.position_size + state.velocity_size];
}

void store_state(const State& state, double* y) {
  Eigen::Map<Eigen::VectorXd>(y, state.position_size) = state.positions;
  Eigen::Map<Eigen::VectorXd>(y + state.position_size, state.velocity_size) = state.velocities;
  y[state.position_size + state.velocity_size] = state.dissipated_energy;
}

void state_derivative(const Model& model, State& state, double time, const double* y, double* dydt) {
  load_state(state, time, y);
  forward_dynamics(model, state);
  Eigen::Map<Eigen::VectorXd>(dydt, state.position_size) = state.position_derivatives;
  Eigen::Map<Eigen::VectorXd>(dydt + state.position_size, state.velocity_size) = state.accelerations;
  dydt[state.position_size + state.velocity_size] = state.dissipation_power;
}

void prepare_outputs(const Model& model, State& state, bool with_dynamics) {
  if (with_dynamics) {
    forward_dynamics(model, state);
    compute_joint_reactions(model, state);
  } else {
    compute_kinematics(model, state);
  }
}

namespace {

struct Integration {
  const Model* model = nullptr;
  State* state = nullptr;
  std::vector<JointEvent> events;
  ForwardSensitivities* sensitivities = nullptr; // null: no forward sensitivities
  RestartJacobian* jacobian = nullptr;           // null: CVODE's own difference quotients
  JointBlockPreconditioner* preconditioner = nullptr; // the Krylov solver's, or null
  // After the joint events' roots come one per contact (its contact measure: contact onset) and
  // one per air bag (its full inflation).
  int root_count() const { return static_cast<int>(events.size() + model->contacts.size() + model->airbags.size()); }
};

int right_hand_side(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto* integration = static_cast<Integration*>(user_data);
  state_derivative(*integration->model, *integration->state, t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return 0;
}

int jacobian_function(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix jacobian, void* user_data, N_Vector work_1,
                      N_Vector work_2, N_Vector work_3) {
  auto* integration = static_cast<Integration*>(user_data);
  return evaluate_restart_jacobian(*integration->jacobian, t, y, fy, jacobian, work_1, work_2, work_3);
}

// The Krylov solver's preconditioner: its joint blocks at y, or only refactored with the new
// gamma when CVODE says the Jacobian is still good.
int preconditioner_setup(sunrealtype t, N_Vector y, N_Vector, sunbooleantype jacobian_ok, sunbooleantype* jacobian_current,
                         sunrealtype gamma, void* user_data) {
  auto* integration = static_cast<Integration*>(user_data);
  if (jacobian_ok) {
    integration->preconditioner->refactor(gamma);
    *jacobian_current = SUNFALSE;
  } else {
    integration->preconditioner->setup(*integration->model, *integration->state, t, N_VGetArrayPointer(y), gamma);
    *jacobian_current = SUNTRUE;
  }
  return 0;
}

int preconditioner_solve(sunrealtype, N_Vector, N_Vector, N_Vector r, N_Vector z, sunrealtype, sunrealtype, int, void* user_data) {
  static_cast<Integration*>(user_data)->preconditioner->solve(N_VGetArrayPointer(r), N_VGetArrayPointer(z));
  return 0;
}

// CVODES's sensitivity right-hand side, forwarded to the run's ForwardSensitivities.
int sensitivity_right_hand_side(int, sunrealtype t, N_Vector y, N_Vector ydot, N_Vector* sensitivity,
                                N_Vector* sensitivity_derivatives, void* user_data, N_Vector, N_Vector) {
  auto* integration = static_cast<Integration*>(user_data);
  integration->sensitivities->derivatives(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), sensitivity,
                                          sensitivity_derivatives);
  return 0;
}

int event_functions(sunrealtype t, N_Vector y, sunrealtype* g, void* user_data) {
  auto* integration = static_cast<Integration*>(user_data);
  State& state = *integration->state;
  load_state(state, t, N_VGetArrayPointer(y));
  const std::size_t joint_events = integration->events.size();
  if (joint_events > 0) {
    // Joint events test torques: the whole dynamics and the reactions.
    forward_dynamics(*integration->model, state);
    compute_joint_reactions(*integration->model, state);
  } else {
    // Contact onsets need only the geometry.
    compute_kinematics(*integration->model, state);
    compute_contact_deflections(*integration->model, state);
  }
  for (std::size_t i = 0; i < joint_events; ++i)
    g[i] = joint_event_function(*integration->model, state, integration->events[i]);
  for (std::size_t c = 0; c < state.contacts.size(); ++c) g[joint_events + c] = state.contacts[c].contact_measure;
  // The kinematics are in place from either branch above.
  if (!integration->model->airbags.empty()) {
    compute_airbags(*integration->model, state);
    const std::size_t first = joint_events + state.contacts.size();
    for (std::size_t b = 0; b < state.airbags.size(); ++b)
      g[first + b] = airbag_inflation_root(*integration->model, state, static_cast<int>(b));
  }
  return 0;
}

// CVODES's quadrature: the vehicle's power on the segments (core/external_work).
int external_power_function(sunrealtype t, N_Vector y, N_Vector power, void* user_data) {
  auto* integration = static_cast<Integration*>(user_data);
  State& state = *integration->state;
  load_state(state, t, N_VGetArrayPointer(y));
  compute_kinematics(*integration->model, state);
  N_VGetArrayPointer(power)[0] = external_power(*integration->model, state);
  return 0;
}

// RAII owner of the SUNDIALS objects of one run.
struct Cvode {
  SUNContext context = nullptr;
  void* memory = nullptr;
  N_Vector y = nullptr;
  N_Vector interpolated = nullptr;
  N_Vector external_work = nullptr;              // the quadrature W at the last step, or null
  N_Vector external_work_interpolated = nullptr; // W at an output time
  SUNMatrix matrix = nullptr;
  SUNLinearSolver linear_solver = nullptr;
  SUNNonlinearSolver nonlinear_solver = nullptr;
  ~Cvode() {
    if (nonlinear_solver) SUNNonlinSolFree(nonlinear_solver);
    if (linear_solver) SUNLinSolFree(linear_solver);
    if (matrix) SUNMatDestroy(matrix);
    if (interpolated) N_VDestroy(interpolated);
    if (external_work) N_VDestroy(external_work);
    if (external_work_interpolated) N_VDestroy(external_work_interpolated);
    if (y) N_VDestroy(y);
    if (memory) CVodeFree(&memory);
    if (context) SUNContext_Free(&context);
  }
};

void quiet_error_handler(int, const char*, const char*, char*, void*) {}

void check(int flag, const char* call, double time) {
  if (flag < 0)
    throw std::runtime_error(std::string("CVODE ") + call + " failed at t = " + std::to_string(time) +
                             " s: " + CVodeGetReturnFlagName(flag));
}

void register_events(Cvode& cvode, Integration& integration) {
  integration.events = possible_joint_events(*integration.model, *integration.state);
  const int count = integration.root_count();
  check(CVodeRootInit(cvode.memory, count, count > 0 ? event_functions : nullptr), "CVodeRootInit", 0.0);
  if (count > 0) {
    std::vector<int> directions(count, +1);
    for (std::size_t i = 0; i < integration.events.size(); ++i) directions[i] = integration.events[i].direction;
    check(CVodeSetRootDirection(cvode.memory, directions.data()), "CVodeSetRootDirection", 0.0);
  }
}

} // namespace

namespace {

// The report's acceptance of a seated start (L2331, "acceptable low initial accelerations"): the
// surfaces carry the weight within 1 % and no segment accelerates more than 0.05 g at t = 0.
constexpr double seating_weight_tolerance = 0.01;
constexpr double seating_acceleration_limit = 0.05 * standard_gravity;

void add_seating_figures(const SeatedEquilibrium& seated, Results& results) {
  auto scalar = [&results](const std::string& name, double value, const std::string& unit, const std::string& text) {
    results.scalars.push_back({"seating." + name, value, unit, text});
  };
  scalar("vertical_force", seated.vertical_contact_force, "N", "upward force of the vehicle's surfaces on the seated occupant at t = 0");
  scalar("weight", seated.weight, "N", "weight of every segment");
  scalar("largest_acceleration", seated.largest_acceleration, "m/s^2",
         "largest segment CG acceleration at t = 0 (" + seated.largest_acceleration_segment + ")");
  scalar("iterations", seated.iterations, "", "KINSOL iterations of the seating balance");
  char text[400];
  std::snprintf(text, sizeof text,
                "seating: the surfaces carry %.2f %% of the weight (%.1f of %.1f N) and the largest segment acceleration "
                "at t = 0 is %.4f g (%s), after %d KINSOL iterations",
                100.0 * seated.vertical_contact_force / seated.weight, seated.vertical_contact_force, seated.weight,
                seated.largest_acceleration / standard_gravity, seated.largest_acceleration_segment.c_str(), seated.iterations);
  results.messages.push_back(text);
  for (const auto& locked : seated.locked_torques) {
    std::snprintf(text, sizeof text, "seating: locked %s holds %.4g N m at rest; its maximum torque is now %.4g N m",
                  locked.joint.c_str(), locked.static_torque, locked.max_torque);
    results.messages.push_back(text);
  }
}

} // namespace

namespace {

// The run's energy balance and the quaternions' drift, as scalars (pipeline/run/physics_gates
// judges them).
void add_balance_figures(const Model& model, const EnergyBalanceWatch& balance, double quaternion_drift, Results& results) {
  char text[200];
  std::snprintf(text, sizeof text,
                "largest |change of energy.total - work of the vehicle| over the output samples, at %.4f s",
                balance.time_of_largest);
  results.scalars.push_back({"energy.largest_imbalance", balance.largest_imbalance, "J", text});
  results.scalars.push_back({"energy.balance_scale", balance.scale, "J",
                             "largest energy at play: kinetic, the vehicle's work, dissipated, or a change of potential "
                             "or spring energy"});
  for (const Joint& joint : model.joints)
    if (joint.type == JointType::ball || joint.type == JointType::free) {
      results.scalars.push_back({"joints.largest_quaternion_drift", quaternion_drift, "",
                                 "largest | |q| - 1 | of the ball and free joints' quaternions over the output samples"});
      break;
    }
}

} // namespace

Results simulate(const Model& model, ForwardSensitivities* sensitivities) {
  if (sensitivities)
    if (const std::string why = sensitivities_not_covered(model); !why.empty())
      throw std::invalid_argument("forward sensitivities: " + why);
  if (model.seating.enabled) {
    Model seated = model;
    const SeatedEquilibrium equilibrium = settle_seated_occupant(seated);
    seated.seating.enabled = false;
    const double weight_error = std::abs(equilibrium.vertical_contact_force / equilibrium.weight - 1.0);
    if (weight_error > seating_weight_tolerance || equilibrium.largest_acceleration > seating_acceleration_limit) {
      char text[400];
      std::snprintf(text, sizeof text,
                    "seating equilibrium not accepted: the surfaces carry %.2f %% of the weight (within %.0f %% needed) "
                    "and %s accelerates %.3f g at t = 0 (below %.2f g needed; %d locked axes break at the start)",
                    100.0 * equilibrium.vertical_contact_force / equilibrium.weight, 100.0 * seating_weight_tolerance,
                    equilibrium.largest_acceleration_segment.c_str(), equilibrium.largest_acceleration / standard_gravity,
                    seating_acceleration_limit / standard_gravity, equilibrium.unlocked_at_start);
      throw std::runtime_error(text);
    }
    Results results = simulate(seated, nullptr);
    add_seating_figures(equilibrium, results);
    return results;
  }
  if (model.solver.analysis == Analysis::quasi_static) {
    return simulate_quasi_static(model);
  }
  const auto wall_start = std::chrono::steady_clock::now();
  const SolverSettings& settings = model.solver;
  State state = make_state(model);
  if (!model.harnesses.empty() || !model.standard_belts.empty()) {
    compute_kinematics(model, state);
    initialize_harnesses(model, state);
    initialize_standard_belts(model, state);
  }
  if (!model.airbags.empty()) {
    compute_kinematics(model, state);
    initialize_airbags(model, state);
  }
  long events = unlock_overloaded_joints(model, state);
  Results results;
  results.case_name = model.name;
  OutputRecorder recorder(model, results);
  Integration integration{&model, &state, {}, sensitivities};

  Cvode cvode;
  RestartJacobian restart_jacobian; // after cvode: its matrix goes before CVODE's context
  check(SUNContext_Create(nullptr, &cvode.context), "SUNContext_Create", 0.0);
  const int size = flat_state_size(state);
  cvode.y = N_VNew_Serial(size, cvode.context);
  cvode.interpolated = N_VNew_Serial(size, cvode.context);
  store_state(state, N_VGetArrayPointer(cvode.y));

  const bool bdf = settings.method == IntegrationMethod::bdf;
  cvode.memory = CVodeCreate(bdf ? CV_BDF : CV_ADAMS, cvode.context);
  check(CVodeInit(cvode.memory, right_hand_side, 0.0, cvode.y), "CVodeInit", 0.0);
  check(CVodeSetUserData(cvode.memory, &integration), "CVodeSetUserData", 0.0);
  // CVODE's own error printout is left out: a failure is reported by the run's message instead.
  check(CVodeSetErrHandlerFn(cvode.memory, quiet_error_handler, nullptr), "CVodeSetErrHandlerFn", 0.0);
  check(CVodeSStolerances(cvode.memory, settings.relative_tolerance, settings.absolute_tolerance), "CVodeSStolerances", 0.0);
  std::optional<JointBlockPreconditioner> preconditioner;
  if (bdf && settings.linear_solver == LinearSolver::krylov) {
    preconditioner.emplace(model, state);
    integration.preconditioner = &*preconditioner;
    cvode.linear_solver = SUNLinSol_SPGMR(cvode.y, SUN_PREC_LEFT, 0, cvode.context);
    check(CVodeSetLinearSolver(cvode.memory, cvode.linear_solver, nullptr), "CVodeSetLinearSolver", 0.0);
    check(CVodeSetPreconditioner(cvode.memory, preconditioner_setup, preconditioner_solve), "CVodeSetPreconditioner", 0.0);
  } else if (bdf) {
    cvode.matrix = SUNDenseMatrix(size, size, cvode.context);
    cvode.linear_solver = SUNLinSol_Dense(cvode.y, cvode.matrix, cvode.context);
    check(CVodeSetLinearSolver(cvode.memory, cvode.linear_solver, cvode.matrix), "CVodeSetLinearSolver", 0.0);
    // Belts restart the integrator every update: keep the Jacobian across those restarts.
    if (!model.harnesses.empty()) {
      restart_jacobian.memory = cvode.memory;
      restart_jacobian.right_hand_side = right_hand_side;
      restart_jacobian.user_data = &integration;
      integration.jacobian = &restart_jacobian;
      check(CVodeSetJacFn(cvode.memory, jacobian_function), "CVodeSetJacFn", 0.0);
    }
  } else {
    cvode.nonlinear_solver = SUNNonlinSol_FixedPoint(cvode.y, 0, cvode.context);
    check(CVodeSetNonlinearSolver(cvode.memory, cvode.nonlinear_solver), "CVodeSetNonlinearSolver", 0.0);
  }
  check(CVodeSetMaxNumSteps(cvode.memory, 10000000), "CVodeSetMaxNumSteps", 0.0);
  if (settings.max_step > 0.0) check(CVodeSetMaxStep(cvode.memory, settings.max_step), "CVodeSetMaxStep", 0.0);
  if (settings.initial_step > 0.0) check(CVodeSetInitStep(cvode.memory, settings.initial_step), "CVodeSetInitStep", 0.0);
  check(CVodeSetStopTime(cvode.memory, settings.end_time), "CVodeSetStopTime", 0.0);
  register_events(cvode, integration);
  // The vehicle's work: a quadrature outside CVODES's error test, so the steps are those without it.
  if (model.vehicle.kind != VehicleMotion::Kind::none || !model.airbags.empty()) {
    cvode.external_work = N_VNew_Serial(1, cvode.context);
    cvode.external_work_interpolated = N_VNew_Serial(1, cvode.context);
    N_VConst(0.0, cvode.external_work);
    check(CVodeQuadInit(cvode.memory, external_power_function, cvode.external_work), "CVodeQuadInit", 0.0);
  }
  if (sensitivities)
    sensitivities->attach(model, state, cvode.memory, cvode.context, !bdf,
                          reinterpret_cast<void*>(&sensitivity_right_hand_side));

  // Output times k * interval up to the end time.
  const double interval = settings.output_interval;
  const long output_count = static_cast<long>(std::floor(settings.end_time / interval + 1e-9)) + 1;
  // Kinematic frames every few outputs (Results::kinematics).
  results.kinematics = describe_kinematics(model);
  const long frame_every =
      std::lround(kinematic_frame_interval(settings.end_time, interval) / interval);
  long sample = 0;
  // The energy balance and the quaternions' drift, watched at the outputs (the balance needs the
  // joints' spring energies: the dynamics at every sample).
  EnergyBalanceWatch energy_balance;
  double quaternion_drift = 0.0;
  auto record_at = [&](double time, const double* y, double external_work) {
    load_state(state, time, y);
    state.external_work = external_work;
    prepare_outputs(model, state, true);
    energy_balance.watch(compute_energies(model, state), time);
    quaternion_drift = std::max(quaternion_drift, quaternion_norm_drift(model, state));
    recorder.record(model, state, time);
    if (sample++ % frame_every == 0) record_kinematic_frame(model, state, time, results.kinematics);
    if (sensitivities) sensitivities->record(cvode.memory, time, y);
  };
  record_at(0.0, N_VGetArrayPointer(cvode.y), 0.0);
  long next_output = 1;

  long reinitializations = 0, steps = 0, rhs_evaluations = 0;
  std::vector<double> first_contact_time(model.contacts.size(), -1.0);
  std::vector<UnloadingAtMaximum> unloading_at_maximum(model.contacts.size());
  // Contacts whose ellipsoid goes through its plane between accepted steps (the kinematics of
  // t = 0 are in place from its output).
  PassThroughWatch pass_through = start_pass_through_watch(model, state, 0.0);
  // A contact that holds from the start has its first contact at t = 0.
  for (std::size_t c = 0; c < model.contacts.size(); ++c)
    if (state.contacts[c].in_contact) first_contact_time[c] = 0.0;

  // CVODE's counters restart at every re-initialisation; add them up.
  auto add_counters = [&] {
    long count = 0;
    CVodeGetNumSteps(cvode.memory, &count);
    steps += count;
    CVodeGetNumRhsEvals(cvode.memory, &count);
    rhs_evaluations += count;
  };
  double time = 0.0, belt_update_time = 0.0, accepted_time = 0.0;
  // Belts rebalance at fixed intervals, the integrator stopping and restarting there.
  double belt_interval = 0.0;
  for (const Harness& harness : model.harnesses)
    belt_interval = belt_interval > 0.0 ? std::min(belt_interval, harness.update_interval) : harness.update_interval;
  double next_belt_update = belt_interval > 0.0 ? belt_interval : settings.end_time;
  auto set_stop_time = [&] {
    check(CVodeSetStopTime(cvode.memory, std::min(next_belt_update, settings.end_time)), "CVodeSetStopTime", time);
  };
  set_stop_time();
  ProgressWatch progress = start_progress_watch(settings);
  // A run stopped before its end keeps its results up to then, and says why.
  auto stop_run = [&results](const std::string& why) {
    results.solver.stopped_early = why + "; the run stops there and keeps its results up to then";
    results.messages.push_back(results.solver.stopped_early);
  };
  while (next_output < output_count) {
    const int flag = CVode(cvode.memory, settings.end_time, cvode.y, &time, CV_ONE_STEP);
    // CVODE gave up: say where and in what, and keep the results up to the last step reached.
    if (flag < 0) {
      double last_step = 0.0;
      CVodeGetLastStep(cvode.memory, &last_step);
      load_state(state, time, N_VGetArrayPointer(cvode.y));
      char* flag_name = CVodeGetReturnFlagName(flag);
      const std::string failure =
          describe_integrator_failure(flag_name, time, last_step, limiting_states_of_last_step(model, state, cvode.memory, cvode.context, size));
      std::free(flag_name);
      stop_run(failure);
      break;
    }
    // A run that cannot make progress stops within its budgets, saying why and where.
    if (const std::string stall = watch_progress(settings, progress, cvode.memory, time); !stall.empty()) {
      load_state(state, time, N_VGetArrayPointer(cvode.y));
      stop_run(stall + "; " + limiting_states_of_last_step(model, state, cvode.memory, cvode.context, size) + ". " + progress_advice);
      break;
    }
    // The quadrature at the step, to restart it from there.
    if (cvode.external_work) {
      double reached = time;
      check(CVodeGetQuad(cvode.memory, &reached, cvode.external_work), "CVodeGetQuad", time);
    }
    while (next_output < output_count && next_output * interval <= time * (1.0 + 1e-12)) {
      const double output_time = std::min(next_output * interval, time);
      check(CVodeGetDky(cvode.memory, output_time, 0, cvode.interpolated), "CVodeGetDky", output_time);
      double external_work = 0.0;
      if (cvode.external_work) {
        check(CVodeGetQuadDky(cvode.memory, output_time, 0, cvode.external_work_interpolated), "CVodeGetQuadDky", output_time);
        external_work = N_VGetArrayPointer(cvode.external_work_interpolated)[0];
      }
      record_at(output_time, N_VGetArrayPointer(cvode.interpolated), external_work);
      ++next_output;
    }
    // Contacts remember their loading at accepted steps; belts rebalance at their update times.
    const bool belt_update = belt_interval > 0.0 && time >= next_belt_update * (1.0 - 1e-12);
    if (!model.contacts.empty() || belt_update || !model.standard_belts.empty() || !model.airbags.empty()) {
      load_state(state, time, N_VGetArrayPointer(cvode.y));
      compute_kinematics(model, state);
      if (!model.contacts.empty()) {
        accept_contact_step(model, state);
        track_unloading(state, unloading_at_maximum);
        watch_pass_through(model, state, time, pass_through);
        if (sensitivities) sensitivities->accept_step(cvode.memory, time, N_VGetArrayPointer(cvode.y));
      }
      // Bags let gas out through their vents, and deploying ones take in what the bodies press.
      if (!model.airbags.empty()) {
        compute_airbags(model, state);
        accept_airbag_step(model, state, time - accepted_time);
        accepted_time = time;
      }
      // A standard belt that has lost its path stops the run; the results so far are kept.
      if (!model.standard_belts.empty()) {
        if (const std::string lost = accept_standard_belt_step(model, state); !lost.empty()) {
          stop_run(lost);
          break;
        }
      }
    }
    if (belt_update) {
      accept_harness_step(model, state, time - belt_update_time);
      belt_update_time = time;
      while (next_belt_update <= time * (1.0 + 1e-12)) next_belt_update += belt_interval;
      if (time < settings.end_time) {
        add_counters();
        check(CVodeReInit(cvode.memory, time, cvode.y), "CVodeReInit", time);
        if (cvode.external_work) check(CVodeQuadReInit(cvode.memory, cvode.external_work), "CVodeQuadReInit", time);
        register_events(cvode, integration);
        restart_jacobian.reuse_next = true;
        ++reinitializations;
      }
      set_stop_time();
    }
    if (flag == CV_ROOT_RETURN) {
      std::vector<int> found(integration.root_count());
      check(CVodeGetRootInfo(cvode.memory, found.data()), "CVodeGetRootInfo", time);
      load_state(state, time, N_VGetArrayPointer(cvode.y));
      compute_kinematics(model, state);
      const std::vector<JointEvent> pending = integration.events;
      bool state_changed = false;
      for (std::size_t i = 0; i < pending.size(); ++i) {
        if (found[i] == 0) continue;
        apply_joint_event(model, state, pending[i]);
        state_changed = true;
        ++events;
      }
      if (state_changed) events += unlock_overloaded_joints(model, state);
      for (std::size_t c = 0; c < model.contacts.size(); ++c)
        if (found[pending.size() + c] != 0 && first_contact_time[c] < 0.0) first_contact_time[c] = time;
      // A bag that has just become full: its gas carries pressure from here; the integrator restarts.
      for (std::size_t b = 0; b < model.airbags.size(); ++b)
        if (found[pending.size() + model.contacts.size() + b] != 0) {
          fill_airbag(model, state, static_cast<int>(b), time);
          state_changed = true;
          ++events;
        }
      if (state_changed) {
        std::vector<double> before;
        if (sensitivities) before.assign(N_VGetArrayPointer(cvode.y), N_VGetArrayPointer(cvode.y) + size);
        store_state(state, N_VGetArrayPointer(cvode.y));
        if (sensitivities)
          sensitivities->apply_events(cvode.memory, time, before.data(), N_VGetArrayPointer(cvode.y), pending, found, state);
        add_counters();
        restart_jacobian.reuse_next = false;
        check(CVodeReInit(cvode.memory, time, cvode.y), "CVodeReInit", time);
        if (cvode.external_work) check(CVodeQuadReInit(cvode.memory, cvode.external_work), "CVodeQuadReInit", time);
        if (sensitivities) sensitivities->reinitialize(cvode.memory);
        register_events(cvode, integration);
        ++reinitializations;
      }
    }
    if (time >= settings.end_time) break;
  }
  recorder.finish(model);

  add_counters();
  report_unloading_fallbacks(model, unloading_at_maximum, results);
  for (std::string& message : pass_through_messages(model, pass_through)) results.messages.push_back(std::move(message));
  for (std::size_t h = 0; h < model.harnesses.size(); ++h) {
    const HarnessWorkspace& work = state.harnesses[h];
    if (work.iteration_limit_hits == 0) continue;
    char text[400];
    std::snprintf(text, sizeof text,
                  "harness %s: the belt balance stopped at its limit of %d passes, short of its tolerance %.3g, at %ld of "
                  "%ld belt updates; raise max_iterations or loosen tolerance",
                  model.harnesses[h].name.c_str(), model.harnesses[h].max_iterations, model.harnesses[h].tolerance,
                  work.iteration_limit_hits, work.rebalances);
    results.messages.push_back(text);
  }
  for (std::size_t b = 0; b < model.airbags.size(); ++b)
    if (model.airbags[b].inflating)
      results.scalars.push_back({model.airbags[b].name + ".time_full", state.airbags[b].full_time, "s",
                                 state.airbags[b].full_time < 0.0 ? "the bag did not become full during the run (-1)"
                                                                  : "time the deploying bag became full"});
  for (std::size_t c = 0; c < model.contacts.size(); ++c) {
    Scalar scalar;
    scalar.name = model.contacts[c].name + ".time_of_first_contact";
    scalar.value = first_contact_time[c];
    scalar.unit = "s";
    scalar.description = first_contact_time[c] < 0.0 ? "no contact during the run (-1)"
                                                      : "time the ellipsoid first reached the plane";
    results.scalars.push_back(scalar);
    // How deep it went: beyond its force-deflection function's last point the force is held.
    results.scalars.push_back({model.contacts[c].name + ".largest_deflection", state.contact_histories[c].d_max, "m",
                               "largest deflection of any accepted step"});
  }
  add_balance_figures(model, energy_balance, quaternion_drift, results);
  results.solver.method = bdf ? "bdf" : "adams";
  results.solver.relative_tolerance = settings.relative_tolerance;
  results.solver.absolute_tolerance = settings.absolute_tolerance;
  results.solver.steps = steps;
  results.solver.rhs_evaluations = rhs_evaluations;
  results.solver.events = events;
  results.solver.reinitializations = reinitializations;
  results.solver.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return results;
}

} // namespace cvs
