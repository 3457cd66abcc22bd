// Injury criteria against closed forms (half-sine, rectangle, trapezoid) and, for the HIC, against an
// independent brute-force search over every pair of samples (FMVSS 208, Gadd 1966).
#include "pipeline/metrics/injury_criteria.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

namespace cvs {
namespace {

using std::numbers::pi;

// Samples of `shape` at t_k = start + k * interval, k = 0 .. count - 1.
template <class Shape>
std::vector<double> sampled(Shape shape, double start, double interval, std::size_t count) {
  std::vector<double> samples(count);
  for (std::size_t k = 0; k < count; ++k) samples[k] = shape(start + static_cast<double>(k) * interval);
  return samples;
}

// a(t) = A sin(pi t / T) on [0, T], 0 elsewhere.
auto half_sine_acceleration(double amplitude, double duration) {
  return [=](double t) { return t <= 0.0 || t >= duration ? 0.0 : amplitude * std::sin(pi * t / duration); };
}

// Brute-force HIC written independently of the library: every pair i < j with j - i <= w, the
// integral by a cumulative trapezoid, the value T * m^2.5 with m the window mean; strict > in (i, j)
// order, so the earliest window wins a tie.
struct BruteForceHic {
  double value = 0.0;
  std::size_t i = 0, j = 0;
};

BruteForceHic brute_force_hic(const std::vector<double>& acceleration, double interval, double window) {
  const std::size_t n = acceleration.size();
  const auto widest = static_cast<std::size_t>(std::floor(window / interval * (1.0 + 1e-9)));
  std::vector<double> integral(n, 0.0);
  for (std::size_t k = 1; k < n; ++k)
    integral[k] = integral[k - 1] + 0.5 * interval * (std::max(acceleration[k - 1], 0.0) + std::max(acceleration[k], 0.0));
  BruteForceHic best;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n && j - i <= widest; ++j) {
      const double duration = static_cast<double>(j - i) * interval;
      const double mean = (integral[j] - integral[i]) / duration;
      const double value = duration * mean * mean * std::sqrt(mean);
      if (value > best.value) best = {value, i, j};
    }
  return best;
}

// The closed-form HIC of a half-sine: the optimal window is symmetric about the peak, of half-width
// h = x T / pi, and HIC(x) = (2 T / pi) A^2.5 sin^2.5(x) / x^1.5 for x in (0, min(pi/2, pi W / (2T))].
double half_sine_window_hic(double amplitude, double duration, double x) {
  return 2.0 * duration / pi * std::pow(amplitude, 2.5) * std::pow(std::sin(x), 2.5) / std::pow(x, 1.5);
}

// Fine 1-D maximisation of half_sine_window_hic: a grid of 20001 points, then golden sections.
double half_sine_best_x(double amplitude, double duration, double window) {
  const double x_max = std::min(pi / 2.0, pi * window / (2.0 * duration));
  double best_x = x_max, best = half_sine_window_hic(amplitude, duration, x_max);
  const int points = 20000;
  for (int k = 1; k < points; ++k) {
    const double x = x_max * k / points;
    if (const double value = half_sine_window_hic(amplitude, duration, x); value > best) best = value, best_x = x;
  }
  double low = std::max(best_x - x_max / points, 1e-12), high = std::min(best_x + x_max / points, x_max);
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double left = high - ratio * (high - low), right = low + ratio * (high - low);
    if (half_sine_window_hic(amplitude, duration, left) < half_sine_window_hic(amplitude, duration, right))
      low = left;
    else
      high = right;
  }
  return 0.5 * (low + high);
}

// HIC of the sampled window [i dt, j dt] of a half-sine starting on sample 0, from the closed-form
// integral (A T / pi)(cos(pi t1 / T) - cos(pi t2 / T)) plus the trapezoid's Euler-Maclaurin error
// dt^2/12 (a'(t2) - a'(t1)); the next term, of order (pi dt / T)^4 / 720, is below 1e-14.
double half_sine_grid_window_hic(double amplitude, double duration, double interval, long i, long j) {
  const double t1 = static_cast<double>(i) * interval, t2 = static_cast<double>(j) * interval;
  const double exact = amplitude * duration / pi * (std::cos(pi * t1 / duration) - std::cos(pi * t2 / duration));
  const double slope = amplitude * pi / duration;
  const double trapezoid = exact + interval * interval / 12.0 * slope *
                                       (std::cos(pi * t2 / duration) - std::cos(pi * t1 / duration));
  return std::pow(trapezoid, 2.5) / std::pow(t2 - t1, 1.5);
}

