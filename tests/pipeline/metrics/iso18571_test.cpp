#include "pipeline/metrics/iso18571.hpp"
#include "pipeline/signal/signal.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace cvs {
namespace {

// A smooth pulse with compact support: sin² over [begin, begin + width) samples, 0 elsewhere.
std::vector<double> sine_squared_pulse(std::size_t n, std::size_t begin, std::size_t width, double peak = 1.0) {
  std::vector<double> values(n, 0.0);
  for (std::size_t k = begin; k < begin + width && k < n; ++k) {
    const double s = std::sin(std::numbers::pi * static_cast<double>(k - begin) / static_cast<double>(width));
    values[k] = peak * s * s;
  }
  return values;
}

// A repeatable wiggly curve for the cross-checks (a few sines with a slow trend).
std::vector<double> wiggly_curve(std::size_t n, double phase) {
  std::vector<double> values(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double x = static_cast<double>(k) / static_cast<double>(n);
    values[k] = std::sin(7.0 * x + phase) + 0.4 * std::sin(23.0 * x + 2.0 * phase) + 0.3 * std::cos(61.0 * x) + x;
  }
  return values;
}

void expect_all_finite(const Iso18571Rating& r) {
  for (double v : {r.corridor, r.phase, r.magnitude, r.slope, r.overall}) {
    EXPECT_TRUE(std::isfinite(v));
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 1.0);
  }
}

TEST(Iso18571, IdenticalCurvesRateOneAndExcellent) {
  const std::vector<double> pulse = sine_squared_pulse(3001, 500, 1200, 350.0);
  const Iso18571Rating r = iso18571_rating(pulse, pulse);
  EXPECT_DOUBLE_EQ(r.corridor, 1.0);
  EXPECT_DOUBLE_EQ(r.phase, 1.0);
  EXPECT_DOUBLE_EQ(r.magnitude, 1.0);
  EXPECT_DOUBLE_EQ(r.slope, 1.0);
  EXPECT_DOUBLE_EQ(r.overall, 1.0);
  EXPECT_EQ(r.phase_shift_samples, 0);
  EXPECT_EQ(r.grade, "excellent");
}

// A pure time shift by 3 % of N: EP = (εp·N − 0.03·N)/(εp·N) = 1 − 0.03/0.2 = 0.85, the shift is
// found exactly, and the shifted curves coincide, so EM = ES = 1.
TEST(Iso18571, PureTimeShiftGivesPhaseRatingAndShift) {
  const std::size_t n = 3000, shift = 90; // 3 % of N
  const std::vector<double> test = sine_squared_pulse(n, 1000, 700);
  const std::vector<double> delayed = sine_squared_pulse(n, 1000 + shift, 700);
  const std::vector<double> early = sine_squared_pulse(n, 1000 - shift, 700);

  const Iso18571Rating lagging = iso18571_rating(test, delayed);
  EXPECT_EQ(lagging.phase_shift_samples, 90);
  EXPECT_NEAR(lagging.phase, 0.85, 0.01);
  EXPECT_NEAR(lagging.phase, 1.0 - 90.0 / 600.0, 1e-12);
  EXPECT_NEAR(lagging.magnitude, 1.0, 1e-12);
  EXPECT_NEAR(lagging.slope, 1.0, 1e-12);
  EXPECT_LT(lagging.corridor, 1.0);

  const Iso18571Rating leading = iso18571_rating(test, early);
  EXPECT_EQ(leading.phase_shift_samples, -90);
  EXPECT_NEAR(leading.phase, 0.85, 1e-12);
  EXPECT_NEAR(leading.magnitude, 1.0, 1e-12);
  EXPECT_NEAR(leading.slope, 1.0, 1e-12);
  // The unshifted curves are the same pair mirrored, so the corridor is the same.
  EXPECT_NEAR(leading.corridor, lagging.corridor, 1e-12);
}

// A shift beyond εp·N = 0.2·N cannot be found (the scan stops at 0.2·N) and is not rewarded.
TEST(Iso18571, ShiftBeyondTwentyPercentIsNotRewarded) {
  const std::size_t n = 2000;
  const std::vector<double> test = sine_squared_pulse(n, 200, 300);
  const std::vector<double> far = sine_squared_pulse(n, 200 + 700, 300);
  const Iso18571Rating r = iso18571_rating(test, far);
  EXPECT_LE(std::abs(r.phase_shift_samples), 400);
  expect_all_finite(r);
}

