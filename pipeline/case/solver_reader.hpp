// The case's "solver": the analysis (dynamic or quasi-static), the integration method, CVODE's
// tolerances and steps, the end time and the output interval, in SI.
#pragma once

#include "core/model.hpp"
#include "pipeline/json/json_reader.hpp"

namespace cvs {

SolverSettings read_solver(const JsonValue& value);

} // namespace cvs
