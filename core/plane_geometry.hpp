// Finite parallelogram planes and the deflection of an ellipsoid into one (report cards D.2;
// ATB INPUT_PLANES, PLELP): the geometry of a segment-plane contact, without its forces.
#pragma once

#include "core/model.hpp"

#include <Eigen/Geometry>

namespace cvs {

// A plane from three corners P1, P2, P3: normal n = (P2 - P1) x (P3 - P1) / |...|, pointing to
// the side the bodies come from; edges P1P2 and P1P3 span the parallelogram. u1 is the in-plane
// normal to P1P3 towards P2, u2 the in-plane normal to P1P2 towards P3; a point s lies on the
// plane's face when 0 < (s - P1).u_i <= width_i.
struct PlaneGeometry {
  Vec3 origin = Vec3::Zero();  // P1
  Vec3 normal = Vec3::UnitZ();
  Vec3 edge_normal_1 = Vec3::UnitX();
  Vec3 edge_normal_2 = Vec3::UnitY();
  double width_1 = 0.0;
  double width_2 = 0.0;
};

// Throws std::invalid_argument for collinear points.
PlaneGeometry plane_from_points(const Vec3& p1, const Vec3& p2, const Vec3& p3);

// Whether `point` (projected onto the plane) lies on its face: 0 < (s - P1).u_i <= width_i.
bool face_contains(const PlaneGeometry& plane, const Vec3& point);

struct EllipsoidPlaneDeflection {
  // Signed penetration of the ellipsoid's support point behind the plane, m: delta = beta + h with
  // h = sqrt(n_e^T A^-1 n_e) the support distance and beta = -n.(c - P1) (ATB PLELP).
  double deflection = 0.0;
  // The contact point: from the deepest point towards the contact ellipse's centre by the force
  // function's factor rho: r = -(A^-1 n_e / h)(1 - rho delta / h) from the ellipsoid centre.
  Vec3 point = Vec3::Zero();            // reference axes
  Vec3 point_in_segment = Vec3::Zero(); // from the segment CG, segment axes
  bool centre_through_plane = false;    // |beta| >= h: the whole ellipsoid is past the plane
  bool on_face = false;                 // the contact point falls inside the parallelogram
  // Positive exactly while in contact and continuous in the state, for root finding: the least
  // of the deflection, the contact point's distance inside the face's edges, and h - |beta|, m.
  double contact_measure = 0.0;
  bool in_contact() const { return deflection > 0.0 && !centre_through_plane && on_face; }
};

// Deflection of `ellipsoid` of a segment at `attitude` (rows: segment axes in reference axes)
// and CG `position` into the plane.
EllipsoidPlaneDeflection ellipsoid_plane_deflection(const PlaneGeometry& plane, const Ellipsoid& ellipsoid,
                                                    const Mat3& attitude, const Vec3& position,
                                                    double contact_point_factor);

} // namespace cvs
