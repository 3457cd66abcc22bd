// What the overlay of a curve comparison draws beside its two curves, computed with them: the
// residual simulated − measured, and the ISO/TS 18571 corridor half-widths around the measured
// curve (inner ±0.05·max|measured|, outer ±0.5·max|measured|).
#pragma once

#include "pipeline/comparison/case_validation.hpp"
#include "pipeline/signal/signal.hpp"

namespace cvs {

// simulated − measured at each measured time inside the simulated time range, the simulated curve
// linearly interpolated (sample by sample on a shared grid). Samples with a non-finite time or
// value are left out of both curves first.
Signal residual_at_measured_times(const Signal& measured, const Signal& simulated);

// Sets comparison.residual and the corridor half-widths from its measured and simulated curves.
void add_residual_and_corridors(CurveComparison& comparison);

} // namespace cvs
