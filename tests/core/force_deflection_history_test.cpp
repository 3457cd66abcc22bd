#include "core/force_deflection_history.hpp"

#include "tests/core/test_models.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace cvs {
namespace {

using Unloading = ForceDeflectionHistory::Unloading;

// Work done by the contact force along a move from a to b with the history held fixed (what
// the integrator sees within one step), by Simpson's rule on a fine grid.
double work(const ForceFunction& f, const ForceDeflectionHistory& h, double a, double b, int n = 2000) {
  double sum = 0.0;
  const double step = (b - a) / n;
  for (int i = 0; i < n; ++i) {
    const double x0 = a + step * i;
    sum += step / 6.0 *
           (contact_force(f, h, x0) + 4.0 * contact_force(f, h, x0 + 0.5 * step) + contact_force(f, h, x0 + step));
  }
  return sum;
}

// Loads from 0 to d_max in n accepted steps.
void load(ForceDeflectionHistory& h, const ForceFunction& f, const ForceFunction* r, const ForceFunction* g,
          double d_max, int n = 100) {
  for (int i = 1; i <= n; ++i) accept_step(h, f, r, g, d_max * i / n);
}

TEST(ForceDeflectionHistory, DefaultRIsOneAndUnloadingFollowsTheLoadingCurve) {
  const ForceFunction f = test::honeycomb_t8();
  ForceDeflectionHistory h;
  load(h, f, nullptr, nullptr, 0.8);
  accept_step(h, f, nullptr, nullptr, 0.55);
  EXPECT_EQ(h.unloading, Unloading::loading_curve);
  for (double d : {0.05, 0.3, 0.55, 0.6, 0.75, 0.9})
    EXPECT_DOUBLE_EQ(contact_force(f, h, d), evaluate(f, d)) << d;
  EXPECT_EQ(contact_force(f, h, 0.0), 0.0);
  EXPECT_EQ(contact_force(f, h, -0.1), 0.0);
}

TEST(ForceDeflectionHistory, NewMaximumSetsTheQuadraticFromTheFormulas) {
  // At d = 1.0: Y2 = 950, AREA = 625.5. R = 0.3, G = 0.5: d_G = 0.5, delta = 0.5 and
  // E = 187.65 lies in [Y2 delta / 3, Y2 delta / 2] = [158.33, 237.5]: energy matched.
  const ForceFunction f = test::honeycomb_t8(), r = constant_function(0.3), g = constant_function(0.5);
  ForceDeflectionHistory h;
  load(h, f, &r, &g, 1.0);
  EXPECT_EQ(h.unloading, Unloading::energy_matched);
  EXPECT_DOUBLE_EQ(h.d_ref, 1.0);
  EXPECT_NEAR(h.d_g, 0.5, 1e-15);
  EXPECT_NEAR(h.y2, 950.0, 1e-12);
  EXPECT_NEAR(h.area, 625.5, 1e-10);
  const double delta = 0.5, energy = 0.3 * 625.5;
  EXPECT_NEAR(h.a1, 2.0 / delta * (3.0 * energy / delta - 950.0), 1e-9);
  EXPECT_NEAR(h.a2, (950.0 / delta - h.a1) / delta, 1e-9);
  EXPECT_NEAR(unloading_quadratic(h, 1.0), 950.0, 1e-9);
  EXPECT_NEAR(unloading_energy_returned(h), energy, 1e-9);
  EXPECT_NEAR(h.obtained_r, 0.3, 1e-12);
}

TEST(ForceDeflectionHistory, LoadUnloadLoopReturnsRTimesArea) {
  const ForceFunction f = test::honeycomb_t8(), r = constant_function(0.3), g = constant_function(0.5);
  ForceDeflectionHistory h;
  double absorbed = 0.0, returned = 0.0;
  // Load in 100 accepted steps, recording the work along each step with the history of its start.
  for (int i = 1; i <= 100; ++i) {
    absorbed += work(f, h, 0.01 * (i - 1), 0.01 * i, 200);
    accept_step(h, f, &r, &g, 0.01 * i);
  }
  // Unload to 0.4, below d_G = 0.5, in 60 steps (each builds a new reloading cubic).
  for (int i = 1; i <= 60; ++i) {
    const double from = 1.0 - 0.01 * (i - 1), to = 1.0 - 0.01 * i;
    returned += work(f, h, to, from, 200);
    accept_step(h, f, &r, &g, to);
  }
  EXPECT_NEAR(absorbed, 625.5, 1e-6);
  EXPECT_NEAR(returned, 0.3 * 625.5, 1e-6);
  EXPECT_NEAR(absorbed - returned, 0.7 * 625.5, 1e-6); // the hysteresis loss (1 - R) AREA
  EXPECT_EQ(contact_force(f, h, 0.45), 0.0);
  EXPECT_EQ(contact_force(f, h, 0.5), 0.0);
  EXPECT_GT(contact_force(f, h, 0.51), 0.0);
}

TEST(ForceDeflectionHistory, InconsistentRAndGFallBackAndReportTheObtainedR) {
  const ForceFunction f = test::honeycomb_t8();
  {
    // G = 0, R = 0.01 at d = 1: E = 6.255 < Y2 delta / 3 = 316.7: zero-slope quadratic.
    const ForceFunction r = constant_function(0.01), g = constant_function(0.0);
    ForceDeflectionHistory h;
    accept_step(h, f, &r, &g, 1.0);
    EXPECT_EQ(h.unloading, Unloading::zero_slope);
    EXPECT_EQ(h.a1, 0.0);
    EXPECT_NEAR(h.a2, 950.0, 1e-9);
    EXPECT_NEAR(unloading_energy_returned(h), 950.0 / 3.0, 1e-9);
    EXPECT_NEAR(h.obtained_r, 950.0 / 3.0 / 625.5, 1e-12);
    EXPECT_EQ(h.r, 0.01);
  }
  {
    // G = 0.999, R = 0.3: E = 187.65 > Y2 delta / 2 = 0.475: straight line to (d_G, 0).
    const ForceFunction r = constant_function(0.3), g = constant_function(0.999);
    ForceDeflectionHistory h;
    accept_step(h, f, &r, &g, 1.0);
    EXPECT_EQ(h.unloading, Unloading::straight_line);
    EXPECT_EQ(h.a2, 0.0);
    EXPECT_NEAR(unloading_quadratic(h, 0.9995), 475.0, 1e-6);
    EXPECT_NEAR(unloading_energy_returned(h), 950.0 * 0.001 / 2.0, 1e-9);
    EXPECT_NEAR(h.obtained_r, 0.475 / 625.5, 1e-9);
  }
  {
    // G = 1: nothing to unload along; the force drops to zero at once.
    const ForceFunction r = constant_function(0.3), g = constant_function(1.0);
    ForceDeflectionHistory h;
    accept_step(h, f, &r, &g, 1.0);
    EXPECT_EQ(h.unloading, Unloading::vertical);
    EXPECT_EQ(contact_force(f, h, 0.999), 0.0);
    accept_step(h, f, &r, &g, 0.9);
    EXPECT_EQ(contact_force(f, h, 0.95), 0.0);
    EXPECT_DOUBLE_EQ(contact_force(f, h, 1.0), 950.0);
  }
}

// G1: below it the quadratic falls back to zero slope; G2: above it, to the straight line.
// Found by bisection on what accept_step reports at a single new maximum d_max.
struct FallbackBounds {
  double g1, g2;
};

Unloading shape_at(const ForceFunction& f, double r_value, double g_value, double d_max) {
  const ForceFunction r = constant_function(r_value), g = constant_function(g_value);
  ForceDeflectionHistory h;
  accept_step(h, f, &r, &g, d_max);
  return h.unloading;
}

FallbackBounds fallback_bounds(const ForceFunction& f, double r, double d_max) {
  double lo = 0.0, hi = 1.0 - 1e-12; // zero_slope at lo, not at hi
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (shape_at(f, r, mid, d_max) == Unloading::zero_slope ? lo : hi) = mid;
  }
  FallbackBounds bounds{0.5 * (lo + hi), 0.0};
  lo = 0.0, hi = 1.0 - 1e-12; // not straight at lo, straight at hi
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (shape_at(f, r, mid, d_max) == Unloading::straight_line ? hi : lo) = mid;
  }
  bounds.g2 = 0.5 * (lo + hi);
  return bounds;
}

