// The full bag's gas (ATB AIRBAG): the gas the bag holds, m = m_in - m_out, keeps the volume per
// kilogram v_s it had at ambient pressure when the bag became full, and is compressed
// polytropically into the bag's free volume V_free = V_full - V_pen:
// p_abs = pa (m v_s / V_free)^g, gauge p_d = max(p_abs - pa, 0). Once p_d exceeds the vent's
// opening pressure gas leaves through the orifice as through an incompressible one at ambient
// density rho_a = pa / (R T0): dm_out/dt = Cd0 A0 sqrt(2 rho_a p_d) (ATB's K_o sqrt(p_d), there
// in weight units).
#pragma once

namespace cvs {

struct BagVent {
  double opening_pressure = 0.0; // gauge, Pa
  double area = 0.0;             // orifice area times its discharge coefficient, m^2 (0: closed)
};

// Absolute pressure, Pa, of `gas_mass` kg at `specific_volume` m^3/kg (at `ambient` Pa) in
// `free_volume` m^3.
double full_bag_pressure(double ambient, double gas_mass, double specific_volume, double free_volume, double exponent);

// Mass leaving through the vent, kg/s, at `gauge_pressure` Pa; `ambient_density` kg/m^3.
double vent_mass_rate(const BagVent& vent, double gauge_pressure, double ambient_density);

} // namespace cvs
