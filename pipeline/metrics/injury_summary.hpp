// The injury criteria of one resultant acceleration curve in g: HIC15 and HIC36 with their
// windows, the severity index (HSI for the head, CSI for the chest) and the 3 ms clip.
#pragma once

#include "pipeline/metrics/injury_criteria.hpp"
#include "pipeline/signal/signal.hpp"

#include <nlohmann/json.hpp>

namespace cvs {

struct InjurySummary {
  HeadInjuryCriterion hic15{};
  HeadInjuryCriterion hic36{};
  double severity_index = 0.0;   // Gadd: integral of a^2.5 dt, a in g, t in s
  double three_ms_clip = 0.0;    // g, cumulative form (exceeded for 3 ms in all)
  double three_ms_clip_single = 0.0; // g, single-peak form (one 3 ms window)
};

// The curve is resampled to `interval` (10 kHz by default) when it is not uniformly sampled.
InjurySummary injury_summary(const Signal& resultant_g, double interval = 1e-4);

nlohmann::json to_json(const InjurySummary& summary);

} // namespace cvs
