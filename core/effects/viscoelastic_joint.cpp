// viscoelastic_joint: a joint spring whose stiffness rises with the rate of loading, as rubber's
// dynamic stiffness rises with strain rate (report Section 3.5: the neck torsion fixtures ring at
// frequencies whose trend a constant spring does not follow, Table 2-3: the model is right on the
// light, fast fixture and too stiff on the heavy, slow ones). The case's spring is the stiffness
// at high rate; slowly, the joint has the fraction `static_ratio` of it. While an axis loads
// (|angle| growing) its spring torque is scaled by static_ratio + |rate| / doubling_rate; it
// unloads along static_ratio times the spring. Loading is never softer than unloading, so the
// joint is passive: a free swing from 0 to A at rate w sqrt(A^2 - angle^2) absorbs
// k w A^3 / (3 doubling_rate); a free oscillation decays, and by harmonic balance its frequency
// is w0 sqrt(static_ratio) (1 + eps / (3 pi static_ratio)), eps = A w / doubling_rate.
#include "core/effects/effect_library.hpp"
#include "core/effects/joint_effect_support.hpp"

#include <cmath>

namespace cvs {

namespace {

double rate_stiffening_torque(const EffectParameters& parameters, const JointAxisMotion& motion) {
  const double static_part = (parameters[1] - 1.0) * motion.spring_torque;
  if (motion.angle * motion.rate <= 0.0) return static_part;
  return static_part + motion.spring_torque * std::abs(motion.rate) / parameters[0];
}

} // namespace

EffectDescriptor viscoelastic_joint_effect() {
  return {"viscoelastic_joint",
          "Rate-dependent joint stiffness: every spring axis of the joint has a fraction (static_ratio) of "
          "the case's stiffness when slow, rising by |rate| / doubling_rate while it loads, and unloads along "
          "the static stiffness: fast oscillations run at higher frequency than slow ones and lose energy "
          "each swing.",
          "Report Section 3.5 and Table 2-3 (neck torsion frequencies); quasi-linear viscoelasticity of rubber.",
          EffectTarget::joint,
          {{"doubling_rate", "angular_speed", "loading rate that adds the case's stiffness once more", 500.0 * degree,
            20.0 * degree, 20000.0 * degree, true, true},
           {"static_ratio", "dimensionless", "stiffness at low rate over the case's", 1.0, 0.3, 1.0, true, false}},
          joint_has_spring,
          enable_on_spring_axes<rate_stiffening_torque>};
}

} // namespace cvs
