// load_limiter_level: the plateau of the belt's anchor limiters. A straight 1 m belt (k_w = 1e5 N
// per unit strain, limiter of the rig at 1000 N) pulled in a ramp plateaus at the effect's level,
// with the stroke the level's strain leaves: L0 = L / (1 + F_lim / k_w).
#include "core/effects/effect_library.hpp"

#include "tests/core/harness_test_models.hpp"

#include <gtest/gtest.h>

namespace cvs {
namespace {

TEST(LoadLimiterLevel, ARampedPullPlateausAtTheEffectsLevelAnalytic) {
  const double level = 1800.0 * pound_in_newtons; // 8007 N, reached at 8 % strain
  Model model = test::straight_belt(0.0, {1000.0, 1.0});
  enable_effect(model, {"load_limiter_level", "strap", test::effect_parameters({level})});
  EXPECT_EQ(model.harnesses[0].belts[0].first.limiter.force, level);
  EXPECT_EQ(model.harnesses[0].belts[0].first.limiter.max_stroke, 1.0) << "the stroke as before";
  State state = test::settled_state(model);
  double force = 0.0;
  for (int step = 1; step <= 60; ++step) {
    force = test::pulled_force(model, state, 0.5 + 2e-3 * step);
    const double strain = 2e-3 * step;
    if (strain * 1e5 < level) EXPECT_NEAR(force, 1e5 * strain, 1e-6) << "elastic below the level, step " << step;
  }
  EXPECT_NEAR(force, level, 1e-6 * level) << "the plateau";
  EXPECT_NEAR(state.harnesses[0].belts[0].stroke[0], 1.12 / (1.0 + level / 1e5) - 1.0, 1e-9);
}

TEST(LoadLimiterLevel, NeedsALimiterAtAnAnchor) {
  Model model = test::straight_belt(0.0, {});
  EXPECT_THROW(enable_effect(model, {"load_limiter_level", "strap", test::effect_parameters({8000.0})}), std::invalid_argument);
  Model limited = test::straight_belt(0.0, {1000.0, 1.0});
  EXPECT_THROW(enable_effect(limited, {"load_limiter_level", "strap", test::effect_parameters({3000.0})}), std::invalid_argument)
      << "below the 1000 lb bound";
}

} // namespace
} // namespace cvs
