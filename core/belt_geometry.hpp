// Geometry of belts on segment ellipsoids (ATB HBELT, HBPLAY): surface points, outward normals,
// the deepest point of a straight belt stretch inside an ellipsoid, and the frame of a belt point.
// Every function is pure and allocation-free.
#pragma once

#include "core/model.hpp"

namespace cvs {

// Sum of (q_i / a_i)^2 for the point in ellipsoid axes q: 1 on the surface, below 1 inside.
double ellipsoid_level(const Ellipsoid& ellipsoid, const Vec3& point_in_segment);

// The surface point on the ray from the ellipsoid's centre through the point (segment axes).
Vec3 project_onto_ellipsoid(const Ellipsoid& ellipsoid, const Vec3& point_in_segment);

// Unit outward normal of the ellipsoid's level surface through the point, segment axes.
Vec3 ellipsoid_outward_normal(const Ellipsoid& ellipsoid, const Vec3& point_in_segment);

// The point of the straight stretch from `from` to `to` (segment axes) where the ellipsoid's
// level is least, and that level (below 1: the stretch passes inside the ellipsoid).
struct DeepestChordPoint {
  Vec3 point = Vec3::Zero();
  double level = 0.0;
};
DeepestChordPoint deepest_chord_point(const Ellipsoid& ellipsoid, const Vec3& from, const Vec3& to);

// The frame of a belt point on a surface (ATB HBELT): e3 the outward normal, e1 = t x e3 across
// the belt (t = u_in + u_out, the belt's direction through the point), e2 = e3 x e1 along it.
// u_in runs from the previous point to this one, u_out from this one to the next.
struct BeltPointFrame {
  Vec3 across = Vec3::UnitX(); // e1
  Vec3 along = Vec3::UnitY();  // e2
  Vec3 normal = Vec3::UnitZ(); // e3
};
BeltPointFrame belt_point_frame(const Vec3& outward_normal, const Vec3& u_in, const Vec3& u_out);

// The belt's force on a point, F = T_out u_out - T_in u_in, limited by friction in its frame:
// |F . e1| <= mu_across N and |F . e2| <= mu_along N with N = max(0, -F . e3) (the belt cannot
// pull the surface outward, so a positive normal part is dropped).
Vec3 friction_limited_point_force(const BeltPointFrame& frame, const Vec3& force, double friction_along,
                                  double friction_across);

// A tie's force on its segment from the belts' summed pull: the normal part whole (the tie is
// held on its surface), the tangential part within friction. One coefficient: the circular cone
// |F_t| <= mu N. ATB's two (`directional`): the components clipped as at a belt point, in the frame
// of the belt pulling hardest, `strongest` (an ATB end point takes its frame from its belt line).
Vec3 tie_friction_limited_force(const TiePoint& tie, const Vec3& outward_normal, const Vec3& pull, const Vec3& strongest);

// What of that pull friction does not hold: the tangential excess that slides the tie (zero while
// it holds), pull minus tie_friction_limited_force.
Vec3 tie_friction_excess(const TiePoint& tie, const Vec3& outward_normal, const Vec3& pull, const Vec3& strongest);

} // namespace cvs
