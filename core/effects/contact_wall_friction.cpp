// contact_wall_friction: a force opposing penetration while in contact, from the crushed walls of
// a honeycomb rubbing the impactor's sides (report Section 4.2.2: the measured rebound is far
// below the simulated one, as if the crushed cells held the pendulum). Coulomb-like along the
// contact normal: F = F_w * sign(d') * x (2 - x), x = min(1, |d'| / V), the parabolic low-speed
// ramp of CVS friction (ATB PLSEGF, V = 2 in/s); it adds to the push-out force while the
// deflection grows and holds the segment back while it withdraws (never pulling: total >= 0).
#include "core/effects/effect_library.hpp"

namespace cvs {

namespace {

double wall_friction_force(const EffectParameters& parameters, const ContactMotion& motion) {
  return parameters[0] * parabolic_ramp(motion.deflection_rate, parameters[1]);
}

void enable_wall_friction(Model& model, int contact, const EffectParameters& parameters) {
  model.contacts[contact].force_terms.push_back({wall_friction_force, parameters});
}

} // namespace

EffectDescriptor contact_wall_friction_effect() {
  return {"contact_wall_friction",
          "A Coulomb force along the contact normal that opposes the deflection rate while the contact "
          "holds: the crushed honeycomb walls rubbing the impactor. It raises the crush force and lowers "
          "the rebound.",
          "Report Section 4.2.2 (rebound over-predicted by CVS-IV); CVS parabolic friction ramp (ATB PLSEGF).",
          EffectTarget::contact,
          {{"force", "force", "wall friction force", 100.0 * pound_in_newtons, 0.0, 2000.0 * pound_in_newtons, true, false},
           {"full_speed", "linear_speed", "deflection rate at which it reaches its full value", 2.0 * inch_in_meters,
            0.01 * inch_in_meters, 100.0 * inch_in_meters, false, false}},
          attaches_to_any,
          enable_wall_friction};
}

} // namespace cvs
