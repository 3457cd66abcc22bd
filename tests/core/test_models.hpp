// Small models built in code for the engine's unit tests (SI units).
#pragma once

#include "core/effects/effect.hpp"
#include "core/force_function.hpp"
#include "core/model.hpp"
#include "core/rotation.hpp"

#include <array>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

namespace cvs::test {

// An effect's parameters in its descriptor's order (the rest zero).
inline EffectParameters effect_parameters(std::initializer_list<double> values) {
  EffectParameters parameters{};
  std::size_t k = 0;
  for (double value : values) parameters[k++] = value;
  return parameters;
}

// An effect's defaults, in its descriptor's order.
inline EffectParameters default_parameters(const EffectDescriptor& descriptor) {
  EffectParameters parameters{};
  for (std::size_t k = 0; k < descriptor.parameters.size(); ++k) parameters[k] = descriptor.parameters[k].default_value;
  return parameters;
}

// An output request of `kind` named `name` with `components`, on `element`: the joint of a joint
// output, the contact of a contact output, the segment of the others (the energies have none).
inline OutputRequest output_request(const std::string& name, OutputRequest::Kind kind, int element,
                                    std::vector<std::string> components) {
  using Kind = OutputRequest::Kind;
  OutputRequest request;
  request.name = name;
  request.kind = kind;
  request.components = std::move(components);
  switch (kind) {
    case Kind::joint_angle:
    case Kind::joint_force:
    case Kind::joint_torque: request.joint = element; break;
    case Kind::contact: request.contact = element; break;
    case Kind::energy: break;
    default: request.segment = element; break;
  }
  return request;
}

// Adams at a relative tolerance of 1e-10 and an absolute one of 1e-12: the tests' reference runs.
inline void use_precise_adams(SolverSettings& solver) {
  solver.method = IntegrationMethod::adams;
  solver.relative_tolerance = 1e-10;
  solver.absolute_tolerance = 1e-12;
}

// ---- Models -----------------------------------------------------------------------------------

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

// A pure rotor on a pin to the reference (CG on the axis, no gravity), named "pivot", turning
// from `angle` at `rate`; its spring is the caller's.
inline Model pin_rotor(double inertia, double angle, double rate) {
  Model model = pin_pendulum(1.0, inertia, 0.0, angle, rate);
  model.gravity = Vec3::Zero();
  return model;
}

// A solid sphere (I = 0.4 m r^2) with one ellipsoid, "surface", its own shape.
inline Segment sphere_segment(const std::string& name, double mass, double radius) {
  Segment sphere = make_segment(name, mass, Vec3::Constant(0.4 * mass * radius * radius));
  Ellipsoid surface;
  surface.name = "surface";
  surface.semi_axes = Vec3::Constant(radius);
  sphere.ellipsoids.push_back(surface);
  return sphere;
}

// Appends a solid sphere "ball" on a free joint "free" to the reference, its CG at `position`
// moving at `velocity` (reference axes).
inline void add_free_ball(Model& model, double mass, double radius, const Vec3& position, const Vec3& velocity = Vec3::Zero()) {
  model.joints.push_back(make_joint("free", JointType::free, reference_frame, static_cast<int>(model.segments.size()),
                                    Vec3::Zero(), Vec3::Zero()));
  model.segments.push_back(sphere_segment("ball", mass, radius));
  JointInitialState start;
  start.position = position;
  start.linear_velocity = velocity;
  model.initial_state.push_back(start);
}

// Report Appendix B, function 1 "HONEYCOMB FORCE T8": D0 = 0, D1 = -5 (a table to 5.0), in inches
// and lb, used here as plain numbers.
inline ForceFunction honeycomb_t8() {
  return table_function({0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 5.0},
                        {0.0, 50, 190, 340, 530, 750, 930, 1000, 1000, 990, 950, 960, 960});
}

// A contact force linear in the deflection, k d.
inline ForceFunction linear_force_deflection(double stiffness) {
  std::array<double, 6> coefficients{};
  coefficients[1] = stiffness;
  return polynomial_function(coefficients, 0.0, 1.0);
}

// A sphere "ball" (its ellipsoid "surface") on a free joint "free", its CG at `position` moving
// at `velocity`, over a floor z = 0 whose normal faces up (-z, Z is down), and their contact
// "floor" with `force_deflection`. The caller adds outputs and solver settings, then finalizes.
inline Model sphere_over_floor(const std::string& name, double mass, double radius, const Vec3& position,
                               const Vec3& velocity, const ForceFunction& force_deflection) {
  Model model;
  model.name = name;
  model.segments.push_back(sphere_segment("ball", mass, radius));
  model.joints.push_back(make_joint("free", JointType::free, reference_frame, 0, Vec3::Zero(), Vec3::Zero()));
  JointInitialState initial;
  initial.position = position;
  initial.linear_velocity = velocity;
  model.initial_state.push_back(initial);
  model.planes.push_back({"floor", Vec3(-10, -10, 0), Vec3(-10, 10, 0), Vec3(10, -10, 0)});
  Contact contact;
  contact.name = "floor";
  contact.force_deflection = force_deflection;
  model.contacts.push_back(contact);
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

// A straight chain of `count` equal segments on ball joints (each 4.536 kg, 0.152 m long, the
// issue's 10 lb segments), hung from the reference along z under gravity along x: a horizontal
// cantilever, the case that long ball chains could not integrate.
inline Model straight_ball_chain(int count) {
  Model model;
  model.name = "straight_ball_chain";
  model.gravity = Vec3(standard_gravity, 0.0, 0.0);
  for (int s = 0; s < count; ++s) {
    model.segments.push_back(make_segment("s" + std::to_string(s), 4.536, Vec3(0.0565, 0.0565, 0.0226)));
    model.joints.push_back(make_joint("j" + std::to_string(s), JointType::ball, s == 0 ? reference_frame : s - 1, s,
                                      Vec3(0.0, 0.0, s == 0 ? 0.0 : 0.0762), Vec3(0.0, 0.0, -0.0762)));
    model.initial_state.push_back(JointInitialState{});
  }
  finalize_model(model);
  return model;
}

} // namespace cvs::test
