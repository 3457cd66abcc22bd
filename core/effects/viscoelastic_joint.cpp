// viscoelastic_joint: a joint spring that stiffens with the rate of loading, as rubber's dynamic
// stiffness rises with strain rate (report Section 3.5: the neck torsion fixtures ring at
// frequencies whose trend a constant spring does not follow, Table 2-3). While an axis loads
// (|angle| growing) its spring torque is scaled by 1 + |rate| / doubling_rate, so the loading
// stiffness doubles at that rate; it unloads along the static spring. The added torque only
// resists loading, so the joint is passive: each loading from 0 to A at rate w sqrt(A^2 - angle^2)
// (a free swing) absorbs k w A^3 / (3 doubling_rate), and a free oscillation both stiffens
// (frequency up by eps / (3 pi), eps = A w / doubling_rate, by harmonic balance) and decays.
#include "core/effects/effect_library.hpp"

#include <cmath>

namespace cvs {

namespace {

double rate_stiffening_torque(const EffectParameters& parameters, const JointAxisMotion& motion) {
  if (motion.angle * motion.rate <= 0.0) return 0.0;
  return motion.spring_torque * std::abs(motion.rate) / parameters[0];
}

std::string has_spring(const Model& model, int joint) {
  return model.joints[joint].type == JointType::free ? "a free joint has no spring" : "";
}

void enable(Model& model, int joint, const EffectParameters& parameters) {
  Joint& target = model.joints[joint];
  const int axes = target.type == JointType::pin ? 1 : target.type == JointType::ball ? 2 : 3;
  for (int axis = 0; axis < axes; ++axis) target.torque_terms.push_back({axis, rate_stiffening_torque, parameters});
}

} // namespace

EffectDescriptor viscoelastic_joint_effect() {
  return {"viscoelastic_joint",
          "Rate-dependent joint stiffness: every spring axis of the joint is stiffer while it loads fast, "
          "doubling at the doubling rate, and unloads along its static spring, so fast oscillations run at "
          "higher frequency than slow ones and lose energy each swing.",
          "Report Section 3.5 and Table 2-3 (neck torsion frequencies); quasi-linear viscoelasticity of rubber.",
          EffectTarget::joint,
          {{"doubling_rate", "angular_speed", "rate at which the stiffness doubles", 500.0 * degree, 20.0 * degree,
            20000.0 * degree, true, true}},
          has_spring,
          enable};
}

} // namespace cvs
