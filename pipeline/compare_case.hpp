// The comparisons of one case's results with measured data: each curve CFC-filtered (when the
// case says so) and scored on a common 10 kHz base (records over 20 s: the measured rate) over its window, each scalar against the
// measured value, each resultant acceleration through the injury criteria. A curve the case plots
// against another channel ("against") also carries that abscissa, simulated and measured, sampled
// with each curve (see CurveComparison); its rating is over time all the same.
#pragma once

#include "core/results.hpp"
#include "pipeline/case_loader.hpp"
#include "pipeline/case_validation.hpp"

namespace cvs {

void compare_with_measurements(const LoadedCase& loaded, const Results& results, CaseValidation& validation);

} // namespace cvs
