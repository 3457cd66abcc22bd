// The comparisons of one case's results with measured data: each curve CFC-filtered (when the
// case says so) and scored on a common 10 kHz base (records over 20 s: the measured rate) over its window, each scalar against the
// measured value, each resultant acceleration through the injury criteria. A curve the case plots
// against another channel ("against") also carries that abscissa, simulated and measured, sampled
// with each curve (see CurveComparison); its rating is over time all the same. The simulated
// curves the case plots without measurements ("plots") are taken from the results alongside.
#pragma once

#include "core/results.hpp"
#include "pipeline/case/loaded_case.hpp"
#include "pipeline/comparison/case_validation.hpp"

namespace cvs {

// Fills validation.curves, .scalars, .injuries and .plots (the latter by curve_plots); a request
// that cannot be met gives its entry an error (a missing injury channel, a warning) and the others
// go on.
void compare_with_measurements(const LoadedCase& loaded, const Results& results, CaseValidation& validation);

// One CurvePlot per request, in order, from the results' channels at the results' times; a channel
// or abscissa the results lack gives that plot an error naming it instead of samples.
std::vector<CurvePlot> curve_plots(const std::vector<PlotRequest>& requests, const Results& results);

} // namespace cvs
