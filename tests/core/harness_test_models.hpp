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

} // namespace cvs::test
