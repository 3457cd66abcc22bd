#include "core/airbag_gas_law.hpp"

#include <cmath>

namespace cvs {

double full_bag_pressure(double ambient, double gas_mass, double specific_volume, double free_volume, double exponent) {
  return ambient * std::pow(gas_mass * specific_volume / free_volume, exponent);
}

double vent_mass_rate(const BagVent& vent, double gauge_pressure, double ambient_density) {
  if (vent.area <= 0.0 || gauge_pressure <= vent.opening_pressure || gauge_pressure <= 0.0) return 0.0;
  return vent.area * std::sqrt(2.0 * ambient_density * gauge_pressure);
}

} // namespace cvs
