// The full bag's gas and its vent: a closed bag keeps p_abs V_free^g constant as bodies press in;
// an isothermal bag venting from p_d0 follows sqrt(p_d) = sqrt(p_d0) - pa v_s K t / (2 V)
// (K = Cd0 A0 sqrt(2 rho_a), from dm/dt = -K sqrt(p_d) and p_d = pa (m v_s / V) - pa), which an RK4
// integration of the vent's mass rate reproduces; a vent below its opening pressure holds.
#include "core/airbag_gas_law.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cvs {
namespace {

constexpr double ambient = 101325.0;     // Pa
constexpr double ambient_density = 1.2;  // kg/m^3
constexpr double bag_volume = 0.3;       // m^3

TEST(AirbagGasLaw, ClosedBagKeepsPressureTimesFreeVolumeToTheExponent) {
  const double specific_volume = 1.0 / ambient_density, mass = 0.38;
  for (const double exponent : {1.0, 1.4}) {
    const double invariant = full_bag_pressure(ambient, mass, specific_volume, bag_volume, exponent) * std::pow(bag_volume, exponent);
    for (const double penetration : {0.0, 0.01, 0.03, 0.06}) {
      const double free_volume = bag_volume - penetration;
      const double pressure = full_bag_pressure(ambient, mass, specific_volume, free_volume, exponent);
      EXPECT_NEAR(pressure * std::pow(free_volume, exponent) / invariant, 1.0, 1e-14);
    }
    // The gas that filled the bag at ambient pressure is at ambient pressure there.
    EXPECT_NEAR(full_bag_pressure(ambient, bag_volume * ambient_density, specific_volume, bag_volume, exponent), ambient, 1e-9);
  }
}

TEST(AirbagGasLaw, IsothermalVentingFollowsItsClosedFormAnalytic) {
  const BagVent vent{0.0, 2.0e-4};
  const double specific_volume = 1.0 / ambient_density;
  const double start_gauge = 9000.0;
  double mass = (start_gauge + ambient) * bag_volume / (ambient * specific_volume);
  const double k = vent.area * std::sqrt(2.0 * ambient_density);
  auto gauge = [&](double m) { return full_bag_pressure(ambient, m, specific_volume, bag_volume, 1.0) - ambient; };
  auto rate = [&](double m) { return -vent_mass_rate(vent, gauge(m), ambient_density); };
  const double h = 1e-5;
  for (int step = 1; step <= 10000; ++step) {
    const double k1 = rate(mass), k2 = rate(mass + 0.5 * h * k1), k3 = rate(mass + 0.5 * h * k2), k4 = rate(mass + h * k3);
    mass += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    if (step % 2000 != 0) continue;
    const double time = step * h;
    const double root = std::sqrt(start_gauge) - ambient * specific_volume * k * time / (2.0 * bag_volume);
    ASSERT_GT(root, 0.0);
    EXPECT_NEAR(gauge(mass) / (root * root), 1.0, 1e-9) << "t = " << time;
  }
}

TEST(AirbagGasLaw, VentHoldsBelowItsOpeningPressureAndAClosedVentNever) {
  const BagVent vent{2000.0, 2.0e-4};
  EXPECT_EQ(vent_mass_rate(vent, 1999.0, ambient_density), 0.0);
  EXPECT_NEAR(vent_mass_rate(vent, 4000.0, ambient_density), 2.0e-4 * std::sqrt(2.0 * ambient_density * 4000.0), 1e-15);
  EXPECT_EQ(vent_mass_rate(BagVent{0.0, 0.0}, 4000.0, ambient_density), 0.0);
}

} // namespace
} // namespace cvs