TEST(ForceDeflectionHistory, ReportHeadNeckROf001ConstrainsGToANarrowBand) {
  // Report 4.1.2: at 23 ft/s "an input value of R = 0.01 constrained the value of G to lie
  // between 0.973 for a zero slope quadratic and 0.982 for the straight line". The head/neck
  // honeycomb function and d_max are not given; use the Appendix B honeycomb table.
  // With D0 = 0 the formulas give 1 - G1 = 3 R q and 1 - G2 = 2 R q, q = AREA / (Y2 d_max):
  // so (1 - G1) / (1 - G2) = 3/2 for any table, and the report's 0.027 / 0.018 is exactly 3/2.
  const ForceFunction f = test::honeycomb_t8();
  const double r = 0.01;

  // At a chosen d_max (1.0 in): scan G and check every branch.
  {
    const double d_max = 1.0;
    const FallbackBounds b = fallback_bounds(f, r, d_max);
    const double q = 625.5 / (950.0 * d_max);
    EXPECT_NEAR(b.g1, 1.0 - 3.0 * r * q, 1e-12);
    EXPECT_NEAR(b.g2, 1.0 - 2.0 * r * q, 1e-12);
    EXPECT_LT(b.g1, b.g2);
    for (double g = 0.0; g < 1.0; g += 0.0005) {
      const Unloading shape = shape_at(f, r, g, d_max);
      if (g < b.g1 - 1e-9) {
        EXPECT_EQ(shape, Unloading::zero_slope) << g;
      } else if (g > b.g2 + 1e-9) {
        EXPECT_EQ(shape, Unloading::straight_line) << g;
      } else if (g > b.g1 + 1e-9 && g < b.g2 - 1e-9) {
        EXPECT_EQ(shape, Unloading::energy_matched) << g;
      }
    }
    std::printf("[ honeycomb ] R = 0.01, d_max = %.4f in: G1 = %.5f (zero slope below), "
                "G2 = %.5f (straight line above)\n", d_max, b.g1, b.g2);
  }

  // Over the table's range: G2 - G1 = R q stays below R (a narrow band), the ratio is 3/2, and
  // the d_max closest to the report's pair is found by scanning.
  double best_d = 0.0, best_error = 1e300;
  FallbackBounds best{};
  auto consider = [&](double d) {
    const FallbackBounds b = fallback_bounds(f, r, d);
    EXPECT_LT(b.g1, b.g2) << d;
    EXPECT_LT(b.g2 - b.g1, r) << d;
    EXPECT_NEAR((1.0 - b.g1) / (1.0 - b.g2), 1.5, 1e-6) << d;
    const double error = std::hypot(b.g1 - 0.973, b.g2 - 0.982);
    if (error < best_error) best_error = error, best_d = d, best = b;
    return b;
  };
  double band_low = 0.0, band_high = 0.0; // where both round to the report's three decimals
  for (int i = 1; i <= 1000; ++i) {
    const double d = 0.005 * i;
    const FallbackBounds b = consider(d);
    if (std::abs(b.g1 - 0.973) <= 5e-4 && std::abs(b.g2 - 0.982) <= 5e-4) {
      if (band_low == 0.0) band_low = d;
      band_high = d;
    }
  }
  const double coarse = best_d;
  for (int i = -1000; i <= 1000; ++i) consider(coarse + 5e-6 * i);
  // Exact for this table: past 1.1 in, AREA = 721 + 960 (d - 1.1) and Y2 = 960, so q = 0.9
  // (G1 = 0.973, G2 = 0.982 exactly) at d = 335 / 96 = 3.4896 in.
  EXPECT_NEAR(best_d, 335.0 / 96.0, 1e-5);
  EXPECT_NEAR(best.g1, 0.973, 1e-6);
  EXPECT_NEAR(best.g2, 0.982, 1e-6);
  std::printf("[ honeycomb ] R = 0.01: G1, G2 closest to the report's 0.973, 0.982 at d_max = %.4f in: "
              "G1 = %.5f, G2 = %.5f; both round to the report's values for d_max in [%.3f, %.3f] in\n",
              best_d, best.g1, best.g2, band_low, band_high);
}