TEST(HeadInjuryCriterion, HalfSineMatchesTheClosedFormOfItsSymmetricWindow) {
  const double amplitude = 100.0, duration = 0.010, interval = 1e-5, lead = 0.005;
  // 5 ms of zeros, the 10 ms half-sine (samples 500 .. 1500), 5 ms of zeros, from t = -5 ms.
  const std::vector<double> a = sampled(half_sine_acceleration(amplitude, duration), -lead, interval, 2001);
  for (const double window : {0.002, 0.004, 0.006, 0.015, 0.036}) {
    const double x = half_sine_best_x(amplitude, duration, window);
    const double continuous = half_sine_window_hic(amplitude, duration, x);
    const double half_width = x * duration / pi;
    const HeadInjuryCriterion hic = head_injury_criterion(a, interval, -lead, window);
    // Against the continuous optimum: the trapezoid loses 2.5 (pi dt / T)^2 / 12 = 2.1e-6 on every
    // window symmetric about the peak, and window ends on the sample grid (up to dt/2 off the optimum)
    // up to (d^2 ln HIC / dx^2 = -1.97) * (pi dt / 2T)^2 / 2 = 2.4e-6 more.
    EXPECT_NEAR(hic.value / continuous, 1.0, 5e-6) << "W = " << window;
    EXPECT_LE(hic.value, continuous) << "W = " << window;
    // Against the closed form restricted to the grid: the best window ends within 3 samples of the
    // continuous ones, to 1e-12, and the window returned is that one.
    const long widest = std::lround(window / interval), centre = std::lround(duration / 2.0 / interval);
    const long i0 = centre - std::lround(half_width / interval), j0 = centre + std::lround(half_width / interval);
    double expected = 0.0;
    long best_i = 0, best_j = 0;
    for (long i = i0 - 3; i <= i0 + 3; ++i)
      for (long j = j0 - 3; j <= j0 + 3; ++j)
        if (j - i <= widest)
          if (const double value = half_sine_grid_window_hic(amplitude, duration, interval, i, j); value > expected)
            expected = value, best_i = i, best_j = j;
    EXPECT_NEAR(hic.value / expected, 1.0, 1e-12) << "W = " << window;
    EXPECT_NEAR(hic.t1, static_cast<double>(best_i) * interval, 1e-12) << "W = " << window;
    EXPECT_NEAR(hic.t2, static_cast<double>(best_j) * interval, 1e-12) << "W = " << window;
    EXPECT_LE(hic.t2 - hic.t1, window * (1.0 + 1e-9));
  }
}

TEST(HeadInjuryCriterion, HalfSineRatioForWindowsOfAtLeastThePulseDuration) {
  // Unconstrained optimum: d/dx ln(sin^2.5 x / x^1.5) = 0, i.e. tan x = 5x/3 (Chou & Nyquist,
  // SAE 740082: the window mean is 5/3 of a(t1) = a(t2)); HIC / (A^2.5 T) = (2/pi) sin^2.5 x / x^1.5.
  double x = 1.0;
  for (int iteration = 0; iteration < 50; ++iteration)
    x -= (std::tan(x) - 5.0 * x / 3.0) / (1.0 / (std::cos(x) * std::cos(x)) - 5.0 / 3.0);
  const double ratio = 2.0 / pi * std::pow(std::sin(x), 2.5) / std::pow(x, 1.5);
  EXPECT_NEAR(ratio, 0.41464565, 1e-8);
  EXPECT_NEAR(2.0 * x / pi, 0.67022966, 1e-8);  // the optimal window, as a fraction of T
  EXPECT_NEAR(half_sine_best_x(1.0, 1.0, 1.0), x, 1e-7);  // a flat maximum: x to about sqrt(eps)

  const double amplitude = 60.0, duration = 0.012, interval = 1e-5;
  const std::vector<double> a = sampled(half_sine_acceleration(amplitude, duration), 0.0, interval, 1201);
  const double sampled_ratio = ratio * (1.0 - 2.5 * std::pow(pi * interval / duration, 2) / 12.0);  // trapezoid
  for (const double window : {duration, 0.015, 0.036}) {
    const HeadInjuryCriterion hic = head_injury_criterion(a, interval, 0.0, window);
    // Within the grid loss, at most (pi dt / 2T)^2 = 1.7e-6 here (previous test).
    EXPECT_NEAR(hic.value / (std::pow(amplitude, 2.5) * duration), sampled_ratio, 2e-6 * ratio) << "W = " << window;
    EXPECT_NEAR((hic.t2 - hic.t1) / duration, 2.0 * x / pi, 2e-3) << "W = " << window;
  }
}