// Scaling by 1.1 of a two-level curve, by hand. T = 0.25 on 1000 samples, then 1.0 on 2000;
// C = 1.1·T. Corridor (max|T| = 1, δi = 0.05, δo = 0.5): |C − T| = 0.025 < δi on the low part
// (rating 1), 0.1 on the high part ((0.5 − 0.1)/(0.5 − 0.05))² = (0.4/0.45)² = 0.790123...;
// Z = (1000 + 2000·0.790123)/3000 = 0.860082. ρ = 1 at no shift, so EP = 1. DTW cannot improve on
// the diagonal (every CAE value's nearest test value is its own sample's, and a longer path adds
// positive costs), so eM = ‖0.1·T‖₁/‖T‖₁ = 0.1 and EM = (0.5 − 0.1)/0.5 = 0.8. The slopes scale
// too, eS = 0.1, ES = (2 − 0.1)/2 = 0.95. R = 0.4·0.860082 + 0.2 + 0.16 + 0.19 = 0.894033: good.
TEST(Iso18571, ScalingByTenPercentRatesAsComputedByHand) {
  std::vector<double> test(3000, 1.0);
  std::fill(test.begin(), test.begin() + 1000, 0.25);
  std::vector<double> cae = test;
  for (double& v : cae) v *= 1.1;
  const Iso18571Rating r = iso18571_rating(test, cae);
  const double high_part = std::pow(0.4 / 0.45, 2);
  const double corridor = (1000.0 + 2000.0 * high_part) / 3000.0;
  EXPECT_NEAR(r.corridor, corridor, 1e-12);
  EXPECT_NEAR(r.corridor, 0.860082, 1e-6);
  EXPECT_EQ(r.phase_shift_samples, 0);
  EXPECT_DOUBLE_EQ(r.phase, 1.0);
  EXPECT_NEAR(r.magnitude, 0.8, 1e-12);
  EXPECT_NEAR(r.slope, 0.95, 1e-12);
  EXPECT_NEAR(r.overall, 0.4 * corridor + 0.2 + 0.2 * 0.8 + 0.2 * 0.95, 1e-12);
  EXPECT_EQ(r.grade, "good");
}

// On a smooth pulse the warping can pair a scaled value with a nearby test value, so the DTW
// magnitude error is at most the unwarped 0.1 and EM at least 0.8.
TEST(Iso18571, ScalingASmoothPulseWarpsNoWorseThanTheDiagonal) {
  const std::vector<double> test = sine_squared_pulse(3001, 600, 1500);
  std::vector<double> cae = test;
  for (double& v : cae) v *= 1.1;
  const Iso18571Rating r = iso18571_rating(test, cae);
  EXPECT_EQ(r.phase_shift_samples, 0);
  EXPECT_GE(r.magnitude, 0.8 - 1e-12);
  EXPECT_NEAR(r.slope, 0.95, 1e-9);
}

// Zero and constant curves, where Pearson's ρ and the error norms are 0/0: equal → 1, else 0.
TEST(Iso18571, ZeroAndConstantCurvesNeverGiveNaN) {
  const std::size_t n = 1000;
  const std::vector<double> zero(n, 0.0), five(n, 5.0), six(n, 6.0);

  const Iso18571Rating both_zero = iso18571_rating(zero, zero);
  EXPECT_DOUBLE_EQ(both_zero.overall, 1.0);
  EXPECT_EQ(both_zero.grade, "excellent");

  // Test zero, CAE constant: corridor 0 (no equal sample), EP 1 (no shift beats ρ = 0),
  // EM 0 (zero test norm, non-zero difference), ES 1 (both slopes zero).
  const Iso18571Rating zero_test = iso18571_rating(zero, five);
  EXPECT_DOUBLE_EQ(zero_test.corridor, 0.0);
  EXPECT_DOUBLE_EQ(zero_test.phase, 1.0);
  EXPECT_DOUBLE_EQ(zero_test.magnitude, 0.0);
  EXPECT_DOUBLE_EQ(zero_test.slope, 1.0);
  EXPECT_DOUBLE_EQ(zero_test.overall, 0.4);
  EXPECT_EQ(zero_test.grade, "poor");

  const Iso18571Rating equal_constants = iso18571_rating(five, five);
  EXPECT_DOUBLE_EQ(equal_constants.overall, 1.0);

  // 5 against 6: |d| = 1 between δi = 0.25 and δo = 2.5, Z = ((2.5 − 1)/2.25)²; eM = 0.2, EM = 0.6.
  const Iso18571Rating constants = iso18571_rating(five, six);
  EXPECT_NEAR(constants.corridor, std::pow(1.5 / 2.25, 2), 1e-12);
  EXPECT_DOUBLE_EQ(constants.phase, 1.0);
  EXPECT_NEAR(constants.magnitude, 0.6, 1e-12);
  EXPECT_DOUBLE_EQ(constants.slope, 1.0);

  const std::vector<double> pulse = sine_squared_pulse(n, 200, 400);
  for (const Iso18571Rating& r : {iso18571_rating(pulse, zero), iso18571_rating(zero, pulse),
                                  iso18571_rating(pulse, five), iso18571_rating(five, pulse)})
    expect_all_finite(r);
  EXPECT_DOUBLE_EQ(iso18571_rating(pulse, zero).magnitude, 0.0);

  // One and two samples.
  expect_all_finite(iso18571_rating({1.0}, {1.0}));
  expect_all_finite(iso18571_rating({1.0}, {2.0}));
  expect_all_finite(iso18571_rating({1.0, 2.0}, {2.0, 1.0}));
}

