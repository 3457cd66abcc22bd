// What to say when CVODE gives up: the time, the step it last took, and the states whose
// estimated local errors (weighted by CVODE's own tolerances) limited it, named as a user knows
// them (the joint and the segment it carries, position or velocity, which coordinate), so that a
// failed run points at the part of the model that blew up.
#pragma once

#include "core/model.hpp"
#include "core/state.hpp"

#include <sundials/sundials_context.h>

#include <string>

namespace cvs {

// A flat state index (q, then v, then the dissipated energy; core/simulate) in words, e.g.
// "velocity 2 of joint NP (segment HEAD)".
std::string describe_state_component(const Model& model, const State& state, int index);

// "the largest weighted local errors are in A (e1), B (e2), C (e3)": the three states with the
// largest |local error x weight| (a non-finite error counts as the largest), named.
std::string describe_limiting_states(const Model& model, const State& state, const double* local_errors, const double* weights,
                                     int size);

// describe_limiting_states from CVODE's estimated local errors and error weights of its last step.
std::string limiting_states_of_last_step(const Model& model, const State& state, void* cvode_memory, SUNContext context, int size);

// The stop message: `flag_name` as CVODE names it (e.g. "CV_CONV_FAILURE"), the time reached,
// the last step size, `limiting_states` (describe_limiting_states) and what to check.
std::string describe_integrator_failure(const char* flag_name, double time, double last_step, const std::string& limiting_states);

} // namespace cvs
