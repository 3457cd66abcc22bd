#include "pipeline/injury_summary.hpp"

#include <cmath>
#include <stdexcept>

namespace cvs {

namespace {
bool uniformly_sampled(const Signal& signal) {
  if (signal.time.size() < 3) return false;
  const double interval = signal.time[1] - signal.time[0];
  for (std::size_t k = 2; k < signal.time.size(); ++k)
    if (std::abs(signal.time[k] - signal.time[k - 1] - interval) > 1e-9 * std::max(1.0, std::abs(interval))) return false;
  return interval > 0.0;
}
} // namespace

InjurySummary injury_summary(const Signal& resultant_g, double interval) {
  if (resultant_g.time.size() < 2) throw std::invalid_argument("an injury criterion needs at least two samples");
  const Signal uniform = uniformly_sampled(resultant_g)
                             ? resultant_g
                             : resample(resultant_g, resultant_g.time.front(), resultant_g.time.back(), interval);
  const double step = uniform.time[1] - uniform.time[0];
  InjurySummary summary;
  summary.hic15 = hic15(uniform.values, step, uniform.time.front());
  summary.hic36 = hic36(uniform.values, step, uniform.time.front());
  summary.severity_index = severity_index(uniform.values, step);
  summary.three_ms_clip = three_ms_clip(uniform.values, step);
  summary.three_ms_clip_single = three_ms_clip_single(uniform.values, step);
  return summary;
}

nlohmann::json to_json(const InjurySummary& summary) {
  auto window = [](const HeadInjuryCriterion& hic) { return nlohmann::json{{"value", hic.value}, {"t1_s", hic.t1}, {"t2_s", hic.t2}}; };
  return {{"hic15", window(summary.hic15)},
          {"hic36", window(summary.hic36)},
          {"severity_index", summary.severity_index},
          {"three_ms_clip_g", summary.three_ms_clip},
          {"three_ms_clip_single_g", summary.three_ms_clip_single}};
}

} // namespace cvs
