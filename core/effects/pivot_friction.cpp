// pivot_friction: Coulomb and viscous friction in a pin to the reference (report Section 4.1.2: the
// pendulums swing on bearings whose friction CVS-IV left out). T = c * rate + T_c * x (2 - x) *
// sign(rate), x = min(1, |rate| / full_rate): the joints' parabolic Coulomb ramp (report Table 3-7).
#include "core/effects/effect_library.hpp"

namespace cvs {

namespace {

double bearing_torque(const EffectParameters& parameters, const JointAxisMotion& motion) {
  return parameters[1] * motion.rate + parameters[0] * parabolic_ramp(motion.rate, parameters[2]);
}

std::string pin_to_reference(const Model& model, int joint) {
  const Joint& target = model.joints[joint];
  return target.type == JointType::pin && target.parent == reference_frame ? "" : "not a pin joint to the reference";
}

void enable_pivot_friction(Model& model, int joint, const EffectParameters& parameters) {
  model.joints[joint].torque_terms.push_back({0, bearing_torque, parameters});
}

} // namespace

EffectDescriptor pivot_friction_effect() {
  return {"pivot_friction",
          "Friction in a pendulum's pivot bearing: a Coulomb torque with the CVS low-speed ramp plus a "
          "viscous torque, both opposing the swing.",
          "Report Section 4.1.2 (pendulum rigs); CVS Coulomb ramp of the joints (report Table 3-7).",
          EffectTarget::joint,
          {{"coulomb", "torque", "Coulomb torque", 10.0 * pound_in_newtons * inch_in_meters, 0.0, 2000.0 * pound_in_newtons * inch_in_meters, true, false},
           {"viscous", "viscous", "viscous torque per rate", 0.0, 0.0, 100.0 * pound_in_newtons * inch_in_meters / degree, true, false},
           {"full_rate", "angular_speed", "rate at which the Coulomb torque is full", 1.0 * degree, 0.01 * degree,
            100.0 * degree, false, false}},
          pin_to_reference,
          enable_pivot_friction};
}

} // namespace cvs
