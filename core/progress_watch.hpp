// Budgets against a run that cannot make progress: CVODE may grind on with ever smaller or ever
// costlier steps without failing (a tolerance the right-hand side's rounding cannot meet, a
// dense Jacobian of hundreds of states), which looks like a silent stall. After every accepted
// step the watch checks the case's budgets (SolverSettings::max_steps, max_wall_seconds,
// min_step) and, when one is exceeded, says which, where the run got to and how CVODE fared; the
// run then stops with its results up to there (core/simulate).
#pragma once

#include "core/model.hpp"

#include <chrono>
#include <string>

namespace cvs {

// Accepted steps in a row below the minimum step that count as a collapsed step size.
inline constexpr int collapsed_step_run = 100;
// The step budget is also watched ahead: after every block of this many accepted steps, the time
// left divided by the block's mean step is the steps the run would still need at that pace; when
// two blocks in a row need more than the budget has left, the run stops then, not hours later.
inline constexpr long pace_block_steps = 1000;

struct ProgressWatch {
  std::chrono::steady_clock::time_point start;
  long accepted_steps = 0;
  int steps_below_minimum = 0; // in a row
  double minimum_step = 0.0;   // s: settings.min_step, or 1e-12 of the end time
  double block_start_time = 0.0; // s, where the current block of pace_block_steps began
  int blocks_over_budget = 0;    // in a row
};

ProgressWatch start_progress_watch(const SolverSettings& settings);

// After an accepted step of CVODE (`cvode_memory`) reaching `time`: empty while the run is within
// its budgets, else what stopped it, e.g. "the run exceeded its step budget: 500000 accepted steps
// (solver.max_steps) reached t = 0.0012 s of 0.002 s, the last step 1.2e-09 s, with 310 error-test
// and 12 convergence failures", or "at its pace the run would need about 7.3e+06 more accepted
// steps (the last 1000 took 2.7e-10 s each on average), beyond its step budget...". CVODE's failure
// counters restart at a re-initialisation.
std::string watch_progress(const SolverSettings& settings, ProgressWatch& watch, void* cvode_memory, double time);

// What to try after a stall, appended to the message.
inline constexpr const char* progress_advice =
    "Try looser tolerances (solver.relative_tolerance, absolute_tolerance), the BDF method for a stiff model, a larger "
    "or no max_step, or look at what acts on that segment then (a contact, belt or joint stop too stiff for its mass); "
    "the budgets are the case's solver.max_steps, max_wall_seconds and min_step";

} // namespace cvs
