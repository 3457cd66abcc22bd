// bag_liner_voids: the bag's gas is held in a liner that does not fill the bag; voids between the
// liner and the fabric take up what the bodies press in before the gas is compressed, and the
// liner fills the nearest voids first, so the pressure's rise is delayed and then gradual. Report
// Section 5.2 (L2590): in the air-bag sled test the force build-up "was delayed and then more
// gradual", partly because of "voids between the liner and the bag"; the model's bag, without
// them, stepped from 0 to 1.3 psi in 2 ms at full deployment. The same liner was inside the static
// bags (L2268).
// The volume that compresses the gas, for a void volume V_v and a penetration V_p:
//   V_c = V_p - V_v (1 - exp(-V_p / V_v)),
// smooth, V_c ~ V_p^2 / (2 V_v) while V_p << V_v (the voids take nearly all), V_c -> V_p - V_v
// once they are full (the whole void volume taken up).
#include "core/effects/effect_library.hpp"

#include <cmath>

namespace cvs {

namespace {

double compressing_volume(const EffectParameters& parameters, double penetration_volume, double full_volume) {
  const double voids = parameters[0] * full_volume;
  if (!(voids > 0.0) || penetration_volume <= 0.0) return std::max(penetration_volume, 0.0);
  return penetration_volume - voids * -std::expm1(-penetration_volume / voids);
}

void enable_liner_voids(Model& model, int airbag, const EffectParameters& parameters) {
  model.airbags[airbag].penetration_term = {compressing_volume, parameters};
}

} // namespace

EffectDescriptor bag_liner_voids_effect() {
  return {"bag_liner_voids",
          "Voids between the bag's liner and its fabric take up what the occupant presses into the bag before the "
          "gas is compressed (V_c = V_p - V_v (1 - exp(-V_p / V_v))): the pressure rises later and more gradually.",
          "Report Section 5.2, L2590 (force build-up delayed and more gradual in the test, voids between liner and "
          "bag; the model's step of 0 to 1.3 psi in 2 ms at full deployment).",
          EffectTarget::airbag,
          {{"void_fraction", "dimensionless", "void volume over the full bag's volume", 0.05, 0.0, 0.2, true, false}},
          attaches_to_any,
          enable_liner_voids};
}

} // namespace cvs
