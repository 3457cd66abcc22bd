// bag_liner_voids: of the volume V_p the bodies press into the bag, V_c = V_p - V_v (1 - e^(-V_p/V_v))
// compresses the gas (V_v the void volume); the gas law then holds on the bag's volume less V_c.
#include "core/effects/effect_library.hpp"

#include "core/simulate.hpp"
#include "tests/core/airbag_test_models.hpp"
#include "tests/core/test_models.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace cvs {
namespace {

using test::bag_on_floor;
using test::channel;

const double bag_volume = 4.0 / 3.0 * std::numbers::pi * std::pow(test::bag_radius, 3);

Model bag_with_voids(double fraction, double stroke) {
  Model model = bag_on_floor(5.0, stroke);
  enable_effect(model, {"bag_liner_voids", "bag", test::effect_parameters({fraction})});
  return model;
}

TEST(BagLinerVoids, CompressingVolumeHasItsClosedFormLimitsAnalytic) {
  const Model model = bag_with_voids(0.1, 0.05);
  const AirbagPenetrationTerm& term = model.airbags[0].penetration_term;
  ASSERT_NE(term.compressing, nullptr);
  const double voids = 0.1 * bag_volume;
  // At V_p = V_v the voids have taken all but V_v / e.
  EXPECT_NEAR(term.compressing(term.parameters, voids, bag_volume), voids / std::numbers::e, 1e-15);
  // Small: V_p^2 / (2 V_v) to second order; large: V_p - V_v.
  const double small = 1e-3 * voids;
  EXPECT_NEAR(term.compressing(term.parameters, small, bag_volume), small * small / (2.0 * voids), 1e-3 * small * small / voids);
  EXPECT_NEAR(term.compressing(term.parameters, 40.0 * voids, bag_volume), 39.0 * voids, 1e-12);
  EXPECT_EQ(term.compressing(term.parameters, 0.0, bag_volume), 0.0);
}

TEST(BagLinerVoids, IsothermalGasHoldsOnTheBagLessTheCompressingVolumeAnalytic) {
  const double fraction = 0.002, voids = fraction * bag_volume;
  const Results results = simulate(bag_with_voids(fraction, 0.06));
  const std::vector<double>& pressure = channel(results, "bag.pressure");
  const std::vector<double>& gas = channel(results, "bag.volume");
  const std::vector<double>& pressed = channel(results, "bag.penetration_volume");
  const double constant = (test::ambient + pressure.front()) * gas.front();
  double largest_pressed = 0.0;
  for (std::size_t k = 0; k < results.time.size(); ++k) {
    const double compressing = pressed[k] - voids * -std::expm1(-pressed[k] / voids);
    EXPECT_NEAR(gas[k], bag_volume - compressing, 1e-12) << results.time[k];
    EXPECT_NEAR((test::ambient + pressure[k]) * gas[k], constant, 1e-9 * constant) << results.time[k];
    largest_pressed = std::max(largest_pressed, pressed[k]);
  }
  ASSERT_GT(largest_pressed, 2.0 * voids) << "the stroke fills the voids";
  // Without the voids the same stroke raises the pressure more.
  const Results plain = simulate(bag_on_floor(5.0, 0.06));
  EXPECT_GT(channel(plain, "bag.pressure").back(), pressure.back());
}

} // namespace
} // namespace cvs
