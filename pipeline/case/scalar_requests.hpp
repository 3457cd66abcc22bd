// Case scalars (README "Case format", "scalars"): single numbers taken from the result channels
// after the run, e.g. the minimum of a flexion angle between the first contact and the end.
// Windows and instants are seconds or the value of a scalar already in the Results (one the
// engine wrote, such as "honeycomb.time_of_first_contact", or an earlier case scalar). These are
// the requests as the case writes them; pipeline/run/case_scalars.hpp computes them.
#pragma once

#include <string>
#include <utility>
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
  // hic: the head injury criterion over the window with no limit on t2 - t1 (FMVSS 208 as of
  // 1980, the report's HIC); hic15, hic36: at most 15 and 36 ms; severity_index: Gadd's (HSI, CSI).
  // These four take a resultant acceleration in g or m/s^2, resampled at 10 kHz in the window.
  enum class Statistic { min, max, value_at, time_of_min, time_of_max, frequency, peak_ratio, hic, hic15, hic36, severity_index };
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

} // namespace cvs