TEST(HeadInjuryCriterion, RectangularPulseIsAmplitudeToThe2Point5TimesTheShorterOfPulseAndWindow) {
  // 80 g over a 20 ms plateau (samples 100 .. 300 at 10 kHz), 0 elsewhere: the sampled edges are
  // one-interval ramps, and widening the window onto a ramp lowers the value (by about dt / 4T).
  const double amplitude = 80.0, interval = 1e-4, plateau = 0.020;
  std::vector<double> a(400, 0.0);
  for (std::size_t k = 100; k <= 300; ++k) a[k] = amplitude;
  for (const double window : {0.015, 0.036}) {
    const double width = std::min(plateau, window);
    const HeadInjuryCriterion hic = head_injury_criterion(a, interval, 0.0, window);
    EXPECT_NEAR(hic.value / (std::pow(amplitude, 2.5) * width), 1.0, 1e-12) << "W = " << window;
    EXPECT_NEAR(hic.t2 - hic.t1, width, 1e-12) << "W = " << window;
    EXPECT_GE(hic.t1, 100 * interval - 1e-12);
    EXPECT_LE(hic.t2, 300 * interval + 1e-12);
  }
  const HeadInjuryCriterion full = head_injury_criterion(a, interval, 0.0, 0.036);
  EXPECT_NEAR(full.t1, 0.010, 1e-12);
  EXPECT_NEAR(full.t2, 0.030, 1e-12);
}

// Sums of random half-sines plus uniform noise (which goes negative, exercising the clip at 0 g).
std::vector<double> random_pulse(std::mt19937_64& random, std::size_t count, double interval) {
  std::uniform_int_distribution<int> pulses(1, 4);
  std::uniform_real_distribution<double> amplitude(5.0, 150.0), duration(0.001, 0.030), unit(0.0, 1.0),
      noise(-2.0, 2.0);
  const double length = static_cast<double>(count) * interval;
  std::vector<double> a(count, 0.0);
  for (int p = pulses(random); p > 0; --p) {
    const double peak = amplitude(random), width = duration(random);
    const double begin = unit(random) * length - 0.5 * width;
    for (std::size_t k = 0; k < count; ++k) a[k] += half_sine_acceleration(peak, width)(static_cast<double>(k) * interval - begin);
  }
  for (double& sample : a) sample += noise(random);
  return a;
}

TEST(HeadInjuryCriterion, EqualsBruteForceOnTwoHundredRandomPulses) {
  std::mt19937_64 random(20240611);
  std::uniform_int_distribution<std::size_t> count(2, 1200);
  std::uniform_real_distribution<double> start(-0.05, 0.05);
  const double intervals[] = {1e-4, 5e-5, 1.0 / 12800.0, 2e-4};
  for (int pulse = 0; pulse < 200; ++pulse) {
    const double interval = intervals[pulse % 4];
    const std::vector<double> a = random_pulse(random, count(random), interval);
    const double t0 = start(random);
    for (const double window : {0.015, 0.036}) {
      const BruteForceHic expected = brute_force_hic(a, interval, window);
      const HeadInjuryCriterion hic = head_injury_criterion(a, interval, t0, window);
      const HeadInjuryCriterion exhaustive = head_injury_criterion_exhaustive(a, interval, t0, window);
      ASSERT_NEAR(hic.value, expected.value, 1e-12 * expected.value)
          << "pulse " << pulse << ", " << a.size() << " samples, W = " << window;
      EXPECT_EQ(hic.t1, t0 + static_cast<double>(expected.i) * interval) << "pulse " << pulse << ", W = " << window;
      EXPECT_EQ(hic.t2, t0 + static_cast<double>(expected.j) * interval) << "pulse " << pulse << ", W = " << window;
      EXPECT_EQ(hic.value, exhaustive.value) << "pulse " << pulse << ", W = " << window;
      EXPECT_EQ(hic.t1, exhaustive.t1);
      EXPECT_EQ(hic.t2, exhaustive.t2);
    }
  }
}

