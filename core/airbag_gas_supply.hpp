// The inflating bag's gas supply (ATB INPUT_AIRBAGS / AIRBGG; report L2444): a cylinder of gas
// blowing down isentropically through a choked throat from the deployment time. Closed forms in
// Q = 1 + C (t - t_d): density rho0 Q^(-2/(g-1)), temperature T0 Q^(-2), pressure p0 Q^(-2g/(g-1)),
// with C = (g-1)/2 c0 Cd A_t / V0 ((g+1)/2)^(-(g+1)/(2(g-1))) and c0 = sqrt(g R T0). The gas
// delivered fills the bag at ambient pressure; with no heat exchanged the cylinder's lost
// internal energy V0 (p0 - p)/(g-1) is the enthalpy the bag takes, g pa V_g/(g-1), so the
// ambient-equivalent volume delivered is V_g = V0 (p0 - p)/(g pa) (ATB's CYVMAX (1 - p/p0)).
#pragma once

namespace cvs {

struct GasSupply {
  double deployment_time = 0.0;      // t_d, s: the throat opens
  double ambient_pressure = 101325.0; // pa, Pa absolute
  double supply_gauge_pressure = 0.0; // p0 - pa at the start, Pa
  double temperature = 294.4;        // T0, K
  double cylinder_volume = 0.0;      // V0, m^3
  double gas_constant = 287.05;      // R, J/(kg K) (air; ATB's 640.2 in/degR in weight units)
  double heat_capacity_ratio = 1.4;  // gamma
  double throat_area = 0.0;          // A_t times its discharge coefficient Cd, m^2
};

struct GasSupplyState {
  double pressure = 0.0;        // in the cylinder, Pa absolute
  double temperature = 0.0;     // K
  double density = 0.0;         // kg/m^3
  double delivered_mass = 0.0;  // m_in = V0 (rho0 - rho), kg
  double delivered_volume = 0.0; // V_g, m^3 at ambient pressure
};

// Blowdown rate C, 1/s.
double blowdown_rate(const GasSupply& supply);
// Largest ambient-equivalent volume the cylinder can deliver, V0 p0 / (g pa), m^3.
double largest_delivered_volume(const GasSupply& supply);
// The supply at `time` (before t_d: full cylinder, nothing delivered).
GasSupplyState gas_supply_state(const GasSupply& supply, double time);

} // namespace cvs
