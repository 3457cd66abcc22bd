// bag_fabric_stretch: the bag's free volume grows by C (p - p0); the pressure rise under a
// penetrator falls, to first order, by the gas's compliance V/p_abs over the sum C + V/p_abs.
#include "core/effects/effect_library.hpp"

#include "core/simulate.hpp"
#include "tests/core/airbag_test_models.hpp"
#include "tests/core/test_models.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace cvs {
namespace {

using test::ambient;
using test::bag_on_floor;
using test::bag_radius;
using test::channel;
using test::initial_gauge;

const double nominal_volume = 4.0 / 3.0 * std::numbers::pi * std::pow(bag_radius, 3);
// The isothermal gas's own compliance -dV/dp = V / p_abs at the start, m^3/Pa.
const double gas_compliance = nominal_volume / (ambient + initial_gauge);

EffectParameters compliance_parameters(double value) { return test::effect_parameters({value}); }

TEST(BagFabricStretch, FreeVolumeGrowsByTheComplianceTimesThePressureRise) {
  Model model = bag_on_floor(5.0, 0.1);
  enable_effect(model, {"bag_fabric_stretch", "bag", compliance_parameters(gas_compliance)});
  const Results results = simulate(model);
  const auto& pressure = channel(results, "bag.pressure");
  for (std::size_t k = 0; k < results.time.size(); ++k) {
    const double free_volume = channel(results, "bag.volume")[k] + channel(results, "bag.penetration_volume")[k];
    EXPECT_NEAR(free_volume - nominal_volume, gas_compliance * (pressure[k] - initial_gauge), 1e-12) << results.time[k];
  }
  EXPECT_GT(pressure.back(), initial_gauge * 1.2);
}

TEST(BagFabricStretch, PressureRiseFallsByTheGasComplianceOverTheSumToFirstOrder) {
  // A small stroke: dp = dV_pen / (V/p_abs + C); C = V/p_abs halves the rise.
  Model rigid = bag_on_floor(5.0, 0.01), stretched = rigid;
  enable_effect(stretched, {"bag_fabric_stretch", "bag", compliance_parameters(gas_compliance)});
  const Results a = simulate(rigid), b = simulate(stretched);
  const double rise_rigid = channel(a, "bag.pressure").back() - channel(a, "bag.pressure").front();
  const double rise_stretched = channel(b, "bag.pressure").back() - channel(b, "bag.pressure").front();
  RecordProperty("ratio", ::testing::PrintToString(rise_stretched / rise_rigid));
  EXPECT_GT(rise_rigid, 0.0);
  EXPECT_NEAR(rise_stretched / rise_rigid, 0.5, 0.01);
}

TEST(BagFabricStretch, ComplianceIsReadInCubicInchesPerPsi) {
  const EffectDescriptor* descriptor = find_effect("bag_fabric_stretch");
  ASSERT_NE(descriptor, nullptr);
  ASSERT_EQ(descriptor->parameters.size(), 1u);
  EXPECT_EQ(descriptor->parameters[0].dimension, "volume_compliance");
  // 1 in^3/psi = 0.0254^3 m^3 / (4.4482216152605 / 0.0254^2 Pa).
  EXPECT_NEAR(cubic_inch_per_psi, std::pow(0.0254, 5) / 4.4482216152605, 1e-24);
}

} // namespace
} // namespace cvs