TEST(HeadInjuryCriterion, Hic15AndHic36AreFifteenAndThirtySixMillisecondWindows) {
  std::mt19937_64 random(7);
  const std::vector<double> a = random_pulse(random, 3000, 1e-4);
  const HeadInjuryCriterion h15 = hic15(a, 1e-4, 0.01), h36 = hic36(a, 1e-4, 0.01);
  const HeadInjuryCriterion w15 = head_injury_criterion(a, 1e-4, 0.01, 0.015);
  const HeadInjuryCriterion w36 = head_injury_criterion(a, 1e-4, 0.01, 0.036);
  EXPECT_EQ(h15.value, w15.value);
  EXPECT_EQ(h15.t1, w15.t1);
  EXPECT_EQ(h36.value, w36.value);
  EXPECT_EQ(h36.t2, w36.t2);
  EXPECT_LE(h15.value, h36.value);
  EXPECT_LE(h15.t2 - h15.t1, 0.015 + 1e-12);
}

TEST(HeadInjuryCriterion, NegativeSamplesAreClippedAtZero) {
  std::mt19937_64 random(11);
  std::vector<double> a = random_pulse(random, 800, 1e-4);
  for (std::size_t k = 0; k < a.size(); k += 7) a[k] -= 50.0;  // deep negative spikes
  std::vector<double> clipped = a;
  for (double& sample : clipped) sample = std::max(sample, 0.0);
  const HeadInjuryCriterion raw = hic36(a, 1e-4), positive = hic36(clipped, 1e-4);
  EXPECT_EQ(raw.value, positive.value);
  EXPECT_EQ(raw.t1, positive.t1);
  EXPECT_EQ(raw.t2, positive.t2);

  const HeadInjuryCriterion negative = hic15(std::vector<double>(100, -30.0), 1e-4, 0.2);
  EXPECT_EQ(negative.value, 0.0);
  EXPECT_EQ(negative.t1, 0.2);
  EXPECT_EQ(negative.t2, 0.2);
}

TEST(HeadInjuryCriterion, ShortChannelsAndBadArguments) {
  EXPECT_EQ(hic36({}, 1e-4).value, 0.0);
  EXPECT_EQ(hic36({50.0}, 1e-4).value, 0.0);
  // Two samples of 50 g: one window of 0.1 ms at a mean of 50 g.
  EXPECT_NEAR(hic36({50.0, 50.0}, 1e-4).value, 1e-4 * std::pow(50.0, 2.5), 1e-9);
  // A window of exactly one interval is admissible; 36 ms at 10 kHz is 360 intervals, not 359.
  EXPECT_GT(head_injury_criterion({50.0, 50.0}, 1e-4, 0.0, 1e-4).value, 0.0);
  // 16 g at 2^-13 s: every trapezoid step is 2^-9 exactly, so all full windows tie exactly and the
  // earliest one is returned; 36 ms is 294.9 intervals, so 294.
  const double binary_interval = 1.0 / 8192.0;
  const HeadInjuryCriterion flat36 = hic36(std::vector<double>(1000, 16.0), binary_interval, 0.5);
  EXPECT_EQ(flat36.t1, 0.5);
  EXPECT_EQ(flat36.t2, 0.5 + 294 * binary_interval);
  EXPECT_NEAR(flat36.value, std::pow(16.0, 2.5) * 294 * binary_interval, 1e-12 * flat36.value);

  EXPECT_THROW(hic36({1.0, 2.0}, 0.0), std::invalid_argument);
  EXPECT_THROW(hic36({1.0, 2.0}, -1e-4), std::invalid_argument);
  EXPECT_THROW(head_injury_criterion({1.0, 2.0}, 1e-4, 0.0, 5e-5), std::invalid_argument);
  EXPECT_THROW(hic36({1.0, std::nan("")}, 1e-4), std::invalid_argument);
}

