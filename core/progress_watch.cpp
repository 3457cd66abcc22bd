#include "core/progress_watch.hpp"

#include <cvodes/cvodes.h>

#include <cstdio>

namespace cvs {

ProgressWatch start_progress_watch(const SolverSettings& settings) {
  ProgressWatch watch;
  watch.start = std::chrono::steady_clock::now();
  watch.minimum_step = settings.min_step > 0.0 ? settings.min_step : 1e-12 * settings.end_time;
  return watch;
}

std::string watch_progress(const SolverSettings& settings, ProgressWatch& watch, void* cvode_memory, double time) {
  ++watch.accepted_steps;
  double last_step = 0.0;
  CVodeGetLastStep(cvode_memory, &last_step);
  watch.steps_below_minimum = last_step < watch.minimum_step ? watch.steps_below_minimum + 1 : 0;
  const double wall = settings.max_wall_seconds > 0.0
                          ? std::chrono::duration<double>(std::chrono::steady_clock::now() - watch.start).count()
                          : 0.0;
  // The pace of the last block, projected to the end against the steps the budget has left.
  double needed = 0.0, mean_step = 0.0;
  if (settings.max_steps > 0 && watch.accepted_steps % pace_block_steps == 0) {
    mean_step = (time - watch.block_start_time) / static_cast<double>(pace_block_steps);
    needed = mean_step > 0.0 ? (settings.end_time - time) / mean_step : 1e300;
    watch.blocks_over_budget = needed > static_cast<double>(settings.max_steps - watch.accepted_steps) ? watch.blocks_over_budget + 1 : 0;
    watch.block_start_time = time;
  }
  char what[300];
  if (settings.max_steps > 0 && watch.accepted_steps >= settings.max_steps)
    std::snprintf(what, sizeof what, "the run exceeded its step budget: %ld accepted steps (solver.max_steps)", settings.max_steps);
  else if (settings.max_wall_seconds > 0.0 && wall > settings.max_wall_seconds)
    std::snprintf(what, sizeof what, "the run exceeded its wall-time budget: %.3g s (solver.max_wall_seconds) after %ld accepted steps",
                  settings.max_wall_seconds, watch.accepted_steps);
  else if (watch.blocks_over_budget >= 2)
    std::snprintf(what, sizeof what,
                  "at its pace the run would need about %.2g more accepted steps (the last %ld took %.3g s each on average), "
                  "beyond its step budget of %ld (solver.max_steps) with %ld steps taken",
                  needed, pace_block_steps, mean_step, settings.max_steps, watch.accepted_steps);
  else if (watch.steps_below_minimum >= collapsed_step_run)
    std::snprintf(what, sizeof what, "the step size collapsed: %d accepted steps in a row shorter than %.3g s (solver.min_step)",
                  collapsed_step_run, watch.minimum_step);
  else
    return {};
  long error_test_failures = 0, convergence_failures = 0;
  CVodeGetNumErrTestFails(cvode_memory, &error_test_failures);
  CVodeGetNumNonlinSolvConvFails(cvode_memory, &convergence_failures);
  char where[240];
  std::snprintf(where, sizeof where, " reached t = %.6g s of %.6g s, the last step %.3g s, with %ld error-test and %ld convergence failures",
                time, settings.end_time, last_step, error_test_failures, convergence_failures);
  return std::string(what) + where;
}

} // namespace cvs
