// bag_fabric_creep: the fabric keeps stretching while loaded (creep) and recovers slowly when
// unloaded, a Kelvin-Voigt element in volume: dV_c/dt = (C_c (p - p_0) - V_c) / tau, the bag's
// free volume V_nominal + V_c. Report Section 4.3: in configuration 2, lower forces and pressures
// were measured on unloading after the maximum load had been held several minutes, with no leak
// and the initial pressure back at the end, "slight additional stretching of the fabric" during
// the hold. Between equilibria the state follows the exact solution at the previous pressure.
#include "core/effects/bag_effect_support.hpp"
#include "core/effects/effect_library.hpp"

#include <cmath>

namespace cvs {

namespace {

double creep_volume(const EffectParameters&, double, double state) { return state; }

double advance_creep(const EffectParameters& parameters, double pressure_rise, double state, double interval) {
  const double target = parameters[0] * pressure_rise;
  return target + (state - target) * std::exp(-interval / parameters[1]);
}

} // namespace

EffectDescriptor bag_fabric_creep_effect() {
  return {"bag_fabric_creep",
          "The bag fabric creeps: under pressure its volume grows towards C (p - p_initial) with a time constant, "
          "and shrinks back as slowly when unloaded; after a hold at maximum load the unloading force is lower.",
          "Report Section 4.3 (lower forces and pressures on unloading after a hold of several minutes, no leak).",
          EffectTarget::airbag,
          {fabric_compliance_parameter("long-term free volume gained per unit gauge pressure"),
           {"time_constant", "time", "creep time constant", 60.0, 5.0, 3600.0, true, true}},
          quasi_static_bag_only,
          enable_volume_term<creep_volume, advance_creep>};
}

} // namespace cvs
