// The quasi-static analysis and the air bag's equilibrium: prescribed strokes, a bag resting on a
// plate under its weight (exact: for a spherical bag the lens is the exact cap), the gas law and
// the force balance at every equilibrium.
#include "core/quasi_static.hpp"

#include "core/airbag_penetration.hpp"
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
using test::ambient;
using test::bag_radius;
using test::initial_gauge;
using std::numbers::pi;

TEST(QuasiStatic, PrescribedDisplacementIsLinearBetweenTableTimesAndConstantBeyond) {
  const PrescribedMotion motion{0, Vec3::UnitZ(), {1.0, 3.0, 4.0}, {0.0, 0.2, -0.1}};
  EXPECT_DOUBLE_EQ(prescribed_displacement(motion, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(prescribed_displacement(motion, 2.0), 0.1);
  EXPECT_DOUBLE_EQ(prescribed_displacement(motion, 3.5), 0.05);
  EXPECT_DOUBLE_EQ(prescribed_displacement(motion, 9.0), -0.1);
}

TEST(QuasiStatic, BagOnAFloorCarriesItsWeightOnTheExactCapArea) {
  // No stroke: p0 pi (2 R h - h^2) = W, h = R - sqrt(R^2 - W / (pi p0)); the pressure stays p0.
  const double weight = 60.0;
  const Results results = simulate(bag_on_floor(weight, 0.0));
  const double depth = bag_radius - std::sqrt(bag_radius * bag_radius - weight / (pi * initial_gauge));
  for (std::size_t k = 0; k < results.time.size(); ++k) {
    EXPECT_NEAR(channel(results, "floor.depth")[k], depth, 1e-9);
    EXPECT_NEAR(channel(results, "bag.travel")[k], depth, 1e-9);
    EXPECT_NEAR(channel(results, "floor.force")[k], weight, 1e-6);
    EXPECT_NEAR(channel(results, "bag.pressure")[k], initial_gauge, 1e-6);
    EXPECT_DOUBLE_EQ(channel(results, "top.force")[k], 0.0);
  }
}

TEST(QuasiStatic, EveryEquilibriumHoldsTheIsothermalGasLawAndTheForceBalance) {
  const double weight = 5.0;
  const Results results = simulate(bag_on_floor(weight, 0.1));
  const auto& pressure = channel(results, "bag.pressure");
  const auto& volume = channel(results, "bag.volume");
  const double invariant = (pressure[0] + ambient) * volume[0];
  for (std::size_t k = 0; k < results.time.size(); ++k) {
    EXPECT_NEAR((pressure[k] + ambient) * volume[k] / invariant, 1.0, 1e-10) << results.time[k];
    // The floor carries the penetrator's push and the bag's weight (forces along z on the bodies).
    EXPECT_NEAR(channel(results, "floor.z")[k] + channel(results, "top.z")[k], weight, 1e-6 * invariant / bag_radius);
    // Force = gauge pressure x area.
    EXPECT_NEAR(channel(results, "top.force")[k], pressure[k] * channel(results, "top.area")[k], 1e-9);
  }
  // Pressed 0.1 m, the pressure rises and the free volume is the sphere's (no fabric effect).
  EXPECT_GT(pressure.back(), initial_gauge * 1.5);
  const double free_volume = volume.back() + channel(results, "bag.penetration_volume").back();
  EXPECT_NEAR(free_volume, 4.0 / 3.0 * pi * std::pow(bag_radius, 3), 1e-12);
}

TEST(QuasiStatic, RefusesOutputsItCannotGive) {
  Model model = bag_on_floor(5.0, 0.1);
  model.outputs.push_back(test::output_request("energy", OutputRequest::Kind::energy, -1, {"total"}));
  EXPECT_THROW(simulate(model), std::invalid_argument);
}

} // namespace
} // namespace cvs

namespace cvs {
namespace {

TEST(QuasiStatic, FabricFrictionIsMuTimesThePressureForceAgainstTheSlip) {
  // The sphere slides across the bag's top as it presses in (along (1, 0, 1)/sqrt 2, 0.5 m/s, far
  // above ATB's 10 in/s ramp): the friction on it is mu p A, against its tangential slip (-x).
  Model model = bag_on_floor(5.0, 0.1);
  model.prescribed_motions[0] = {0, Vec3(1, 0, 1).normalized(), {0.0, 0.2}, {0.0, 0.1}};
  model.solver.end_time = 0.2;
  model.solver.output_interval = 0.01;
  model.airbags[0].friction = 0.3;
  OutputRequest friction;
  friction.name = "slide";
  friction.kind = OutputRequest::Kind::airbag_contact;
  friction.airbag = 0;
  friction.contact = 1;
  friction.components = {"friction", "x"};
  model.outputs.push_back(friction);
  const Results results = simulate(model);
  int sliding = 0;
  for (std::size_t k = 1; k < results.time.size(); ++k) {
    const double pressure_force = channel(results, "top.force")[k];
    if (!(pressure_force > 1.0)) continue;
    EXPECT_NEAR(channel(results, "slide.friction")[k], 0.3 * pressure_force, 1e-9 * pressure_force) << results.time[k];
    EXPECT_LT(channel(results, "slide.x")[k], 0.0) << results.time[k];
    ++sliding;
  }
  EXPECT_GT(sliding, 10);
  // Without friction the body feels no force along x beyond the pressure's.
  model.airbags[0].friction = 0.0;
  const Results smooth = simulate(model);
  EXPECT_DOUBLE_EQ(channel(smooth, "slide.friction").back(), 0.0);
}

} // namespace
} // namespace cvs
