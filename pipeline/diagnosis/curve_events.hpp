// The events of a curve — onset, global maximum and minimum, and its prominent peaks — and the
// timing of the same events in a simulated curve against a measured one.
// Prominence is the topographic one (as scipy.signal.peak_prominences computes it): from a peak,
// go left and right until the curve rises above the peak or the record ends; the lowest point on
// each side is that side's base, and the prominence is the peak's height above the higher base.
#pragma once

#include "pipeline/signal/signal.hpp"

#include <string>
#include <vector>

namespace cvs {

// kind: "onset", "maximum", "minimum", or "peak_1", "peak_2", … ; value: the curve's (signed) value.
struct CurveEvent {
  std::string kind;
  double time;
  double value;
};

// The events of a curve, at its samples (no interpolation), in this order:
//   "onset"   the first sample where |value − value at start| > 5 % of the curve's largest
//             |value − value at start| (absent for a constant curve);
//   "maximum" and "minimum", the global ones (the first sample of several equal);
//   "peak_k"  the local maxima of |value| whose prominence is at least 10 % of max|value|, in time
//             order. A local maximum is a sample, or the middle sample of a flat run, with a lower
//             sample on each side, so the first and last samples are never peaks.
// Throws std::invalid_argument for an empty curve, time and values of different sizes, times not
// strictly increasing or a non-finite value.
std::vector<CurveEvent> curve_events(const Signal& curve);

struct EventTiming {
  std::string kind;
  double measured_time, simulated_time;
  double measured_value, simulated_value;
  double time_error; // simulated − measured, s
};

// The events of the same kind found in both curves, in the measured curve's event order. Peaks pair
// by their number: peak_k of one with peak_k of the other, so a peak found in only one curve shifts
// the pairing of the later ones. Throws as curve_events.
std::vector<EventTiming> match_events(const Signal& measured, const Signal& simulated);

} // namespace cvs
