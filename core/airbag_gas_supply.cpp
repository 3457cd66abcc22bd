#include "core/airbag_gas_supply.hpp"

#include <algorithm>
#include <cmath>

namespace cvs {

namespace {

double full_pressure(const GasSupply& supply) { return supply.ambient_pressure + supply.supply_gauge_pressure; }

} // namespace

double blowdown_rate(const GasSupply& supply) {
  const double gamma = supply.heat_capacity_ratio;
  const double sound_speed = std::sqrt(gamma * supply.gas_constant * supply.temperature);
  const double choking = std::pow(0.5 * (gamma + 1.0), -(gamma + 1.0) / (2.0 * (gamma - 1.0)));
  return 0.5 * (gamma - 1.0) * sound_speed * supply.throat_area / supply.cylinder_volume * choking;
}

double largest_delivered_volume(const GasSupply& supply) {
  return supply.cylinder_volume * full_pressure(supply) / (supply.heat_capacity_ratio * supply.ambient_pressure);
}

GasSupplyState gas_supply_state(const GasSupply& supply, double time) {
  const double gamma = supply.heat_capacity_ratio;
  const double p0 = full_pressure(supply);
  const double rho0 = p0 / (supply.gas_constant * supply.temperature);
  const double q = 1.0 + blowdown_rate(supply) * std::max(0.0, time - supply.deployment_time);
  GasSupplyState state;
  state.density = rho0 * std::pow(q, -2.0 / (gamma - 1.0));
  state.temperature = supply.temperature / (q * q);
  state.pressure = p0 * std::pow(q, -2.0 * gamma / (gamma - 1.0));
  state.delivered_mass = supply.cylinder_volume * (rho0 - state.density);
  state.delivered_volume = supply.cylinder_volume * (p0 - state.pressure) / (gamma * supply.ambient_pressure);
  return state;
}

} // namespace cvs
