#include "core/kinematic_frames.hpp"

#include <algorithm>
#include <cmath>

namespace cvs {

namespace {
std::array<double, 3> as_array(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
std::array<double, 9> as_array(const Mat3& m) {
  return {m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2)};
}
} // namespace

double round_up_to_1_2_5(double value) {
  const double decade = std::pow(10.0, std::floor(std::log10(value)));
  for (const double mantissa : {1.0, 2.0, 5.0})
    if (mantissa * decade >= value * (1.0 - 1e-9)) return mantissa * decade;
  return 10.0 * decade;
}

double kinematic_frame_interval(double end_time, double output_interval) {
  const double interval = round_up_to_1_2_5(std::max(end_time / 100.0, output_interval));
  // A whole number of output intervals.
  const double samples = std::max(1.0, std::round(interval / output_interval));
  return samples * output_interval;
}

Kinematics describe_kinematics(const Model& model) {
  Kinematics kinematics;
  for (std::size_t s = 0; s < model.segments.size(); ++s) {
    const Segment& segment = model.segments[s];
    kinematics.segments.push_back(segment.name);
    for (const Ellipsoid& ellipsoid : segment.ellipsoids)
      kinematics.ellipsoids.push_back(
          {static_cast<int>(s), as_array(ellipsoid.semi_axes), as_array(ellipsoid.center), as_array(ellipsoid.orientation)});
  }
  for (const Plane& plane : model.planes) {
    kinematics.planes.push_back(plane.name);
    const Vec3* corners[] = {&plane.corner_1, &plane.corner_2, &plane.corner_3};
    std::array<double, 9> flat{};
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) flat[3 * c + k] = (*corners[c])[k];
    kinematics.plane_corners.push_back(flat);
  }
  for (const Harness& harness : model.harnesses)
    for (const HarnessBelt& belt : harness.belts) kinematics.belts.push_back(belt.name);
  for (const StandardBelt& belt : model.standard_belts) kinematics.belts.push_back(belt.name);
  // Air bags move and grow (in the frames); their reaction panels are fixed in the vehicle.
  for (const Airbag& bag : model.airbags) {
    kinematics.airbags.push_back(bag.name);
    for (const AirbagContact& contact : bag.contacts)
      if (contact.target == AirbagContact::Target::panel)
        kinematics.ellipsoids.push_back(
            {-1, as_array(contact.panel_semi_axes), as_array(contact.panel_center), as_array(contact.panel_axes)});
  }
  return kinematics;
}

void record_kinematic_frame(const Model& model, const State& state, double time, Kinematics& kinematics) {
  KinematicFrame frame;
  frame.time = time;
  for (const SegmentWorkspace& segment : state.segments) {
    frame.positions.push_back(as_array(segment.position));
    frame.attitudes.push_back(as_array(segment.attitude));
  }
  for (std::size_t h = 0; h < model.harnesses.size(); ++h)
    for (const BeltWorkspace& belt : state.harnesses[h].belts) {
      std::vector<std::array<double, 3>> vertices;
      for (const int v : belt.play) vertices.push_back(as_array(belt.vertices[v].position));
      frame.belts.push_back(std::move(vertices));
    }
  // A standard belt as anchor A, its tangent point, the fixed point, B's tangent point, anchor B
  // (as its workspace last found them).
  for (const StandardBeltWorkspace& belt : state.standard_belts)
    frame.belts.push_back({as_array(belt.anchor_point[0]), as_array(belt.tangent_point[0]), as_array(belt.fixed_point_position),
                           as_array(belt.tangent_point[1]), as_array(belt.anchor_point[1])});
  for (std::size_t b = 0; b < model.airbags.size(); ++b) {
    const AirbagWorkspace& bag = state.airbags[b];
    frame.airbags.push_back({-1, as_array(bag.semi_axes), as_array(bag.center), as_array(bag.orientation)});
  }
  kinematics.frames.push_back(std::move(frame));
}

} // namespace cvs
