#include "pipeline/metrics/curve_score.hpp"
#include "pipeline/metrics/injury_summary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace cvs {
namespace {

// A half-sine pulse of height 80 over 20 ms starting at `start`, sampled every `interval`.
Signal half_sine_signal(double start, double interval, double end = 0.1) {
  Signal signal;
  for (double t = 0.0; t <= end + 1e-12; t += interval) {
    signal.time.push_back(t);
    const double phase = (t - start) / 0.02;
    signal.values.push_back(phase > 0.0 && phase < 1.0 ? 80.0 * std::sin(std::numbers::pi * phase) : 0.0);
  }
  return signal;
}

TEST(CurveScore, IdenticalCurvesOnDifferentSamplingScoreExcellent) {
  // The same pulse sampled at 20 kHz and at 5 kHz: the common 10 kHz base makes them agree.
  const CurveScore score = score_curves(half_sine_signal(0.03, 5e-5), half_sine_signal(0.03, 2e-4));
  EXPECT_GT(score.iso18571.overall, 0.99);
  EXPECT_EQ(score.iso18571.grade, "excellent");
  EXPECT_NEAR(score.peak_error, 0.0, 1e-3);
  EXPECT_EQ(score.samples, 1001u);
}

TEST(CurveScore, DelayedPulseShowsItsShiftAndTimingError) {
  const CurveScore score = score_curves(half_sine_signal(0.03, 1e-4), half_sine_signal(0.033, 1e-4));
  EXPECT_NEAR(score.time_of_peak_error, 0.003, 1e-4);
  EXPECT_EQ(std::abs(score.iso18571.phase_shift_samples), 30);
  EXPECT_NEAR(std::abs(score.phase_shift), 0.003, 1e-9) << "the shift in seconds";
  EXPECT_LT(score.iso18571.overall, 0.94);
  EXPECT_EQ(to_json(score)["iso18571"]["phase_shift_samples"].get<int>(), score.iso18571.phase_shift_samples);
}

TEST(InjurySummary, RectangularPulseHasTheClosedFormHicAndClip) {
  // 50 g for 10 ms: HIC = 50^2.5 * 0.010 for both windows, severity index the same, clip 50 g.
  Signal pulse;
  for (int k = 0; k <= 1000; ++k) {
    pulse.time.push_back(k * 1e-4);
    pulse.values.push_back(k >= 200 && k <= 300 ? 50.0 : 0.0);
  }
  const InjurySummary summary = injury_summary(pulse);
  const double expected = std::pow(50.0, 2.5) * 0.010;
  EXPECT_NEAR(summary.hic15.value, expected, 0.02 * expected);
  EXPECT_NEAR(summary.hic36.value, expected, 0.02 * expected);
  EXPECT_NEAR(summary.severity_index, expected, 0.02 * expected);
  EXPECT_NEAR(summary.three_ms_clip, 50.0, 1e-9);
}

} // namespace
} // namespace cvs
