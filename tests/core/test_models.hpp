// Small models built in code for the engine's unit tests (SI units).
#pragma once

#include "core/model.hpp"
#include "core/rotation.hpp"

namespace cvs::test {

inline Segment make_segment(const std::string& name, double mass, const Vec3& moments, const Vec3& principal_ypr = Vec3::Zero()) {
  Segment segment;
  segment.name = name;
  segment.mass = mass;
  segment.principal_moments = moments;
  segment.principal_axes = ypr_matrix(principal_ypr);
  return segment;
}

inline Joint make_joint(const std::string& name, JointType type, int parent, int child, const Vec3& in_parent,
                        const Vec3& in_child) {
  Joint joint;
  joint.name = name;
  joint.type = type;
  joint.parent = parent;
  joint.child = child;
  joint.location_in_parent = in_parent;
  joint.location_in_child = in_child;
  return joint;
}

// A pendulum of mass m on a pin about the reference's y axis, CG a distance r below the pivot.
inline Model pin_pendulum(double mass, double inertia_y, double arm, double angle, double rate) {
  Model model;
  model.name = "pin_pendulum";
  model.segments.push_back(make_segment("body", mass, Vec3(inertia_y, inertia_y, 0.1 * inertia_y)));
  model.joints.push_back(make_joint("pivot", JointType::pin, reference_frame, 0, Vec3::Zero(), Vec3(0, 0, -arm)));
  JointInitialState initial;
  initial.angles[0] = angle;
  initial.rates[0] = rate;
  model.initial_state.push_back(initial);
  finalize_model(model);
  return model;
}

// A chain of `count` segments: a free root, then ball, pin and Euler joints in turn.
inline Model mixed_chain(int count) {
  Model model;
  model.name = "mixed_chain";
  for (int s = 0; s < count; ++s)
    model.segments.push_back(make_segment("s" + std::to_string(s), 2.0 + 0.3 * s,
                                          Vec3(0.02 + 0.001 * s, 0.03, 0.01), Vec3(0.1 * s, 0.2, -0.1)));
  model.joints.push_back(make_joint("root", JointType::free, reference_frame, 0, Vec3::Zero(), Vec3::Zero()));
  JointInitialState root;
  root.angular_velocity = Vec3(0.5, -1.0, 2.0);
  root.linear_velocity = Vec3(1.0, 0.0, -0.5);
  model.initial_state.push_back(root);
  const JointType cycle[] = {JointType::ball, JointType::pin, JointType::euler};
  for (int s = 1; s < count; ++s) {
    Joint joint = make_joint("j" + std::to_string(s), cycle[(s - 1) % 3], s - 1, s, Vec3(0.01, 0.0, -0.12), Vec3(0.0, 0.01, 0.1));
    joint.frame_in_parent = ypr_matrix(0.1 * s, -0.2, 0.05);
    for (auto& axis : joint.axes) {
      axis.spring.linear = 5.0;
      axis.spring.quadratic = 40.0;
      axis.spring.stop = 0.3;
      axis.spring.energy_dissipation = 0.5;
      axis.damping.viscous = 0.05;
      axis.damping.coulomb = 0.2;
      axis.damping.full_coulomb_speed = 0.5;
    }
    joint.symmetry_center = Vec3(0.0, 0.8, 0.0);
    model.joints.push_back(joint);
    JointInitialState initial;
    initial.relative_rotation = ypr_matrix(0.2, 0.3, -0.1);
    initial.angles = Vec3(0.2, 0.9, -0.3);
    initial.rates = Vec3(1.0, -2.0, 0.5);
    model.initial_state.push_back(initial);
  }
  finalize_model(model);
  return model;
}

} // namespace cvs::test
