#include "core/belt_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace cvs {

namespace {

// The point in the ellipsoid's axes, each coordinate divided by its semi-axis.
Vec3 scaled_ellipsoid_coordinates(const Ellipsoid& ellipsoid, const Vec3& point_in_segment) {
  return (ellipsoid.orientation * (point_in_segment - ellipsoid.center)).cwiseQuotient(ellipsoid.semi_axes);
}

} // namespace

double ellipsoid_level(const Ellipsoid& ellipsoid, const Vec3& point_in_segment) {
  return scaled_ellipsoid_coordinates(ellipsoid, point_in_segment).squaredNorm();
}

Vec3 project_onto_ellipsoid(const Ellipsoid& ellipsoid, const Vec3& point_in_segment) {
  const Vec3 from_center = point_in_segment - ellipsoid.center;
  const double level = ellipsoid_level(ellipsoid, point_in_segment);
  if (level <= 0.0) {
    // The centre itself: the end of the first semi-axis.
    return ellipsoid.center + ellipsoid.orientation.transpose() * Vec3(ellipsoid.semi_axes.x(), 0.0, 0.0);
  }
  return ellipsoid.center + from_center / std::sqrt(level);
}

Vec3 ellipsoid_outward_normal(const Ellipsoid& ellipsoid, const Vec3& point_in_segment) {
  const Vec3 scaled = scaled_ellipsoid_coordinates(ellipsoid, point_in_segment);
  const Vec3 gradient = ellipsoid.orientation.transpose() * scaled.cwiseQuotient(ellipsoid.semi_axes);
  const double norm = gradient.norm();
  return norm > 0.0 ? Vec3(gradient / norm) : Vec3(ellipsoid.orientation.row(0).transpose());
}

DeepestChordPoint deepest_chord_point(const Ellipsoid& ellipsoid, const Vec3& from, const Vec3& to) {
  // The level along the stretch is |w0 + t (w1 - w0)|^2 in scaled coordinates: least at
  // t = -w0 . d / |d|^2, kept within the stretch.
  const Vec3 w0 = scaled_ellipsoid_coordinates(ellipsoid, from);
  const Vec3 d = scaled_ellipsoid_coordinates(ellipsoid, to) - w0;
  const double d2 = d.squaredNorm();
  const double t = d2 > 0.0 ? std::clamp(-w0.dot(d) / d2, 0.0, 1.0) : 0.0;
  return {from + t * (to - from), (w0 + t * d).squaredNorm()};
}

BeltPointFrame belt_point_frame(const Vec3& outward_normal, const Vec3& u_in, const Vec3& u_out) {
  BeltPointFrame frame;
  frame.normal = outward_normal;
  Vec3 across = (u_in + u_out).cross(outward_normal);
  if (across.norm() < 1e-12) {
    // The belt runs along the normal (or doubles back): any direction in the surface.
    across = outward_normal.unitOrthogonal();
  }
  frame.across = across.normalized();
  frame.along = frame.normal.cross(frame.across);
  return frame;
}

Vec3 friction_limited_point_force(const BeltPointFrame& frame, const Vec3& force, double friction_along,
                                  double friction_across) {
  const double normal_part = std::min(force.dot(frame.normal), 0.0);
  const double pressing = -normal_part;
  const double across = std::clamp(force.dot(frame.across), -friction_across * pressing, friction_across * pressing);
  const double along = std::clamp(force.dot(frame.along), -friction_along * pressing, friction_along * pressing);
  return across * frame.across + along * frame.along + normal_part * frame.normal;
}

Vec3 tie_friction_limited_force(const TiePoint& tie, const Vec3& outward_normal, const Vec3& pull, const Vec3& strongest) {
  const double normal_pull = pull.dot(outward_normal);
  const double pressing = std::max(0.0, -normal_pull);
  if (tie.directional) {
    // A belt point's clipping, with the outward normal pull kept (the tie is held on its surface).
    const BeltPointFrame frame = belt_point_frame(outward_normal, strongest, Vec3::Zero());
    return friction_limited_point_force(frame, pull, tie.friction_along, tie.friction_across) +
           std::max(0.0, normal_pull) * outward_normal;
  }
  const Vec3 tangential = pull - normal_pull * outward_normal;
  const double limit = tie.friction * pressing;
  const double magnitude = tangential.norm();
  return normal_pull * outward_normal + (magnitude > limit ? Vec3(tangential * (limit / magnitude)) : tangential);
}

Vec3 tie_friction_excess(const TiePoint& tie, const Vec3& outward_normal, const Vec3& pull, const Vec3& strongest) {
  const double normal_pull = pull.dot(outward_normal);
  const double pressing = std::max(0.0, -normal_pull);
  if (tie.directional) return pull - tie_friction_limited_force(tie, outward_normal, pull, strongest);
  const Vec3 tangential = pull - normal_pull * outward_normal;
  const double limit = tie.friction * pressing;
  const double magnitude = tangential.norm();
  if (magnitude <= limit || magnitude <= 0.0) return Vec3::Zero();
  return tangential * (1.0 - limit / magnitude);
}

} // namespace cvs