TEST(SeverityIndex, HalfSineMatchesGammaFunctionClosedForm) {
  // ∫_0^T (A sin(pi t / T))^2.5 dt = A^2.5 T Γ(1.75) / (√pi Γ(2.25)).
  const double amplitude = 100.0, duration = 0.010, interval = 1e-5;
  const double expected = std::pow(amplitude, 2.5) * duration * std::tgamma(1.75) / (std::sqrt(pi) * std::tgamma(2.25));
  const std::vector<double> a = sampled(half_sine_acceleration(amplitude, duration), -0.002, interval, 1401);
  EXPECT_NEAR(severity_index(a, interval) / expected, 1.0, 1e-7);
  // Negative samples count as 0 g.
  std::vector<double> negative = a;
  for (double& sample : negative) sample = -sample;
  EXPECT_EQ(severity_index(negative, interval), 0.0);
  EXPECT_EQ(severity_index({42.0}, interval), 0.0);
  EXPECT_THROW(severity_index(a, 0.0), std::invalid_argument);
}

// A trapezoid: 0 until `begin`, linear to A over `rise`, flat for `flat`, linear to 0 over `fall`.
auto trapezoid(double amplitude, double begin, double rise, double flat, double fall) {
  return [=](double t) {
    if (t <= begin || t >= begin + rise + flat + fall) return 0.0;
    if (t < begin + rise) return amplitude * (t - begin) / rise;
    if (t <= begin + rise + flat) return amplitude;
    return amplitude * (begin + rise + flat + fall - t) / fall;
  };
}

TEST(ThreeMillisecondClip, WindowLengthInSamples) {
  EXPECT_EQ(three_ms_clip_window_samples(1e-4), 31u);         // 30 intervals span 3 ms
  EXPECT_EQ(three_ms_clip_window_samples(5e-5), 61u);
  EXPECT_EQ(three_ms_clip_window_samples(1.0 / 12800.0), 40u); // 38.4 intervals, rounded up to 39
  EXPECT_EQ(three_ms_clip_window_samples(1e-3, 0.003), 4u);
  EXPECT_THROW(three_ms_clip_window_samples(1e-4, 0.0), std::invalid_argument);
}

TEST(ThreeMillisecondClip, TrapezoidMatchesTheLevelWhereItsWidthIsThreeMilliseconds) {
  // Width at level L: flat + (rise + fall)(1 - L/A) = 3 ms. Corners on samples at 10 kHz.
  const double amplitude = 100.0, interval = 1e-4;
  struct Case { double rise, flat, fall, expected; };
  const Case cases[] = {
      {0.002, 0.001, 0.002, 50.0},   // symmetric: (3 - 1) / 4 = 1/2 below the top
      {0.001, 0.001, 0.003, 50.0},   // asymmetric: the window ends sit at 50 g on both ramps
      {0.002, 0.002, 0.002, 75.0},   // 2 ms flat: (3 - 2) / 4 below the top
      {0.001, 0.004, 0.001, 100.0},  // flat longer than 3 ms: the plateau itself
  };
  for (const Case& c : cases) {
    const std::vector<double> a = sampled(trapezoid(amplitude, 0.005, c.rise, c.flat, c.fall), 0.0, interval, 200);
    EXPECT_NEAR(three_ms_clip(a, interval), c.expected, 1e-9 * amplitude) << c.rise << " " << c.flat << " " << c.fall;
    EXPECT_NEAR(three_ms_clip_single(a, interval), c.expected, 1e-9 * amplitude) << c.rise << " " << c.flat;
  }
}

TEST(ThreeMillisecondClip, HalfSineMatchesAmplitudeTimesCosine) {
  // Width of A sin(pi t / T) at level L is T - (2T/pi) asin(L/A); = D at L = A cos(pi D / (2T)).
  const double amplitude = 100.0, duration = 0.010, interval = 5e-5, clip = 0.003;
  const double expected = amplitude * std::cos(pi * clip / (2.0 * duration));
  const std::vector<double> a = sampled(half_sine_acceleration(amplitude, duration), 0.0, interval, 201);
  // Single peak: the window of 61 samples centred on the peak has its ends exactly at T/2 +- 1.5 ms.
  EXPECT_NEAR(three_ms_clip_single(a, interval), expected, 1e-12 * amplitude);
  // Cumulative: the chords of a concave arc lie under it, so the interpolant's time above L is at most
  // the sine's, and at least the 3 ms between those two samples: exact as well.
  EXPECT_NEAR(three_ms_clip(a, interval), expected, 1e-9 * amplitude);
  EXPECT_NEAR(three_ms_clip(a, interval, 0.001), amplitude * std::cos(pi * 0.001 / (2.0 * duration)), 1e-9 * amplitude);
  // Off the grid (T/2 not on a sample), the cumulative form is within the chord error A (pi dt/T)^2 / 8.
  const std::vector<double> shifted = sampled(half_sine_acceleration(amplitude, duration), -0.3 * interval, interval, 202);
  EXPECT_NEAR(three_ms_clip(shifted, interval), expected, amplitude * std::pow(pi * interval / duration, 2) / 8.0);
  EXPECT_LE(three_ms_clip(shifted, interval), expected + 1e-9);
}

