// Case scalars (README "Case format", "scalars"): single numbers taken from the result channels
// after the run, e.g. the minimum of a flexion angle between the first contact and the end.
// Windows and instants are seconds or the value of a scalar already in the Results (one the
// engine wrote, such as "honeycomb.time_of_first_contact", or an earlier case scalar).
#pragma once

#include "core/results.hpp"

#include <string>
#include <vector>

namespace cvs {

// A time a case scalar uses: absent (a window end falls back to the start or end of the run),
// seconds, or the value (in s) of a scalar in the Results, looked up when the scalars are computed.
struct ScalarTime {
  enum class Kind { none, seconds, scalar };
  Kind kind = Kind::none;
  double seconds = 0.0; // s
  std::string scalar;   // name of the scalar holding the time

  static ScalarTime at_seconds(double time) { return {Kind::seconds, time, {}}; }
  static ScalarTime of_scalar(std::string name) { return {Kind::scalar, 0.0, std::move(name)}; }
};

struct ScalarRequest {
  // frequency: upward zero crossings per second (a channel oscillating about zero), Hz;
  // peak_ratio: the mean ratio of successive extremes' magnitudes (the report's Section 3.3 decay).
  enum class Statistic { min, max, value_at, time_of_min, time_of_max, frequency, peak_ratio };
  std::string name;    // the scalar's name in the Results (unique)
  std::string channel; // the channel it is taken from, e.g. "spine.flexion"
  Statistic statistic = Statistic::max;
  ScalarTime from, to; // window (min, max, time_of_*); none: the start / end of the run
  ScalarTime at;       // value_at only
  std::string description; // empty: one is composed from the request
};

// "min", "max", "value_at", "time_of_min", "time_of_max", "frequency", "peak_ratio", in the order of the enum.
const std::vector<std::string>& scalar_statistic_names();
ScalarRequest::Statistic scalar_statistic(const std::string& name); // throws std::invalid_argument
const std::string& scalar_statistic_name(ScalarRequest::Statistic statistic);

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
