// The report warns that inconsistent R and G silently change R (core/force_deflection_history
// falls back to another unloading then). Per contact, the unloading built at its largest
// deflection so far, kept so that a run can say at its end which R it used.
#pragma once

#include "core/model.hpp"
#include "core/results.hpp"
#include "core/state.hpp"

#include <vector>

namespace cvs {

struct UnloadingAtMaximum {
  double deflection = 0.0;
  ForceDeflectionHistory::Unloading unloading = ForceDeflectionHistory::Unloading::loading_curve;
  double requested_r = 1.0, g = 0.0, obtained_r = 1.0;
};

// After an accepted step: each contact's unloading at a new largest deflection.
void track_unloading(const State& state, std::vector<UnloadingAtMaximum>& tracked);

// At the run's end: a message for each contact whose unloading fell back.
void report_unloading_fallbacks(const Model& model, const std::vector<UnloadingAtMaximum>& tracked, Results& results);

} // namespace cvs