TEST(ForceDeflectionHistory, AppendixBDeckRAndGAlwaysFallBackToZeroSlope) {
  // Appendix B's honeycomb contact has R = 0.010 and G = 0.954. Since q = AREA / (Y2 d) < 1,
  // G1 = 1 - 3 R q > 0.97 > 0.954 at every deflection: the zero-slope quadratic, R raised.
  const ForceFunction f = test::honeycomb_t8(), r = constant_function(0.01), g = constant_function(0.954);
  for (int i = 1; i <= 500; ++i) {
    const double d = 0.01 * i;
    ForceDeflectionHistory h;
    accept_step(h, f, &r, &g, d);
    EXPECT_EQ(h.unloading, Unloading::zero_slope) << d;
    EXPECT_GT(h.obtained_r, 0.01) << d;
    if (i == 349)
      std::printf("[ honeycomb ] Appendix B R = 0.01, G = 0.954 at d_max = %.2f in: obtained R = %.5f\n", d,
                  h.obtained_r);
  }
}

TEST(ForceDeflectionHistory, ReloadingCubicJoinsTheQuadraticAndTheLoadingCurve) {
  // Maximum at 0.95 (F = 970, slope -400, between table points), unload to 0.7.
  const ForceFunction f = test::honeycomb_t8(), r = constant_function(0.3), g = constant_function(0.5);
  ForceDeflectionHistory h;
  load(h, f, &r, &g, 0.95, 95);
  ASSERT_EQ(h.unloading, Unloading::energy_matched);
  const ForceDeflectionHistory at_peak = h;
  accept_step(h, f, &r, &g, 0.7);
  EXPECT_FALSE(h.cubic_is_line);
  EXPECT_DOUBLE_EQ(h.d_c, 0.7);
  EXPECT_DOUBLE_EQ(h.d_ref, 0.95);
  const double e = 1e-7;
  // Value and slope of the quadratic at x1 = 0.7.
  EXPECT_NEAR(reloading_cubic(h, 0.7), unloading_quadratic(at_peak, 0.7), 1e-9);
  EXPECT_NEAR(contact_force_slope(f, h, 0.7), contact_force_slope(f, at_peak, 0.7), 1e-6);
  EXPECT_NEAR(contact_force(f, h, 0.7 - e), contact_force(f, h, 0.7 + e), 1e-3);
  // Value and slope of the loading curve at d_ref: the return is continuous.
  EXPECT_NEAR(reloading_cubic(h, 0.95), 970.0, 1e-9);
  EXPECT_NEAR(contact_force(f, h, 0.95 - e), contact_force(f, h, 0.95 + e), 1e-3);
  // The cubic's slope at d_ref, extrapolated linearly from just below (its curvature is large).
  EXPECT_NEAR(2.0 * contact_force_slope(f, h, 0.95 - e) - contact_force_slope(f, h, 0.95 - 2.0 * e), -400.0, 1e-6);
  EXPECT_NEAR(contact_force_slope(f, h, 0.95 + e), -400.0, 1e-9);

  // Re-load to 0.8: new quadratic with Y2 = cubic(0.8) and AREA = quadratic (d_G..d_c) +
  // cubic (d_c..0.8); R, G, d_G kept. The force at 0.8 does not jump at the accept.
  const ForceDeflectionHistory before = h;
  const double force_before = contact_force(f, h, 0.8);
  accept_step(h, f, &r, &g, 0.8);
  EXPECT_NEAR(h.y2, reloading_cubic(before, 0.8), 1e-9);
  EXPECT_NEAR(h.area, work(f, before, before.d_g, 0.8), 1e-6);
  EXPECT_DOUBLE_EQ(h.d_g, before.d_g);
  EXPECT_EQ(h.r, 0.3);
  EXPECT_EQ(h.g, 0.5);
  EXPECT_DOUBLE_EQ(h.d_ref, 0.95);
  EXPECT_DOUBLE_EQ(h.d_c, 0.8);
  EXPECT_NEAR(contact_force(f, h, 0.8), force_before, 1e-9);
  EXPECT_NEAR(unloading_quadratic(h, 0.8), force_before, 1e-9);
  // Between 0.8 and d_ref the cubic still applies; beyond d_ref the loading curve.
  EXPECT_NEAR(contact_force(f, h, 0.9), reloading_cubic(before, 0.9), 1e-12);
  EXPECT_DOUBLE_EQ(contact_force(f, h, 1.05), 955.0);
  // Past d_ref: a new maximum.
  accept_step(h, f, &r, &g, 1.0);
  EXPECT_DOUBLE_EQ(h.d_ref, 1.0);
  EXPECT_NEAR(h.area, 625.5, 1e-10);
  EXPECT_NEAR(h.d_g, 0.5, 1e-15);
}

