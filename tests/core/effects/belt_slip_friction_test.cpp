// belt_slip_friction: the coefficient along the belt at its body points. Over a quarter turn
// (theta = pi/2) a slipping belt's tensions follow the capstan law, T_high / T_low -> e^(mu theta),
// with the effect's mu, not the belt's own.
#include "core/effects/effect_library.hpp"

#include "tests/core/harness_test_models.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace cvs {
namespace {

TEST(BeltSlipFriction, ASlippingBeltFollowsTheCapstanLawWithTheEffectsCoefficientAnalytic) {
  const double belt_mu = 0.5, effect_mu = 0.25, theta = std::numbers::pi / 2.0;
  Model model = test::capstan_rig(16, belt_mu, -0.002);
  enable_effect(model, {"belt_slip_friction", "rope", test::effect_parameters({effect_mu})});
  for (const BeltPoint& point : model.harnesses[0].belts[0].points) {
    EXPECT_EQ(point.friction_along, effect_mu);
    EXPECT_EQ(point.friction_across, 1.0) << "across the belt as before";
  }
  State state = test::settled_state(model);
  test::pull_capstan_down(model, state);
  const BeltWorkspace& work = state.harnesses[0].belts[0];
  EXPECT_GT(test::total_slip(work), 1e-3) << "the webbing slipped";
  const double ratio = work.end_force[1] / work.end_force[0];
  EXPECT_NEAR(ratio / std::exp(effect_mu * theta), 1.0, 0.05) << "T_high / T_low = " << ratio;
  EXPECT_LT(ratio, 0.9 * std::exp(belt_mu * theta)) << "not the belt's own coefficient";
}

TEST(BeltSlipFriction, NeedsABeltOverTheBody) {
  Model model = test::straight_belt(0.0, {});
  EXPECT_THROW(enable_effect(model, {"belt_slip_friction", "strap", test::effect_parameters({0.3})}), std::invalid_argument);
  Model wrapped = test::capstan_rig(8, 0.5, 0.0);
  EXPECT_THROW(enable_effect(wrapped, {"belt_slip_friction", "rope", test::effect_parameters({0.05})}), std::invalid_argument)
      << "below the report's 0.1";
  EXPECT_THROW(enable_effect(wrapped, {"belt_slip_friction", "no_such_belt", test::effect_parameters({0.3})}), std::invalid_argument);
}

} // namespace
} // namespace cvs
