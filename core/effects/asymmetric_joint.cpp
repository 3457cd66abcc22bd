// asymmetric_joint: a joint stiffer (or softer) one way than the other, as the Part 572 abdominal
// insert and lumbar spine resist flexion and extension differently (report Section 2.3.8). On the
// extension side the CVS spring torque is scaled by the extension ratio: pin joints, negative
// angles (as the case writes them); ball joints, flexure towards the joint's -x axis
// (cos azimuth < 0), with a smooth change across the y axis (the torque scales by
// 1 + (ratio - 1) * max(0, -cos azimuth)). On a ball joint the scaled torque still acts along
// the flexure direction only, so swinging round at constant flexure is not conservative.
#include "core/effects/effect_library.hpp"

#include <algorithm>
#include <cmath>

namespace cvs {

namespace {

double pin_extension_torque(const EffectParameters& parameters, const JointAxisMotion& motion) {
  return motion.angle < 0.0 ? (parameters[0] - 1.0) * motion.spring_torque : 0.0;
}

// A joint the case writes in CVS order (proximal_is_child): the engine's angle is the case's
// negated (pin), its flexure azimuth turned by pi (ball), so the extension side is the other one.
double reversed_pin_extension_torque(const EffectParameters& parameters, const JointAxisMotion& motion) {
  return motion.angle > 0.0 ? (parameters[0] - 1.0) * motion.spring_torque : 0.0;
}

double ball_extension_torque(const EffectParameters& parameters, const JointAxisMotion& motion) {
  return (parameters[0] - 1.0) * std::max(0.0, -std::cos(motion.azimuth)) * motion.spring_torque;
}

double reversed_ball_extension_torque(const EffectParameters& parameters, const JointAxisMotion& motion) {
  return (parameters[0] - 1.0) * std::max(0.0, std::cos(motion.azimuth)) * motion.spring_torque;
}

std::string pin_or_ball(const Model& model, int joint) {
  const JointType type = model.joints[joint].type;
  return type == JointType::pin || type == JointType::ball ? "" : "only pin and ball joints have a flexure side";
}

void enable_asymmetric_joint(Model& model, int joint, const EffectParameters& parameters) {
  Joint& target = model.joints[joint];
  const bool pin = target.type == JointType::pin, reversed = target.proximal_is_child;
  const JointTorqueFunction torque = pin ? (reversed ? reversed_pin_extension_torque : pin_extension_torque)
                                         : (reversed ? reversed_ball_extension_torque : ball_extension_torque);
  target.torque_terms.push_back({0, torque, parameters});
}

} // namespace

EffectDescriptor asymmetric_joint_effect() {
  return {"asymmetric_joint",
          "Flexion and extension of a joint with different stiffness: the spring torque on the extension "
          "side (negative pin angle, ball flexure towards -x) is the CVS torque times the extension ratio.",
          "Report Section 2.3.8 (abdominal insert and lumbar spine); Part 572 flexion/extension tests.",
          EffectTarget::joint,
          {{"extension_ratio", "dimensionless", "extension stiffness over flexion stiffness", 1.0, 0.2, 5.0, true, true}},
          pin_or_ball,
          enable_asymmetric_joint};
}

} // namespace cvs
