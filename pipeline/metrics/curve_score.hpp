// Every metric of one simulated curve against a measured one, on their common 10 kHz base:
// ISO/TS 18571 ratings, peak and time-of-peak errors, Sprague & Geers, NRMSE.
#pragma once

#include "pipeline/metrics/curve_metrics.hpp"
#include "pipeline/metrics/iso18571.hpp"
#include "pipeline/measured/measured_channel.hpp"
#include "pipeline/signal/signal.hpp"

#include <nlohmann/json.hpp>

namespace cvs {

struct CurveScore {
  Iso18571Rating iso18571{};
  double peak_error = 0.0;          // relative, of the largest |value|
  double time_of_peak_error = 0.0;  // s, CAE minus test
  SpragueGeersErrors sprague_geers{};
  double normalized_rms_error = 0.0;
  double start = 0.0, end = 0.0;    // s, the shared time range scored
  std::size_t samples = 0;
  double phase_shift = 0.0;         // s, iso18571.phase_shift_samples times the scored sampling interval
};

// Resamples both curves to `interval` over their shared time range, then scores. Throws
// std::invalid_argument when they do not overlap.
CurveScore score_curves(const Signal& test, const Signal& cae, double interval = 1e-4);

nlohmann::json to_json(const CurveScore& score);

// A measured channel as a signal (its explicit or implicit time), missing samples dropped.
Signal signal_of(const MeasuredChannel& channel);

} // namespace cvs
