// Computing the case scalars (pipeline/case/scalar_requests.hpp) from the results of a run: part of
// the run stage, since the scalars are written into the results file beside the channels.
#pragma once

#include "core/results.hpp"
#include "pipeline/case/scalar_requests.hpp"

#include <vector>

namespace cvs {

// Appends one Scalar per request to results.scalars, in order (so a request may use the times of
// earlier ones). Values between samples are interpolated linearly: at the window ends and for
// value_at. min/max look at the samples strictly inside the window plus the two interpolated end
// values; time_of_min/time_of_max give the (first) time of that extreme, in s. A value is in its
// channel's unit, a time in "s". Window ends outside the sampled time are clamped to it; an `at`
// outside it is an error. Never throws for bad data: an unknown channel, a referenced scalar that
// is missing, not finite or negative (the engine writes -1 for "never happened"), a window that
// ends before it starts or a request named like a scalar already in the Results makes the value
// NaN (or, for the name clash, leaves the request out) and appends a message naming the case
// scalar to results.messages.
void compute_scalars(const std::vector<ScalarRequest>& requests, Results& results);

} // namespace cvs
