// Simple comparisons of a CAE curve with a test curve, beside the ISO/TS 18571 rating: peak value
// and time-of-peak errors, Sprague & Geers magnitude, phase and comprehensive errors, the
// normalised RMS error, and the relative error of two scalars. Definitions: Sprague & Geers
// (Commun. Numer. Meth. Engng 2004) for M, P and C; the others as README "Validation" states them.
#pragma once

#include "pipeline/signal/signal.hpp"

#include <vector>

namespace cvs {

// The sample with the largest |value| (the first one if several tie), with its signed value.
struct Peak {
  double time;
  double value;
};
// Throws std::invalid_argument for an empty signal or time and values of different sizes.
Peak peak_of(const Signal& signal);

// (value − reference)/|reference|; 0 when both are 0. Throws std::invalid_argument when only the
// reference is 0 (the error is unbounded) or either is not finite.
double relative_error(double reference, double value);

// Relative error of the CAE peak magnitude against the test's: relative_error(|peak test|,
// |peak CAE|), each the largest |value| of its curve; > 0 when the CAE curve peaks higher.
double peak_value_error(const Signal& test, const Signal& cae);

// Time of the CAE peak minus time of the test peak (s); > 0 when the CAE curve peaks later.
double time_of_peak_error(const Signal& test, const Signal& cae);

// Sprague & Geers errors (Schwer 2007; studylib.net/doc/5848269): with I_mm = ∫m², I_cc = ∫c²,
// I_mc = ∫m·c (m = test, c = CAE), M = √(I_cc/I_mm) − 1, P = acos(I_mc/√(I_mm·I_cc))/π with the
// argument clamped to [−1, 1], C = √(M² + P²).
struct SpragueGeersErrors {
  double magnitude;     // M: 0.2 for a CAE curve 1.2 times the test
  double phase;         // P in [0, 1]: 0 in phase, 0.5 uncorrelated, 1 opposite
  double comprehensive; // C
};

// Both curves on a common uniform base (same length; see on_common_base); the integrals are
// trapezoid sums, whose common factor dt cancels. Both zero: all 0. A zero CAE curve against a
// non-zero test: M = −1, P = 0.5 (no correlation). Throws std::invalid_argument for empty curves,
// different lengths, or a zero test curve against a non-zero CAE curve (M unbounded).
SpragueGeersErrors sprague_geers(const std::vector<double>& test, const std::vector<double>& cae);

// RMS of (CAE − test) over the test's peak-to-peak range (max − min), on a common base. 0 when the
// curves are equal. Throws std::invalid_argument for empty curves, different lengths, or a
// constant test curve against a different CAE curve (zero range).
double normalized_rms_error(const std::vector<double>& test, const std::vector<double>& cae);

} // namespace cvs
