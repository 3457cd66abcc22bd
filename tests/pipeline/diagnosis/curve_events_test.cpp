#include "pipeline/diagnosis/curve_events.hpp"

#include "tests/pipeline/signal_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace cvs {
namespace {

using namespace signal_test;

// Straight lines through (time, value) corners, sampled at 10 kHz; a sample at a corner takes
// the corner's value exactly.
Signal polyline(const std::vector<std::pair<double, double>>& corners) {
  return sampled(corners.back().first, [&](double t) {
    for (const auto& [corner_time, corner_value] : corners)
      if (std::abs(t - corner_time) < 1e-9) return corner_value;
    for (std::size_t i = 1; i < corners.size(); ++i)
      if (t < corners[i].first) {
        const auto [t0, v0] = corners[i - 1];
        const auto [t1, v1] = corners[i];
        return v0 + (v1 - v0) * (t - t0) / (t1 - t0);
      }
    return corners.back().second;
  });
}

const CurveEvent* find(const std::vector<CurveEvent>& events, const std::string& kind) {
  for (const CurveEvent& event : events)
    if (event.kind == kind) return &event;
  return nullptr;
}

int count_peaks(const std::vector<CurveEvent>& events) {
  int peaks = 0;
  for (const CurveEvent& event : events) peaks += event.kind.rfind("peak_", 0) == 0;
  return peaks;
}

// x = e^{−σt} sin(ωd·t), f = 20 Hz, ζ = 0.05: σ = ζωn, ωd = ωn√(1 − ζ²). The extremes of x (and
// peaks of |x|) are at tan(ωd·t) = ωd/σ: t_k = (atan(ωd/σ) + kπ)/ωd, each e^{−σπ/ωd} = 0.8545 of
// the one before. Their prominence is their height (|x| falls to 0 between them), so those at least
// 10 % of the first are k ≤ ln 10·ωd/(σπ) = 14.6: fifteen peaks.
constexpr double zeta = 0.05, natural = 2.0 * std::numbers::pi * 20.0;
const double decay = zeta * natural, damped = natural * std::sqrt(1.0 - zeta * zeta);
double damped_sine(double t) { return t < 0.0 ? 0.0 : std::exp(-decay * t) * std::sin(damped * t); }
double extreme_time(int k) { return (std::atan(damped / decay) + k * std::numbers::pi) / damped; }

TEST(CurveEvents, FindsTheDampedSinePeaksAtTheirAnalyticTimes) {
  const auto events = curve_events(sampled(0.6, damped_sine));
  ASSERT_EQ(count_peaks(events), 15);
  for (int k = 0; k < 15; ++k) {
    const CurveEvent* peak = find(events, "peak_" + std::to_string(k + 1));
    ASSERT_NE(peak, nullptr) << k;
    EXPECT_NEAR(peak->time, extreme_time(k), interval) << k;
    // The signed value: positive, then negative, alternately.
    EXPECT_NEAR(peak->value, damped_sine(extreme_time(k)), 1e-4) << k;
  }
}

// The global maximum is the first extreme, the minimum the second (values to within the curvature
// over half a sample, ω²·(T/2)²/2 ≈ 2e-5).
TEST(CurveEvents, GlobalMaximumAndMinimumOfADampedSineAreItsFirstTwoExtremes) {
  const auto events = curve_events(sampled(0.6, damped_sine));
  const CurveEvent* maximum = find(events, "maximum");
  const CurveEvent* minimum = find(events, "minimum");
  ASSERT_NE(maximum, nullptr);
  ASSERT_NE(minimum, nullptr);
  EXPECT_NEAR(maximum->time, extreme_time(0), interval);
  EXPECT_NEAR(minimum->time, extreme_time(1), interval);
  EXPECT_NEAR(maximum->value, damped_sine(extreme_time(0)), 3e-5);
  EXPECT_NEAR(minimum->value, damped_sine(extreme_time(1)), 3e-5);
}

// A ramp from 0 at 10 ms to 2 at 31 ms, then back to 0: 5 % of 2 is passed at 10 ms + 0.05·21 ms
// = 11.05 ms, so the first sample beyond it is at 11.1 ms, value 2·1.1/21.
TEST(CurveEvents, OnsetIsTheFirstSampleBeyondFivePercentOfTheLargestDeparture) {
  const auto events = curve_events(polyline({{0.0, 0.0}, {0.01, 0.0}, {0.031, 2.0}, {0.05, 0.0}}));
  const CurveEvent* onset = find(events, "onset");
  ASSERT_NE(onset, nullptr);
  EXPECT_NEAR(onset->time, 0.0111, 1e-9);
  EXPECT_NEAR(onset->value, 2.0 * 1.1 / 21.0, 1e-9);
  // The same measured from a non-zero start value.
  const auto offset_events = curve_events(polyline({{0.0, -1.0}, {0.01, -1.0}, {0.031, 1.0}, {0.05, -1.0}}));
  ASSERT_NE(find(offset_events, "onset"), nullptr);
  EXPECT_NEAR(find(offset_events, "onset")->time, 0.0111, 1e-9);
  // A constant curve has no onset and no peaks.
  const auto flat = curve_events(polyline({{0.0, 3.0}, {0.05, 3.0}}));
  EXPECT_EQ(find(flat, "onset"), nullptr);
  EXPECT_EQ(count_peaks(flat), 0);
}

// A shoulder 0.97 high after a dip to 0.95 on the flank of a peak of 1 stands only 0.02 above its
// higher base: not a peak though it is 97 % of the maximum. With a dip to 0.8 it stands 0.17: a peak.
TEST(CurveEvents, AShoulderBelowTenPercentProminenceIsNotAPeakWhateverItsHeight) {
  const auto shallow = curve_events(polyline({{0.0, 0.0}, {0.01, 1.0}, {0.02, 0.95}, {0.03, 0.97}, {0.05, 0.0}}));
  ASSERT_EQ(count_peaks(shallow), 1);
  EXPECT_NEAR(find(shallow, "peak_1")->time, 0.01, 1e-9);
  const auto deep = curve_events(polyline({{0.0, 0.0}, {0.01, 1.0}, {0.02, 0.8}, {0.03, 0.97}, {0.05, 0.0}}));
  ASSERT_EQ(count_peaks(deep), 2);
  EXPECT_NEAR(find(deep, "peak_1")->time, 0.01, 1e-9);
  EXPECT_NEAR(find(deep, "peak_2")->time, 0.03, 1e-9);
  EXPECT_NEAR(find(deep, "peak_2")->value, 0.97, 1e-9);
}

// Peaks are of |value|: a negative pulse is a peak with a negative value; a flat top is a peak at
// the middle of the flat run.
TEST(CurveEvents, NegativePulsesAndFlatTopsArePeaks) {
  const auto events = curve_events(polyline({{0.0, 0.0}, {0.01, -2.0}, {0.02, 0.0}, {0.03, 1.0}, {0.04, 1.0}, {0.05, 0.0}}));
  ASSERT_EQ(count_peaks(events), 2);
  EXPECT_NEAR(find(events, "peak_1")->time, 0.01, 1e-9);
  EXPECT_NEAR(find(events, "peak_1")->value, -2.0, 1e-9);
  EXPECT_NEAR(find(events, "peak_2")->time, 0.035, 1e-9);
}

// The simulated curve is the measured one delayed by 3 ms: every event pairs, 3 ms late, same value.
TEST(CurveEvents, MatchEventsOfADelayedCopyGivesTheDelayForEveryEvent) {
  const double delay = 0.003;
  const Signal measured = sampled(0.6, damped_sine);
  const Signal simulated = sampled(0.6, [&](double t) { return damped_sine(t - delay); });
  const auto timings = match_events(measured, simulated);
  const auto measured_events = curve_events(measured);
  // The delayed copy loses the tail past 0.6 s, not any of its 15 peaks.
  ASSERT_EQ(timings.size(), measured_events.size());
  for (std::size_t i = 0; i < timings.size(); ++i) {
    EXPECT_EQ(timings[i].kind, measured_events[i].kind);
    EXPECT_NEAR(timings[i].time_error, delay, 1e-9) << timings[i].kind;
    EXPECT_NEAR(timings[i].simulated_time - timings[i].measured_time, timings[i].time_error, 1e-15);
    EXPECT_NEAR(timings[i].simulated_value, timings[i].measured_value, 1e-9) << timings[i].kind;
  }
}

// Events found in one curve only are left out: a single pulse against a double one pairs peak_1 only.
TEST(CurveEvents, MatchEventsPairsOnlyKindsPresentInBoth) {
  const Signal single = polyline({{0.0, 0.0}, {0.01, 1.0}, {0.02, 0.0}, {0.04, 0.0}});
  const Signal twin = polyline({{0.0, 0.0}, {0.012, 1.0}, {0.02, 0.0}, {0.03, 0.5}, {0.04, 0.0}});
  const auto timings = match_events(single, twin);
  int peaks = 0;
  for (const EventTiming& timing : timings) {
    EXPECT_NE(timing.kind, "peak_2");
    if (timing.kind == "peak_1") {
      ++peaks;
      EXPECT_NEAR(timing.time_error, 0.002, 1e-9);
    }
  }
  EXPECT_EQ(peaks, 1);
}

TEST(CurveEvents, RejectsAnEmptyOrMalformedCurve) {
  EXPECT_THROW(curve_events(Signal{}), std::invalid_argument);
  EXPECT_THROW(curve_events(Signal{{0.0, 1e-4}, {1.0}}), std::invalid_argument);
  EXPECT_THROW(curve_events(Signal{{0.0, 0.0}, {1.0, 2.0}}), std::invalid_argument);
  EXPECT_THROW(match_events(Signal{{0.0}, {1.0}}, Signal{}), std::invalid_argument);
}

} // namespace
} // namespace cvs
