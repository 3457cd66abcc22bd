// bag_fabric_stretch: the bag's fabric stretches (on the bias of the weave) as the pressure rises,
// so the bag's free volume grows with the gauge pressure: V_free = V_nominal + C (p - p_0), C a
// volume compliance (in^3/psi). Report Section 4.3: the model over-predicts the force of the
// static tests "primarily because the volume change calculated by the model is too large",
// which the report attributes to this stretch (the weave's distortion near the penetrator).
// The isothermal gas alone gives dV/dp = -V/p_abs (about 420 in^3/psi for the 6283 in^3 bag at
// 15 psi); a fabric compliance C takes C/(C + V/p_abs) of the pressure rise away.
#include "core/effects/bag_effect_support.hpp"
#include "core/effects/effect_library.hpp"

namespace cvs {

namespace {

// The stretch counts from the initial inflation, where the bag has its nominal axes.
double stretch_volume(const EffectParameters& parameters, double pressure_rise, double) {
  return parameters[0] * pressure_rise;
}

} // namespace

EffectDescriptor bag_fabric_stretch_effect() {
  return {"bag_fabric_stretch",
          "The bag fabric stretches as the pressure rises, so the bag's volume grows with the gauge pressure "
          "(V = V_nominal + C (p - p_initial)); the pressure and the force rise less under a penetrator.",
          "Report Section 4.3 (force over-predicted, bag volume change too large, fabric stretching on the bias).",
          EffectTarget::airbag,
          {fabric_compliance_parameter("free volume gained per unit gauge pressure")},
          quasi_static_bag_only,
          enable_volume_term<stretch_volume, nullptr>};
}

} // namespace cvs