TEST(ForceDeflectionHistory, ReloadingCubicBelowZeroBecomesAStraightLine) {
  // A steep last segment (slope 9900 at d_ref = 1.1) makes the Hermite cubic from the
  // zero-slope quadratic at 0.1 dip to about -760: replaced by the straight line.
  const ForceFunction f = table_function({0.0, 1.0, 1.1}, {0.0, 10.0, 1000.0});
  const ForceFunction r = constant_function(0.3);
  ForceDeflectionHistory h;
  accept_step(h, f, &r, nullptr, 1.1);
  ASSERT_EQ(h.unloading, Unloading::zero_slope);
  const double y1 = unloading_quadratic(h, 0.1);
  accept_step(h, f, &r, nullptr, 0.1);
  EXPECT_TRUE(h.cubic_is_line);
  EXPECT_NEAR(reloading_cubic(h, 0.1), y1, 1e-9);
  EXPECT_NEAR(reloading_cubic(h, 1.1), 1000.0, 1e-9);
  EXPECT_NEAR(contact_force_slope(f, h, 0.6), (1000.0 - y1) / 1.0, 1e-9);
  for (double d = 0.1; d < 1.1; d += 0.01) EXPECT_GE(contact_force(f, h, d), y1 - 1e-9);
}

TEST(ForceDeflectionHistory, UnloadingBelowDgAndRisingThroughIt) {
  const ForceFunction f = test::honeycomb_t8(), r = constant_function(0.3), g = constant_function(0.5);
  ForceDeflectionHistory h;
  accept_step(h, f, &r, &g, 0.01);
  EXPECT_TRUE(h.rose_through_d_g); // first contact: d rises through d_G = 0
  load(h, f, &r, &g, 1.0);
  EXPECT_FALSE(h.rose_through_d_g);
  accept_step(h, f, &r, &g, 0.3); // below d_G = 0.5: the cubic starts at d_G
  EXPECT_DOUBLE_EQ(h.d_c, 0.5);
  EXPECT_NEAR(reloading_cubic(h, 0.5), 0.0, 1e-12);
  EXPECT_EQ(contact_force(f, h, 0.4), 0.0);
  accept_step(h, f, &r, &g, 0.6);
  EXPECT_TRUE(h.rose_through_d_g);
  accept_step(h, f, &r, &g, -0.2); // separation: clamped to 0
  EXPECT_EQ(h.d_last, 0.0);
  EXPECT_EQ(contact_force(f, h, 0.2), 0.0);
}

