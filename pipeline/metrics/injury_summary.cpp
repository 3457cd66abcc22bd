#include "pipeline/metrics/injury_summary.hpp"

#include <cmath>
#include <stdexcept>

namespace cvs {


InjurySummary injury_summary(const Signal& resultant_g, double interval) {
  if (resultant_g.time.size() < 2) throw std::invalid_argument("an injury criterion needs at least two samples");
  const Signal uniform = resultant_g.time.size() >= 3 && uniform_interval(resultant_g.time, 1e-5)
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
