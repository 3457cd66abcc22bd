#include "core/standard_belt_forces.hpp"

#include "core/force_deflection_history.hpp"
#include "core/segment_point_loads.hpp"
#include "core/standard_belt_geometry.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace cvs {

namespace {

// Reference-axes position and velocity of a point fixed at `local` (m, from the CG, segment axes)
// of a segment, or of a vehicle point (reference_frame) at rest.
void place_point(const State& state, int segment, const Vec3& local, Vec3& position, Vec3& velocity) {
  if (segment == reference_frame) {
    position = local;
    velocity.setZero();
    return;
  }
  position = segment_point_position(state.segments[segment], local);
  velocity = segment_point_velocity(state.segments[segment], local);
}

// A reference-axes point in the ellipsoid's own axes, from its centre.
Vec3 in_ellipsoid_axes(const SegmentWorkspace& body, const Ellipsoid& ellipsoid, const Vec3& position) {
  return ellipsoid.orientation * (body.attitude * (position - body.position) - ellipsoid.center);
}

// The belt's path now; false (with the workspace's failure code set) if it has none.
bool find_path(const Model& model, const State& state, const StandardBelt& belt, StandardBeltWorkspace& work,
               StandardBeltPath& path) {
  const SegmentWorkspace& body = state.segments[belt.segment];
  const Ellipsoid& ellipsoid = model.segments[belt.segment].ellipsoids[belt.ellipsoid];
  Vec3 velocity;
  place_point(state, belt.anchor_a.segment, belt.anchor_a.position, work.anchor_point[0], velocity);
  place_point(state, belt.anchor_b.segment, belt.anchor_b.position, work.anchor_point[1], velocity);
  work.fixed_point_position = segment_point_position(body, ellipsoid.center + ellipsoid.orientation.transpose() * work.fixed_point);
  const Vec3 a = in_ellipsoid_axes(body, ellipsoid, work.anchor_point[0]);
  const Vec3 b = in_ellipsoid_axes(body, ellipsoid, work.anchor_point[1]);
  // Only a degenerate geometry throws; the message is rebuilt where the run stops.
  try {
    path = standard_belt_path(ellipsoid.semi_axes, a, b, work.fixed_point);
  } catch (const std::invalid_argument& error) {
    const std::string_view what = error.what();
    work.failure = what.find("anchor A") != std::string_view::npos   ? 2
                   : what.find("anchor B") != std::string_view::npos ? 3
                                                                     : 4;
    return false;
  }
  work.wrap_margin = path.wrap_margin;
  if (!path.wraps_fixed_point) {
    work.failure = 1;
    return false;
  }
  work.failure = 0;
  return true;
}

// Strains and side tensions from the side lengths.
void compute_forces(const StandardBelt& belt, StandardBeltWorkspace& work) {
  if (belt.friction && work.taken_up) {
    for (int side = 0; side < 2; ++side) {
      work.strain[side] = work.side_length[side] / work.side_reference[side] - 1.0;
      work.force[side] = contact_force(belt.webbing, work.history[side], work.strain[side]);
    }
    return;
  }
  // One strain over the whole belt (frictionless, or with friction while the slack lasts).
  const double strain = (work.side_length[0] + work.side_length[1]) / work.reference_length - 1.0;
  work.strain = {strain, strain};
  const double force = contact_force(belt.webbing, work.history[0], strain);
  work.force = {force, force};
}

} // namespace

void compute_standard_belts(const Model& model, State& state) {
  for (std::size_t b = 0; b < model.standard_belts.size(); ++b) {
    const StandardBelt& belt = model.standard_belts[b];
    StandardBeltWorkspace& work = state.standard_belts[b];
    // Not yet initialised (a state before initialize_standard_belts): no force.
    if (work.reference_length <= 0.0) continue;
    StandardBeltPath path;
    if (find_path(model, state, belt, work, path)) {
      const Ellipsoid& ellipsoid = model.segments[belt.segment].ellipsoids[belt.ellipsoid];
      work.tangent_local[0] = ellipsoid.center + ellipsoid.orientation.transpose() * path.tangent_a;
      work.tangent_local[1] = ellipsoid.center + ellipsoid.orientation.transpose() * path.tangent_b;
      work.side_length = {path.length_a, path.length_b};
      compute_forces(belt, work);
    }
    const SegmentWorkspace& body = state.segments[belt.segment];
    for (int side = 0; side < 2; ++side) work.tangent_point[side] = segment_point_position(body, work.tangent_local[side]);
  }
}

