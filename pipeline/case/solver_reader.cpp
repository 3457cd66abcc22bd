#include "pipeline/case/solver_reader.hpp"

#include "pipeline/case/case_fields.hpp"
#include "pipeline/units/units.hpp"

#include <cmath>
#include <string>

namespace cvs {

SolverSettings read_solver(const JsonValue& value) {
  const JsonObject object = value.object();
  object.allow_only({"analysis", "method", "relative_tolerance", "absolute_tolerance", "initial_step", "max_step",
                     "end_time", "output_interval", "max_steps", "max_wall_seconds", "min_step", "linear_solver"});
  SolverSettings solver;
  if (auto analysis = object.find("analysis"))
    solver.analysis = analysis->choice({"dynamic", "quasi_static"}) == "quasi_static" ? Analysis::quasi_static
                                                                                        : Analysis::dynamic;
  if (auto method = object.find("method"))
    solver.method = method->choice({"adams", "bdf"}) == "adams" ? IntegrationMethod::adams : IntegrationMethod::bdf;
  if (auto linear_solver = object.find("linear_solver")) {
    solver.linear_solver = linear_solver->choice({"dense", "krylov"}) == "krylov" ? LinearSolver::krylov : LinearSolver::dense;
    if (solver.method != IntegrationMethod::bdf) linear_solver->fail("a linear solver is BDF's: Adams iterates without one");
  }
  auto positive = [&object](const std::string& key, Dimension dimension, double fallback) {
    const auto field = object.find(key);
    if (!field) return fallback;
    const double quantity = field->quantity(dimension);
    if (!(quantity > 0.0)) field->fail("expected a positive number");
    return quantity;
  };
  solver.relative_tolerance = positive("relative_tolerance", Dimension::dimensionless, solver.relative_tolerance);
  solver.absolute_tolerance = positive("absolute_tolerance", Dimension::dimensionless, solver.absolute_tolerance);
  solver.initial_step = non_negative_or(object, "initial_step", Dimension::time, solver.initial_step);
  solver.max_step = non_negative_or(object, "max_step", Dimension::time, solver.max_step);
  object.at("end_time");
  solver.end_time = positive("end_time", Dimension::time, 0.0);
  solver.output_interval = positive("output_interval", Dimension::time, solver.output_interval);
  // The budgets: a whole number of steps (0: no limit), wall seconds whatever the case's time unit.
  if (auto steps = object.find("max_steps")) {
    const double count = steps->number();
    if (!(count >= 0.0) || count != std::floor(count) || count > 1e15) steps->fail("expected a whole number of steps, 0 for no limit");
    solver.max_steps = static_cast<long>(count);
  }
  if (auto wall = object.find("max_wall_seconds")) {
    solver.max_wall_seconds = wall->number();
    if (!(solver.max_wall_seconds >= 0.0)) wall->fail("expected a number of wall-clock seconds, 0 for no limit");
  }
  solver.min_step = non_negative_or(object, "min_step", Dimension::time, solver.min_step);
  return solver;
}

} // namespace cvs
