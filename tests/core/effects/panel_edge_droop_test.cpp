// panel_edge_droop: a reaction surface carries (1 - d) of the pressure on its contact area; a
// body's contact is refused.
#include "core/effects/effect_library.hpp"

#include "core/simulate.hpp"
#include "tests/core/airbag_test_models.hpp"
#include "tests/core/test_models.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace cvs {
namespace {

using test::bag_on_floor;
using test::channel;

TEST(PanelEdgeDroop, ReactionSurfaceCarriesOneMinusTheDroopOfThePressureOnItsAreaAnalytic) {
  Model model = bag_on_floor(5.0, 0.05);
  enable_effect(model, {"panel_edge_droop", "bag.floor", test::effect_parameters({0.4})});
  EXPECT_DOUBLE_EQ(model.airbags[0].contacts[0].area_factor, 0.6);
  const Results results = simulate(model);
  const std::vector<double>& pressure = channel(results, "bag.pressure");
  const std::vector<double>& force = channel(results, "floor.force");
  const std::vector<double>& area = channel(results, "floor.area");
  for (std::size_t k = 0; k < results.time.size(); ++k)
    EXPECT_NEAR(force[k], 0.6 * pressure[k] * area[k], 1e-9 * std::max(1.0, force[k])) << results.time[k];
  // The bag's balance: the floor's share less, so the floor's area grows to carry the penetrator.
  const Results plain = simulate(bag_on_floor(5.0, 0.05));
  EXPECT_GT(area.back(), channel(plain, "floor.area").back());
}

TEST(PanelEdgeDroop, BodysContactIsRefused) {
  Model model = bag_on_floor(5.0, 0.05);
  EXPECT_EQ(element_names(model, EffectTarget::airbag_contact), (std::vector<std::string>{"bag.floor", "bag.top"}));
  EXPECT_THROW(enable_effect(model, {"panel_edge_droop", "bag.top", test::effect_parameters({0.4})}), std::invalid_argument);
}

} // namespace
} // namespace cvs
