// chest_belt_compliance: a bilinear chest spring in series with the webbing. A straight 1 m belt
// (linear webbing k_w = 1e5 N per unit strain) pulled a known amount d carries the tension of the
// two springs in series: below the knee T = d / (1/k_w + 1/k1); past it d = T/k_w + d_k +
// (T - k1 d_k)/(r k1).
#include "core/effects/effect_library.hpp"

#include "tests/core/harness_test_models.hpp"

#include <gtest/gtest.h>

namespace cvs {
namespace {

constexpr double chest_k1 = 600.0 * pound_per_inch; // N/m
constexpr double chest_ratio = 0.5;
constexpr double chest_knee = 2.0 * inch_in_meters; // m
constexpr double strap_stiffness = 1e5;             // N per unit strain over 1 m: N/m

Model compliant_strap(const ForceLimiter& limiter) {
  Model model = test::straight_belt(0.0, limiter);
  enable_effect(model, {"chest_belt_compliance", "strap", test::effect_parameters({chest_k1, chest_ratio, chest_knee})});
  return model;
}

double series_tension(double pulled) {
  const double below = pulled / (1.0 / strap_stiffness + 1.0 / chest_k1);
  if (below <= chest_k1 * chest_knee) return below;
  return (pulled - chest_knee + chest_knee / chest_ratio) / (1.0 / strap_stiffness + 1.0 / (chest_ratio * chest_k1));
}

TEST(ChestBeltCompliance, AStraightBeltCarriesTheSeriesSpringsTensionBelowAndPastTheKneeAnalytic) {
  const Model model = compliant_strap({});
  State state = test::settled_state(model);
  ASSERT_EQ(model.harnesses[0].belts[0].compliance_terms.size(), 1u);
  for (double pulled : {0.01, 0.05, 0.09, 0.15, 0.25}) {
    const double tension = test::pulled_force(model, state, 0.5 + pulled);
    const double expected = series_tension(pulled);
    EXPECT_NEAR(tension, expected, 1e-9 * expected) << pulled << " m";
    // The webbing's own strain carries the same tension, the rest of the stretch is the chest's.
    const BeltStretchWorkspace& stretch = state.harnesses[0].belts[0].stretches[0];
    EXPECT_NEAR(stretch.webbing_strain, expected / strap_stiffness, 1e-12) << pulled << " m";
    EXPECT_NEAR(stretch.strain, pulled, 1e-12);
    // And the tension's slope is the series stiffness of the branch in use.
    const double chest_slope = expected <= chest_k1 * chest_knee ? chest_k1 : chest_ratio * chest_k1;
    EXPECT_NEAR(stretch.force_slope, 1.0 / (1.0 / strap_stiffness + 1.0 / chest_slope), 1e-6 * strap_stiffness);
  }
  EXPECT_GT(series_tension(0.25), chest_k1 * chest_knee) << "the test reached past the knee";
  EXPECT_LT(series_tension(0.09), chest_k1 * chest_knee) << "and stayed below it before";
}

TEST(ChestBeltCompliance, WithoutTheEffectTheBeltIsTheWebbingAlone) {
  const Model model = test::straight_belt(0.0, {});
  State state = test::settled_state(model);
  EXPECT_NEAR(test::pulled_force(model, state, 0.55), 0.05 * strap_stiffness, 1e-9);
}

TEST(ChestBeltCompliance, ALimiterHoldsTheSeriesBeltAtItsLevel) {
  // The limiter's level is the tension of the whole series: the webbing at level / k_w.
  const double level = 3000.0;
  const Model model = compliant_strap({level, 1.0});
  State state = test::settled_state(model);
  for (int step = 1; step <= 40; ++step) test::pulled_force(model, state, 0.5 + 2e-3 * step);
  const BeltWorkspace& work = state.harnesses[0].belts[0];
  EXPECT_NEAR(work.end_force[0], level, 1e-6 * level);
  EXPECT_NEAR(work.stretches[0].webbing_strain, level / strap_stiffness, 1e-9);
  // Pulled 80 mm, the one stretch is the whole belt: 1.08 m = L0 (1 + level / k_w) + level / k1.
  const double reference = work.stretches[0].reference_length;
  EXPECT_NEAR(reference * (1.0 + level / strap_stiffness) + level / chest_k1, 1.08, 1e-9);
  EXPECT_GT(work.stroke[0], 0.0);
}

TEST(ChestBeltCompliance, AttachesToBeltsWithItsReportedBounds) {
  const EffectDescriptor* descriptor = find_effect("chest_belt_compliance");
  ASSERT_NE(descriptor, nullptr);
  EXPECT_EQ(descriptor->target, EffectTarget::belt);
  EXPECT_NEAR(descriptor->parameters[0].lower, 400.0 * pound_per_inch, 1e-6);
  EXPECT_NEAR(descriptor->parameters[0].upper, 1500.0 * pound_per_inch, 1e-6);
  EXPECT_EQ(descriptor->parameters[1].lower, 0.3);
  EXPECT_EQ(descriptor->parameters[1].upper, 0.8);
  EXPECT_FALSE(descriptor->parameters[2].fitted) << "the knee is the report's 2 in";
}

} // namespace
} // namespace cvs
