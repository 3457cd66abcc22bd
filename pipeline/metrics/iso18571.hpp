// ISO/TS 18571 objective rating of a CAE curve against a test curve: corridor, phase, magnitude
// (dynamic time warping) and slope ratings and their weighted sum, as the TU Graz/VSI reference
// implementation computes them (objective_rating_metrics; copy in yeonsoo-p/ISO18571
// rating_original.py), with the zero and constant curve guards of the hardened version
// (yeonsoo-p/ISO18571 iso18571_reference/_common.py). Definitions:
// ISO/TS 18571:2014, sections 5.2 to 5.6.
#pragma once

#include <string>
#include <vector>

namespace cvs {

// ISO/TS 18571 corridor half-widths as fractions of max|measured|: a_0 (inner) and b_0 (outer).
inline constexpr double iso18571_inner_corridor_fraction = 0.05;
inline constexpr double iso18571_outer_corridor_fraction = 0.5;

struct Iso18571Rating {
  double corridor;  // Z, of the unshifted curves
  double phase;     // EP
  double magnitude; // EM, of the phase-shifted curves
  double slope;     // ES, of the phase-shifted curves
  double overall;   // R = 0.4·Z + 0.2·EP + 0.2·EM + 0.2·ES
  // n_ε, signed: > 0 when the CAE curve lags the test (test[k] pairs with cae[k + n]), < 0 when
  // it leads (test[k + |n|] pairs with cae[k]).
  int phase_shift_samples;
  std::string grade; // "excellent", "good", "fair" or "poor"
};

// Rates `cae` against `test`, both already on a common base (same length, same start, 10 kHz:
// see on_common_base). Never NaN: a zero or constant curve is rated 1 where the curves are equal
// and 0 where they are not. Throws std::invalid_argument for empty curves, different lengths or a
// non-finite value.
Iso18571Rating iso18571_rating(const std::vector<double>& test, const std::vector<double>& cae);

// The grade of an overall rating R: > 0.94 excellent, > 0.80 good, > 0.58 fair, else poor
// (Sherlock-Holmes-221B-droid/ISO-18571-Calculator README; a CORA note repeats them).
std::string iso18571_grade(double overall);

} // namespace cvs
