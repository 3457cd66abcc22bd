// The bag's gas supply against an independent integration of the cylinder's choked blowdown
// (isentropic cylinder, sonic throat: d(rho)/dt = -(Cd A_t / V0) rho c (2/(g+1))^((g+1)/(2(g-1)))),
// the energy balance of the gas delivered at ambient pressure, and the shared note's figures for
// the air-bag sled (G.3: C = 11.7 1/s, 2 % of the pressure left at 64 ms).
#include "core/airbag_gas_supply.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cvs {
namespace {

constexpr double supply_inch = 0.0254;
constexpr double supply_psi = 6894.757293168;

// The note's G.3 supply: 3000 psig, 530 degR, air, V0 = 126.1 in^3, Cd A_t = 0.94 in^2, opening at 5 ms.
GasSupply sled_supply() {
  GasSupply supply;
  supply.deployment_time = 0.005;
  supply.ambient_pressure = 14.7 * supply_psi;
  supply.supply_gauge_pressure = 3000.0 * supply_psi;
  supply.temperature = 530.0 / 1.8;
  supply.cylinder_volume = 126.1 * supply_inch * supply_inch * supply_inch;
  supply.throat_area = 0.94 * supply_inch * supply_inch;
  return supply;
}

// Cylinder density by classical RK4 on the choked-flow equation, from t_d to t.
double integrated_density(const GasSupply& supply, double time, int steps) {
  const double gamma = supply.heat_capacity_ratio;
  const double p0 = supply.ambient_pressure + supply.supply_gauge_pressure;
  const double rho0 = p0 / (supply.gas_constant * supply.temperature);
  const double choking = std::pow(2.0 / (gamma + 1.0), (gamma + 1.0) / (2.0 * (gamma - 1.0)));
  auto rate = [&](double rho) {
    const double pressure = p0 * std::pow(rho / rho0, gamma);
    return -supply.throat_area / supply.cylinder_volume * rho * std::sqrt(gamma * pressure / rho) * choking;
  };
  const double h = (time - supply.deployment_time) / steps;
  double rho = rho0;
  for (int k = 0; k < steps; ++k) {
    const double k1 = rate(rho), k2 = rate(rho + 0.5 * h * k1), k3 = rate(rho + 0.5 * h * k2), k4 = rate(rho + h * k3);
    rho += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return rho;
}

TEST(AirbagGasSupply, ClosedFormsMatchAnIntegrationOfTheChokedBlowdownToOneInABillion) {
  const GasSupply supply = sled_supply();
  const double gamma = supply.heat_capacity_ratio;
  const double p0 = supply.ambient_pressure + supply.supply_gauge_pressure;
  const double rho0 = p0 / (supply.gas_constant * supply.temperature);
  for (const double time : {0.01, 0.03, 0.066, 0.15}) {
    const GasSupplyState state = gas_supply_state(supply, time);
    const double rho = integrated_density(supply, time, 20000);
    EXPECT_NEAR(state.density / rho, 1.0, 1e-9) << "t = " << time;
    // The cylinder stays isentropic and an ideal gas.
    EXPECT_NEAR(state.pressure / (p0 * std::pow(rho / rho0, gamma)), 1.0, 1e-9);
    EXPECT_NEAR(state.temperature / (state.pressure / (state.density * supply.gas_constant)), 1.0, 1e-12);
    EXPECT_NEAR(state.delivered_mass, supply.cylinder_volume * (rho0 - state.density), 1e-15);
  }
}

TEST(AirbagGasSupply, DeliveredVolumeIsTheEnergyBalanceAtAmbientPressureAndRisesToItsLimit) {
  const GasSupply supply = sled_supply();
  const double gamma = supply.heat_capacity_ratio;
  const double p0 = supply.ambient_pressure + supply.supply_gauge_pressure;
  double previous = -1.0;
  for (double time = 0.0; time < 0.2; time += 0.005) {
    const GasSupplyState state = gas_supply_state(supply, time);
    // The cylinder's lost internal energy is the enthalpy of the gas delivered at pa.
    EXPECT_NEAR(supply.cylinder_volume * (p0 - state.pressure) / (gamma - 1.0),
                gamma * supply.ambient_pressure * state.delivered_volume / (gamma - 1.0), 1e-9);
    EXPECT_GE(state.delivered_volume, previous);
    previous = state.delivered_volume;
  }
  EXPECT_EQ(gas_supply_state(supply, 0.004).delivered_volume, 0.0) << "nothing before the throat opens";
  EXPECT_NEAR(gas_supply_state(supply, 1e6).delivered_volume / largest_delivered_volume(supply), 1.0, 1e-9);
}

TEST(AirbagGasSupply, TheNotesSledSupplyBlowsDownAt11Point7PerSecondAndIsSpentBy64Ms) {
  const GasSupply supply = sled_supply();
  EXPECT_NEAR(blowdown_rate(supply), 11.7, 0.05);
  // The bag's 18,473 in^3 (14 x 22.5 x 14 in) is the most it can deliver: V0 = g pa V_full / p0.
  EXPECT_NEAR(largest_delivered_volume(supply) / (18473.0 * supply_inch * supply_inch * supply_inch), 1.0, 2e-3);
  const GasSupplyState spent = gas_supply_state(supply, supply.deployment_time + 0.064);
  EXPECT_NEAR(spent.pressure / (supply.ambient_pressure + supply.supply_gauge_pressure), 0.02, 0.001);
}

} // namespace
} // namespace cvs