void apply_standard_belt_forces(const Model& model, State& state) {
  compute_standard_belts(model, state);
  for (std::size_t b = 0; b < model.standard_belts.size(); ++b) {
    const StandardBelt& belt = model.standard_belts[b];
    StandardBeltWorkspace& work = state.standard_belts[b];
    const StandardBelt::Anchor* anchors[2] = {&belt.anchor_a, &belt.anchor_b};
    for (int side = 0; side < 2; ++side) {
      if (work.force[side] <= 0.0) continue;
      Vec3 tangent, tangent_velocity, anchor, anchor_velocity;
      place_point(state, belt.segment, work.tangent_local[side], tangent, tangent_velocity);
      place_point(state, anchors[side]->segment, anchors[side]->position, anchor, anchor_velocity);
      const Vec3 line = anchor - tangent;
      const double length = line.norm();
      if (length <= 0.0) continue;
      // The side pulls the body at its tangent point towards its anchor, and the anchor back.
      const Vec3 pull = work.force[side] / length * line;
      add_point_force(state.segments[belt.segment], work.tangent_local[side], pull);
      state.dissipation_power -= pull.dot(tangent_velocity);
      if (anchors[side]->segment == reference_frame) continue;
      add_point_force(state.segments[anchors[side]->segment], anchors[side]->position, -pull);
      state.dissipation_power += pull.dot(anchor_velocity);
    }
  }
}

void initialize_standard_belts(const Model& model, State& state) {
  for (std::size_t b = 0; b < model.standard_belts.size(); ++b) {
    const StandardBelt& belt = model.standard_belts[b];
    StandardBeltWorkspace& work = state.standard_belts[b];
    StandardBeltPath path;
    if (!find_path(model, state, belt, work, path)) {
      const std::string reason = accept_standard_belt_step(model, state);
      throw std::runtime_error(reason.empty() ? "standard belt " + belt.name + ": no path at the start" : reason);
    }
    const double length = path.length_a + path.length_b;
    const double slack = belt.total_length >= 0.0 ? std::max(0.0, belt.total_length - length) : belt.slack;
    work.reference_length = length + slack;
    work.side_reference = {path.length_a * (1.0 + slack / length), path.length_b * (1.0 + slack / length)};
    work.taken_up = false;
  }
  compute_standard_belts(model, state);
}

std::string accept_standard_belt_step(const Model& model, State& state) {
  compute_standard_belts(model, state);
  for (std::size_t b = 0; b < model.standard_belts.size(); ++b) {
    const StandardBelt& belt = model.standard_belts[b];
    StandardBeltWorkspace& work = state.standard_belts[b];
    if (work.failure != 0) {
      const std::string& segment = model.segments[belt.segment].name;
      const char* what[] = {"",
                            "its fixed point on %s has fallen outside the tangent points (the failure of the report's run "
                            "R2049K, L2343: the standard belt cannot follow a three-point belt)",
                            "its anchor A lies inside the ellipsoid of %s",
                            "its anchor B lies inside the ellipsoid of %s",
                            "its anchors and its fixed point on %s are in line"};
      char detail[300], text[500];
      std::snprintf(detail, sizeof detail, what[work.failure], segment.c_str());
      std::snprintf(text, sizeof text, "standard belt %s: at t = %.4f s %s", belt.name.c_str(), state.time, detail);
      return text;
    }
    const ForceFunction* r = belt.has_energy_absorption ? &belt.energy_absorption : nullptr;
    const ForceFunction* g = belt.has_permanent_set ? &belt.permanent_set : nullptr;
    // With friction the sides part where the slack is taken up, each keeping the common strain.
    const double length = work.side_length[0] + work.side_length[1];
    if (belt.friction && !work.taken_up && length > work.reference_length) {
      work.taken_up = true;
      work.side_reference = {work.side_length[0] * work.reference_length / length,
                             work.side_length[1] * work.reference_length / length};
      work.history[1] = work.history[0];
    }
    const int sides = belt.friction && work.taken_up ? 2 : 1;
    for (int side = 0; side < sides; ++side)
      accept_step(work.history[side], belt.webbing, r, g, std::max(work.strain[side], 0.0));
  }
  return "";
}

} // namespace cvs
