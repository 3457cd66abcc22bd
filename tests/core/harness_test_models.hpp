// Belt rigs built in code for the harness tests (SI units): a body to wrap belts over, anchored
// in the vehicle or in a free "puller" segment that a test moves by hand.
#pragma once

#include "core/harness_forces.hpp"
#include "core/harness_rebalance.hpp"
#include "core/kinematics.hpp"
#include "core/model.hpp"
#include "core/state.hpp"
#include "tests/core/test_models.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

namespace cvs::test {

// A webbing function linear in the strain, k e, up to a strain of 10.
inline ForceFunction linear_webbing(double stiffness) {
  std::array<double, 6> coefficients{};
  coefficients[1] = stiffness;
  return polynomial_function(coefficients, 0.0, 10.0);
}

// A segment "body" with one ellipsoid "surface" of these semi-axes, on a free joint at the origin,
// and a small segment "puller" on a free joint at `puller_at`; no gravity. Anchors in the puller
// move when a test sets its position (set_free_position).
inline Model belt_rig(const Vec3& semi_axes, const Vec3& puller_at) {
  Model model;
  model.name = "belt_rig";
  model.gravity = Vec3::Zero();
  Segment body = make_segment("body", 10.0, Vec3::Constant(0.1));
  Ellipsoid surface;
  surface.name = "surface";
  surface.semi_axes = semi_axes;
  body.ellipsoids.push_back(surface);
  model.segments.push_back(body);
  model.segments.push_back(make_segment("puller", 1.0, Vec3::Constant(0.01)));
  model.joints.push_back(make_joint("body_free", JointType::free, reference_frame, 0, Vec3::Zero(), Vec3::Zero()));
  model.joints.push_back(make_joint("puller_free", JointType::free, reference_frame, 1, Vec3::Zero(), Vec3::Zero()));
  JointInitialState body_start, puller_start;
  puller_start.position = puller_at;
  model.initial_state = {body_start, puller_start};
  return model;
}

inline BeltEnd vehicle_anchor(const Vec3& position) {
  BeltEnd end;
  end.position = position;
  return end;
}

inline BeltEnd segment_anchor(int segment, const Vec3& position) {
  BeltEnd end;
  end.segment = segment;
  end.position = position;
  return end;
}

inline BeltEnd tie_end(int tie) {
  BeltEnd end;
  end.kind = BeltEnd::Kind::tie;
  end.tie = tie;
  return end;
}

// Points on segment 0's ellipsoid 0 at these reference positions, with these friction coefficients.
inline std::vector<BeltPoint> body_points(const std::vector<Vec3>& positions, double along, double across) {
  std::vector<BeltPoint> points;
  for (const Vec3& position : positions) {
    BeltPoint point;
    point.position = position;
    point.friction_along = along;
    point.friction_across = across;
    points.push_back(point);
  }
  return points;
}

// Gives the rig one harness of one belt, balanced to `tolerance` in `max_iterations` passes, and
// finalizes it.
inline void wear_belt(Model& model, const std::string& name, const HarnessBelt& belt, double tolerance,
                      int max_iterations) {
  Harness harness;
  harness.name = name;
  harness.belts.push_back(belt);
  harness.tolerance = tolerance;
  harness.max_iterations = max_iterations;
  model.harnesses.push_back(harness);
  finalize_model(model);
}

// An output of a belt of harness 0 with these components.
inline OutputRequest belt_output(const std::string& name, int belt, std::vector<std::string> components) {
  OutputRequest request;
  request.name = name;
  request.kind = OutputRequest::Kind::belt;
  request.harness = 0;
  request.belt = belt;
  request.components = std::move(components);
  return request;
}

// Places a free joint's segment (q = [position, quaternion]) and recomputes the kinematics.
inline void set_free_position(const Model& model, State& state, int joint, const Vec3& position) {
  state.positions.segment<3>(state.layout[joint].position_offset) = position;
  compute_kinematics(model, state);
}

// The state of a rig after its harnesses settled at t = 0.
inline State settled_state(const Model& model) {
  State state = make_state(model);
  compute_kinematics(model, state);
  initialize_harnesses(model, state);
  return state;
}

// Tensions of a belt's stretches in play, first to last.
inline std::vector<double> stretch_tensions(const BeltWorkspace& work) {
  std::vector<double> tensions;
  for (std::size_t k = 0; k + 1 < work.play.size(); ++k) tensions.push_back(work.stretches[work.play[k]].force);
  return tensions;
}

// A quarter turn (theta = pi/2) over a long cylinder-like ellipsoid (semi-axes r, 10 r, r along
// y): from a vehicle anchor level with its top, over it and down to an anchor in the puller.
inline Model capstan_rig(int point_count, double friction_along, double slack) {
  const double r = 0.05;
  Model model = belt_rig(Vec3(r, 10 * r, r), Vec3(r, 0.0, 0.5));
  const std::string harness_name = "capstan";
  HarnessBelt belt;
  belt.name = "rope";
  belt.first = vehicle_anchor(Vec3(-0.5, 0.0, -r));
  belt.last = segment_anchor(1, Vec3::Zero());
  std::vector<Vec3> positions;
  for (int i = 0; i < point_count; ++i) {
    const double a = (i + 0.5) / point_count * std::numbers::pi / 2.0;
    positions.push_back(Vec3(r * std::sin(a), 0.0, -r * std::cos(a)));
  }
  belt.points = body_points(positions, friction_along, 1.0);
  belt.webbing = linear_webbing(1e5);
  belt.slack = slack;
  wear_belt(model, harness_name, belt, 1e-9, 500);
  return model;
}

// A straight belt from a vehicle anchor to the puller, 1 m long, with no points.
inline Model straight_belt(double slack, const ForceLimiter& limiter) {
  Model model = belt_rig(Vec3::Constant(0.05), Vec3(0.5, 0.0, 0.0));
  HarnessBelt belt;
  belt.name = "strap";
  belt.first = vehicle_anchor(Vec3(-0.5, 0.0, 0.0));
  belt.first.limiter = limiter;
  belt.last = segment_anchor(1, Vec3::Zero());
  belt.webbing = linear_webbing(1e5);
  belt.slack = slack;
  wear_belt(model, "straight", belt, 0.001, 15);
  return model;
}

// Moves the puller to x = puller_x, runs a belt update and returns the tension at the first end.
inline double pulled_force(const Model& model, State& state, double puller_x) {
  set_free_position(model, state, 1, Vec3(puller_x, 0.0, 0.0));
  accept_harness_step(model, state, 1e-3);
  return state.harnesses[0].belts[0].end_force[0];
}

// Pulls the capstan rig's puller down 20 mm in 1 mm steps, the harness balanced after each.
inline void pull_capstan_down(const Model& model, State& state) {
  for (int step = 1; step <= 20; ++step) {
    set_free_position(model, state, 1, Vec3(0.05, 0.0, 0.5 + 1e-3 * step));
    double move = 0.0;
    rebalance_harness(model, state, 0, 500, 1e-10, move);
  }
}

// Webbing slipped through the belt's points, net at each point, summed.
inline double total_slip(const BeltWorkspace& work) {
  double slip = 0.0;
  for (const BeltVertexWorkspace& vertex : work.vertices) slip += std::abs(vertex.net_slip);
  return slip;
}

} // namespace cvs::test