// The phase scan against a plain per-shift Pearson scan (strictly greater, left first).
TEST(Iso18571, PhaseShiftMatchesADirectScan) {
  const auto pearson = [](const double* x, const double* y, std::size_t n) {
    double mx = 0, my = 0;
    for (std::size_t k = 0; k < n; ++k) mx += x[k], my += y[k];
    mx /= static_cast<double>(n), my /= static_cast<double>(n);
    double xx = 0, yy = 0, xy = 0;
    for (std::size_t k = 0; k < n; ++k) xx += (x[k] - mx) * (x[k] - mx), yy += (y[k] - my) * (y[k] - my), xy += (x[k] - mx) * (y[k] - my);
    return xy / std::sqrt(xx * yy);
  };
  for (double phase : {0.0, 0.3, -0.45, 1.1}) {
    const std::size_t n = 800;
    const std::vector<double> test = wiggly_curve(n, 0.0), cae = wiggly_curve(n, phase);
    double best = pearson(test.data(), cae.data(), n);
    int expected = 0;
    for (std::size_t m = 1; m <= n / 5; ++m) {
      const double left = pearson(test.data(), cae.data() + m, n - m);
      if (left > best) best = left, expected = static_cast<int>(m);
      const double right = pearson(test.data() + m, cae.data(), n - m);
      if (right > best) best = right, expected = -static_cast<int>(m);
    }
    EXPECT_EQ(iso18571_rating(test, cae).phase_shift_samples, expected) << "phase " << phase;
  }
}

// The banded DTW against a full n×n matrix with ∞ outside the band and the ISO back-tracker of the
// hardened reference (argmin over vertical, horizontal, diagonal, first wins).
TEST(Iso18571, MagnitudeMatchesAFullMatrixDynamicTimeWarping) {
  for (double phase : {0.2, 0.7, -0.3}) {
    const std::size_t n = 400;
    const std::vector<double> test = wiggly_curve(n, 0.0);
    std::vector<double> cae = wiggly_curve(n, phase);
    for (double& v : cae) v *= 1.15;
    const Iso18571Rating r = iso18571_rating(test, cae);
    const std::size_t test_start = r.phase_shift_samples < 0 ? static_cast<std::size_t>(-r.phase_shift_samples) : 0;
    const std::size_t cae_start = r.phase_shift_samples > 0 ? static_cast<std::size_t>(r.phase_shift_samples) : 0;
    const std::size_t length = n - test_start - cae_start;
    const double* x = cae.data() + cae_start; // rows: CAE
    const double* y = test.data() + test_start;
    const auto radius = std::min<std::size_t>(length, std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(0.1 * static_cast<double>(length)))));
    const double infinity = std::numeric_limits<double>::infinity();
    std::vector<std::vector<double>> accumulated(length, std::vector<double>(length, infinity));
    for (std::size_t i = 0; i < length; ++i)
      for (std::size_t j = 0; j < length; ++j) {
        if ((i > j ? i - j : j - i) >= radius) continue;
        const double cost = (x[i] - y[j]) * (x[i] - y[j]);
        if (i == 0 && j == 0) {
          accumulated[i][j] = cost;
          continue;
        }
        double best = infinity;
        if (i > 0) best = std::min(best, accumulated[i - 1][j]);
        if (j > 0) best = std::min(best, accumulated[i][j - 1]);
        if (i > 0 && j > 0) best = std::min(best, accumulated[i - 1][j - 1]);
        accumulated[i][j] = cost + best;
      }
    std::size_t i = length - 1, j = length - 1;
    double difference = std::abs(x[i] - y[j]), reference = std::abs(y[j]);
    while (i > 0 || j > 0) {
      double best = infinity;
      std::size_t next_i = i, next_j = j;
      if (i > 0 && accumulated[i - 1][j] < best) best = accumulated[i - 1][j], next_i = i - 1, next_j = j;
      if (j > 0 && accumulated[i][j - 1] < best) best = accumulated[i][j - 1], next_i = i, next_j = j - 1;
      if (i > 0 && j > 0 && accumulated[i - 1][j - 1] < best) next_i = i - 1, next_j = j - 1;
      i = next_i, j = next_j;
      difference += std::abs(x[i] - y[j]), reference += std::abs(y[j]);
    }
    const double error = difference / reference;
    const double expected = error > 0.5 ? 0.0 : (0.5 - error) / 0.5;
    EXPECT_NEAR(r.magnitude, expected, 1e-12) << "phase " << phase;
  }
}

