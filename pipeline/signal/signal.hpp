// A sampled curve (a measured or simulated channel) and the time-base operations the validation
// metrics need: resampling onto a uniform grid, putting a test and a CAE curve on the time range
// they share (10 kHz by default, as ISO/TS 18571 expects), and shifting a curve in time.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cvs {

// Values at strictly increasing times (s); the sampling may be uniform or not.
struct Signal {
  std::vector<double> time;
  std::vector<double> values;
};

// Tolerance of a recorded time base, as a fraction of dt: room for times printed with few digits.
// The CFC filter, the noise floor, the residual spectrum and the corridor windows accept it.
constexpr double recorded_grid_tolerance = 1e-3;

// The median of `values`: the middle value, or the mean of the two middle ones for an even count.
// `values` must not be empty.
double median(std::vector<double> values);

// The sampling interval of a uniform time base: dt = (t_last − t_first)/(n − 1) when there are at
// least two times, dt is positive and finite, and every t_i lies within tolerance·dt of
// t_first + i·dt; nullopt otherwise. The project's one uniform-grid check.
std::optional<double> uniform_interval(const std::vector<double>& time, double tolerance = 1e-6);

// The sampling interval of `signal`, which must have at least `minimum_samples` finite values on a
// uniform time base (uniform_interval with `tolerance`). Throws std::invalid_argument "<what>: ..."
// saying which condition fails.
double require_uniform_sampling(const Signal& signal, std::size_t minimum_samples, double tolerance, const std::string& what);

// Linear interpolation of `signal` onto t_k = start + k·interval, k = 0..floor((end − start)/interval
// + 1e-9). Every t_k must lie within the signal's time range (a grid point beyond an end by less
// than 1e-6·interval, a rounding artefact, takes the end value). Throws std::invalid_argument for an
// empty signal, time and values of different sizes, times not strictly increasing, a non-positive
// or non-finite interval, end < start, or a grid reaching outside the signal.
Signal resample(const Signal& signal, double start, double end, double interval);

// `signal` resampled onto the time range it shares with `other` (from the later start to the
// earlier end) at the given interval. Throws std::invalid_argument when the ranges do not overlap.
Signal common_base(const Signal& signal, const Signal& other, double interval = 1e-4);

// Both curves on their shared time range, same grid and length: {test, cae}. pyisomme's
// correlation module does the same before ISO/TS 18571 (10 kHz over the shared range).
std::pair<Signal, Signal> on_common_base(const Signal& test, const Signal& cae, double interval = 1e-4);

// `signal` linearly interpolated at `times` (any order); NaN at a time outside its time range
// (beyond 1e-9 s) and everywhere for an empty signal.
Signal interpolated_at(const Signal& signal, const std::vector<double>& times);

// The same values at time + offset (s): a positive offset delays the curve.
Signal shift_in_time(const Signal& signal, double offset);

} // namespace cvs