// 20 g everywhere except plateaus of `levels[p]` over samples [first[p], first[p] + samples[p]).
std::vector<double> plateaus(std::size_t count, const std::vector<std::size_t>& first,
                             const std::vector<std::size_t>& samples, const std::vector<double>& levels) {
  std::vector<double> a(count, 20.0);
  for (std::size_t p = 0; p < first.size(); ++p)
    for (std::size_t k = first[p]; k < first[p] + samples[p]; ++k) a[k] = levels[p];
  return a;
}

TEST(ThreeMillisecondClip, TwoSeparateTwoMillisecondExcursionsSeparateTheForms) {
  const double interval = 1e-4;
  // Two plateaus spanning 2 ms each (21 samples), 10 ms apart: 4 ms in total above 80 g, but no
  // contiguous 3 ms above anything but the 20 g base.
  const std::vector<double> equal = plateaus(400, {100, 200}, {21, 21}, {80.0, 80.0});
  EXPECT_DOUBLE_EQ(three_ms_clip(equal, interval), 80.0);
  EXPECT_DOUBLE_EQ(three_ms_clip_single(equal, interval), 20.0);
  // Unequal: only 2 ms (plus edge fractions) above 60 g, 4 ms at 60 g: cumulative 60, single 20.
  const std::vector<double> unequal = plateaus(400, {100, 200}, {21, 21}, {80.0, 60.0});
  EXPECT_DOUBLE_EQ(three_ms_clip(unequal, interval), 60.0);
  EXPECT_DOUBLE_EQ(three_ms_clip_single(unequal, interval), 20.0);
}

TEST(ThreeMillisecondClip, OffByOneOfTheSampleWindow) {
  const double interval = 1e-4, base = 20.0, top = 80.0;
  // 31 samples span exactly 3 ms: held for 3 ms, by both forms.
  const std::vector<double> spanning = plateaus(300, {100}, {31}, {top});
  EXPECT_DOUBLE_EQ(three_ms_clip_single(spanning, interval), top);
  EXPECT_NEAR(three_ms_clip(spanning, interval), top, 1e-9);
  // 30 samples span 2.9 ms: not held by the single-peak form. The cumulative form adds the two
  // one-interval edge ramps of the interpolant: 2.9 ms + 2 dt (top - L)/(top - base) = 3 ms at the
  // midpoint level.
  const std::vector<double> short_by_one = plateaus(300, {100}, {30}, {top});
  EXPECT_DOUBLE_EQ(three_ms_clip_single(short_by_one, interval), base);
  EXPECT_NEAR(three_ms_clip(short_by_one, interval), 0.5 * (top + base), 1e-9);
  // The cumulative form is never below the single-peak one.
  std::mt19937_64 random(3);
  for (int pulse = 0; pulse < 50; ++pulse) {
    const std::vector<double> a = random_pulse(random, 600, interval);
    EXPECT_GE(three_ms_clip(a, interval), three_ms_clip_single(a, interval)) << "pulse " << pulse;
  }
}

TEST(ThreeMillisecondClip, ShortChannelsThrow) {
  EXPECT_THROW(three_ms_clip(std::vector<double>(30, 1.0), 1e-4), std::invalid_argument);
  EXPECT_THROW(three_ms_clip_single(std::vector<double>(30, 1.0), 1e-4), std::invalid_argument);
  EXPECT_NEAR(three_ms_clip(std::vector<double>(31, 7.0), 1e-4), 7.0, 1e-12);
  EXPECT_DOUBLE_EQ(three_ms_clip_single(std::vector<double>(31, -7.0), 1e-4), 0.0);
}

} // namespace
} // namespace cvs
