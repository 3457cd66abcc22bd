// A spherical air bag on a floor pressed by a sphere, for the quasi-static tests.
#pragma once

#include "core/model.hpp"
#include "core/results.hpp"
#include "tests/core/test_models.hpp"
#include "tests/test_support/result_channels.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace cvs::test {

inline constexpr double bag_radius = 0.25;          // m
inline constexpr double ambient = 101325.0;         // Pa
inline constexpr double initial_gauge = 3000.0;     // Pa
inline constexpr double sphere_radius = 0.08;       // m, the penetrator

// An output of bag 0: its own (kind airbag, contact -1) or of its contact `contact`.
inline OutputRequest bag_output(const std::string& name, OutputRequest::Kind kind, std::vector<std::string> components,
                                int contact = -1) {
  OutputRequest request;
  request.name = name;
  request.kind = kind;
  request.airbag = 0;
  request.contact = contact;
  request.components = std::move(components);
  return request;
}

// A spherical bag on a floor z = 0.25 (normal up, -z), its centre at the origin, a sphere above
// it on a free joint just touching, pushed down by `stroke` m over 10 s and held 10 s.
inline Model bag_on_floor(double bag_weight, double stroke) {
  Model model;
  model.name = "bag_on_floor";
  model.solver.analysis = Analysis::quasi_static;
  model.solver.end_time = 20.0;
  model.solver.output_interval = 0.5;
  Segment penetrator = make_segment("penetrator", 1.0, Vec3::Constant(0.01));
  Ellipsoid sphere;
  sphere.name = "sphere";
  sphere.semi_axes = Vec3::Constant(sphere_radius);
  penetrator.ellipsoids.push_back(sphere);
  model.segments.push_back(penetrator);
  model.joints.push_back(make_joint("free", JointType::free, reference_frame, 0, Vec3::Zero(), Vec3::Zero()));
  JointInitialState initial;
  initial.position = Vec3(0, 0, -bag_radius - sphere_radius);
  model.initial_state.push_back(initial);
  model.planes.push_back({"floor", Vec3(-1, -1, bag_radius), Vec3(-1, 1, bag_radius), Vec3(1, -1, bag_radius)});
  model.prescribed_motions.push_back({0, Vec3::UnitZ(), {0.0, 10.0, 20.0}, {0.0, stroke, stroke}});
  Airbag bag;
  bag.name = "bag";
  bag.semi_axes = Vec3::Constant(bag_radius);
  bag.mass = bag_weight / standard_gravity;
  bag.ambient_pressure = ambient;
  bag.initial_gauge_pressure = initial_gauge;
  AirbagContact floor;
  floor.name = "floor";
  floor.target = AirbagContact::Target::plane;
  floor.plane = 0;
  AirbagContact top;
  top.name = "top";
  top.target = AirbagContact::Target::ellipsoid;
  top.segment = 0;
  top.ellipsoid = 0;
  bag.contacts = {floor, top};
  model.airbags.push_back(bag);
  using Kind = OutputRequest::Kind;
  model.outputs = {bag_output("bag", Kind::airbag, {"pressure", "volume", "penetration_volume", "travel"}),
                   bag_output("floor", Kind::airbag_contact, {"force", "area", "depth", "z"}, 0),
                   bag_output("top", Kind::airbag_contact, {"force", "area", "depth", "z"}, 1)};
  finalize_model(model);
  return model;
}

} // namespace cvs::test
