// joint_hysteresis: a load/unload loop in a joint: the spring returns less torque while the joint
// unloads than it took while loading (report Figures 2-25 and 2-29: the dummy's neck and lumbar
// load-deflection loops). While |angle| decreases the CVS spring torque is scaled by
// 1 - h * x (2 - x), x = min(1, |rate| / full_rate): the loop's area is the fraction h of the
// loading energy, and the parabolic ramp keeps the torque continuous at the turning points.
#include "core/effects/effect_library.hpp"
#include "core/effects/joint_effect_support.hpp"

#include <cmath>

namespace cvs {

namespace {

double unloading_loss_torque(const EffectParameters& parameters, const JointAxisMotion& motion) {
  if (motion.angle * motion.rate >= 0.0) return 0.0;
  return -parameters[0] * std::abs(parabolic_ramp(motion.rate, parameters[1])) * motion.spring_torque;
}

} // namespace

EffectDescriptor joint_hysteresis_effect() {
  return {"joint_hysteresis",
          "A hysteresis loop in a joint's spring: while the joint unloads its torque is a fraction "
          "(1 - loss) of the loading torque, so each cycle dissipates that fraction of the stored energy.",
          "Report Figures 2-25 and 2-29 (neck and lumbar loops); CVS energy dissipation coefficient extended "
          "to the linear part.",
          EffectTarget::joint,
          {{"loss", "dimensionless", "fraction of the spring torque lost while unloading", 0.3, 0.0, 0.9, true, false},
           {"full_rate", "angular_speed", "unloading rate at which the loss is complete", 5.0 * degree,
            0.1 * degree, 100.0 * degree, false, false}},
          joint_has_spring,
          enable_on_spring_axes<unloading_loss_torque>};
}

} // namespace cvs