TEST(ForceDeflectionHistory, RandomWalkKeepsTheForceContinuousAndNonNegative) {
  const ForceFunction f = test::honeycomb_t8();
  struct Case {
    double r, g;
  };
  for (const Case c : {Case{0.3, 0.5}, Case{0.01, 0.954}, Case{0.01, 0.977}, Case{0.6, 0.2}, Case{0.05, 0.9}}) {
    const ForceFunction r = constant_function(c.r), g = constant_function(c.g);
    ForceDeflectionHistory h;
    std::mt19937 random(12345);
    std::uniform_real_distribution<double> move(-0.12, 0.15);
    double d = 0.0;
    for (int step = 0; step < 400; ++step) {
      d = std::clamp(d + move(random), -0.05, 2.0);
      const double before = contact_force(f, h, d);
      accept_step(h, f, &r, &g, d);
      // The accept does not change the force at the accepted deflection.
      EXPECT_NEAR(contact_force(f, h, d), before, 1e-9 * 1000.0) << c.r << " " << c.g << " step " << step;
      // Never negative, and continuous at every branch point of the new history.
      for (double x = 0.0; x <= 2.2; x += 0.01) EXPECT_GE(contact_force(f, h, x), 0.0);
      for (double p : {h.d_g, h.d_c, h.d_ref}) {
        if (!(p > 1e-6)) continue;
        const double jump = contact_force(f, h, p + 1e-9) - contact_force(f, h, p - 1e-9);
        EXPECT_NEAR(jump, 0.0, 1e-3) << c.r << " " << c.g << " step " << step << " at " << p;
      }
    }
  }
}

} // namespace
} // namespace cvs
