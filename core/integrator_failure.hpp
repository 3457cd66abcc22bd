// What to say when CVODE gives up: the time, the step it last took, and the states whose
// estimated local errors (weighted by CVODE's own tolerances) limited it, named as a user knows
// them (the joint and the segment it carries, position or velocity, which coordinate), so that a
// failed run points at the part of the model that blew up.
#pragma once

#include "core/model.hpp"
#include "core/state.hpp"

#include <string>

namespace cvs {

// A flat state index (q, then v, then the dissipated energy; core/simulate) in words, e.g.
// "velocity 2 of joint NP (segment HEAD)".
std::string describe_state_component(const Model& model, const State& state, int index);

// The stop message: `flag_name` as CVODE names it (e.g. "CV_CONV_FAILURE"), the time reached,
// the last step size, and the three states with the largest |local error x weight| (a
// non-finite error counts as the largest).
std::string describe_integrator_failure(const Model& model, const State& state, const char* flag_name, double time,
                                        double last_step, const double* local_errors, const double* weights, int size);

} // namespace cvs
