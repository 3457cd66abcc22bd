#include "pipeline/metrics/curve_score.hpp"

#include <cmath>
#include <stdexcept>

namespace cvs {

CurveScore score_curves(const Signal& test, const Signal& cae, double interval) {
  const auto [test_base, cae_base] = on_common_base(test, cae, interval);
  if (test_base.values.size() < 2) throw std::invalid_argument("the two curves do not share a time range");
  CurveScore score;
  score.iso18571 = iso18571_rating(test_base.values, cae_base.values);
  score.peak_error = peak_value_error(test_base, cae_base);
  score.time_of_peak_error = time_of_peak_error(test_base, cae_base);
  score.sprague_geers = sprague_geers(test_base.values, cae_base.values);
  score.normalized_rms_error = normalized_rms_error(test_base.values, cae_base.values);
  score.start = test_base.time.front();
  score.end = test_base.time.back();
  score.samples = test_base.values.size();
  const double scored_interval = (score.end - score.start) / static_cast<double>(score.samples - 1);
  score.phase_shift = score.iso18571.phase_shift_samples * scored_interval;
  return score;
}

nlohmann::json to_json(const CurveScore& score) {
  return {{"iso18571",
           {{"corridor", score.iso18571.corridor},
            {"phase", score.iso18571.phase},
            {"magnitude", score.iso18571.magnitude},
            {"slope", score.iso18571.slope},
            {"overall", score.iso18571.overall},
            {"phase_shift_samples", score.iso18571.phase_shift_samples},
            {"grade", score.iso18571.grade}}},
          {"peak_error", score.peak_error},
          {"time_of_peak_error_s", score.time_of_peak_error},
          {"sprague_geers",
           {{"magnitude", score.sprague_geers.magnitude},
            {"phase", score.sprague_geers.phase},
            {"comprehensive", score.sprague_geers.comprehensive}}},
          {"normalized_rms_error", score.normalized_rms_error},
          {"start_s", score.start},
          {"end_s", score.end},
          {"samples", score.samples}};
}

Signal signal_of(const MeasuredChannel& channel) {
  Signal signal;
  const std::vector<double> times = sample_times(channel);
  for (std::size_t k = 0; k < channel.values.size() && k < times.size(); ++k) {
    if (!std::isfinite(channel.values[k])) continue;
    signal.time.push_back(times[k]);
    signal.values.push_back(channel.values[k]);
  }
  return signal;
}

} // namespace cvs