TEST(Iso18571, Grades) {
  EXPECT_EQ(iso18571_grade(0.95), "excellent");
  EXPECT_EQ(iso18571_grade(0.94), "good");
  EXPECT_EQ(iso18571_grade(0.81), "good");
  EXPECT_EQ(iso18571_grade(0.80), "fair");
  EXPECT_EQ(iso18571_grade(0.59), "fair");
  EXPECT_EQ(iso18571_grade(0.58), "poor");
  EXPECT_EQ(iso18571_grade(0.0), "poor");
}

TEST(Iso18571, RejectsCurvesOfDifferentLengthsAndNonFiniteValues) {
  EXPECT_THROW(iso18571_rating({1.0, 2.0}, {1.0}), std::invalid_argument);
  EXPECT_THROW(iso18571_rating({}, {}), std::invalid_argument);
  EXPECT_THROW(iso18571_rating({1.0, std::nan("")}, {1.0, 2.0}), std::invalid_argument);
}

// End to end: a test curve at 20 kHz and a CAE curve at 5 kHz over different ranges, put on the
// shared range at 10 kHz and rated; the same underlying function rates excellent.
TEST(Iso18571, CurvesOnACommonBase) {
  const auto curve = [](double t) { return 40.0 * std::exp(-std::pow((t - 0.08) / 0.02, 2)); };
  Signal test, cae;
  for (int k = 0; k <= 6000; ++k) test.time.push_back(k * 5e-5), test.values.push_back(curve(k * 5e-5));
  for (int k = 0; k <= 1300; ++k) cae.time.push_back(-0.01 + k * 2e-4), cae.values.push_back(curve(-0.01 + k * 2e-4));
  const auto [test_base, cae_base] = on_common_base(test, cae);
  ASSERT_EQ(test_base.time.size(), 2501u); // 0 to 0.25 s
  ASSERT_EQ(cae_base.time.size(), 2501u);
  EXPECT_EQ(test_base.time, cae_base.time);
  EXPECT_NEAR(test_base.time.front(), 0.0, 1e-15);
  EXPECT_NEAR(test_base.time.back(), 0.25, 1e-12);
  const Iso18571Rating r = iso18571_rating(test_base.values, cae_base.values);
  EXPECT_EQ(r.phase_shift_samples, 0);
  EXPECT_GT(r.overall, 0.99);
  EXPECT_EQ(r.grade, "excellent");

  // Linear interpolation is exact on a straight line; a shift moves only the times.
  const Signal line{{0.0, 0.1, 0.35}, {1.0, 2.0, 4.5}};
  const Signal resampled = resample(line, 0.0, 0.35, 0.05);
  ASSERT_EQ(resampled.values.size(), 8u);
  for (std::size_t k = 0; k < 8; ++k) EXPECT_NEAR(resampled.values[k], 1.0 + 10.0 * resampled.time[k], 1e-12);
  const Signal shifted = shift_in_time(line, 0.02);
  EXPECT_DOUBLE_EQ(shifted.time[1], 0.12);
  EXPECT_EQ(shifted.values, line.values);
  EXPECT_THROW(resample(line, -0.01, 0.2, 0.05), std::invalid_argument);
  EXPECT_THROW(on_common_base(line, shift_in_time(line, 1.0)), std::invalid_argument);
}

} // namespace
} // namespace cvs
