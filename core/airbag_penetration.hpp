// How far a plane or an ellipsoid (a hemisphere is a sphere) presses into an ellipsoidal air bag:
// depth, the volume of the body inside the undeformed bag and the contact area, by CVS/ATB's
// spherical-lens approximation (ATB V.3 subroutine BGG, the block "estimates of volume and area
// based on radii of curvature and penetration"): in each of the bag's two principal planes at its
// deepest point, two circles of the bag's and the body's radii of curvature overlap by the depth;
// the lens volume is the mean of the two planes' and the area is pi times the product of the two
// half-chords. The formulas are stated in core/airbag_penetration.cpp; their error against exact
// volumes is measured in tests/core/airbag_penetration_test.cpp (exact for a spherical bag against
// a plane and for equal radii; a large overestimate when the body is more curved than the bag,
// which LensFormula::two_spheres avoids).
// Allocation-free: fixed-size types only, for use inside the integrator's right-hand side.
#pragma once

#include "core/model.hpp"

namespace cvs {

// An ellipsoid placed in the reference frame: centre, rows-are-axes orientation, semi-axes (m).
struct PlacedEllipsoid {
  Vec3 center = Vec3::Zero();
  Mat3 axes = Mat3::Identity();
  Vec3 semi_axes = Vec3::Zero();
};

// A segment's `ellipsoid` placed where the segment is (CG `position`, `attitude` rows: segment
// axes in reference axes).
inline PlacedEllipsoid placed_ellipsoid(const Ellipsoid& ellipsoid, const Vec3& position, const Mat3& attitude) {
  return {position + attitude.transpose() * ellipsoid.center, ellipsoid.orientation * attitude, ellipsoid.semi_axes};
}

struct BagPenetration {
  double depth = 0.0;              // m, along `direction`; <= 0: not in contact (volume, area 0),
                                   // then minus the gap between bag and body
  double volume = 0.0;             // m^3, of the body inside the undeformed bag
  double area = 0.0;               // m^2, contact area pi alpha_1 alpha_2
  Vec3 direction = Vec3::UnitZ();  // unit, from the body's deepest point to the bag's: the
                                   // pressure pushes the bag along -direction, the body along +direction
  Vec3 bag_point = Vec3::Zero();   // the bag's surface point deepest in the body, reference axes
  Vec3 body_point = Vec3::Zero();  // the body's surface point deepest in the bag
  Vec3 radii_bag = Vec3::Zero();   // m, the bag's principal radii of curvature at bag_point, the
                                   // smaller first ([2] unused); the lens uses max(radius, depth)
  Vec3 radii_body = Vec3::Zero();  // m, the body's normal radii in the same planes (infinity for a plane)
  bool in_contact() const { return depth > 0.0; }
};

// LensFormula (core/model.hpp) chooses the lens volume of each principal plane.

// A half-space bounded by the plane through `point` with unit `normal` pointing out of the solid
// (towards the bag).
BagPenetration plane_bag_penetration(const PlacedEllipsoid& bag, const Vec3& point, const Vec3& normal,
                                     LensFormula formula = LensFormula::atb);

// An ellipsoidal body against the bag.
BagPenetration ellipsoid_bag_penetration(const PlacedEllipsoid& bag, const PlacedEllipsoid& body,
                                         LensFormula formula = LensFormula::atb);

// The exact volume of an ellipsoid's cap cut off by a plane at `depth` below its surface along
// the unit `normal` direction (outward at the cap), for verification: pi abc h^2 (3 - h) / 3 in
// the ellipsoid's affine image of the unit sphere, h the depth there.
double exact_ellipsoid_cap_volume(const PlacedEllipsoid& ellipsoid, const Vec3& normal, double depth);

// The volume of an ellipsoid, 4/3 pi a b c (m^3): the report's 10, 10, 15 in bag holds 6283 in^3.
double ellipsoid_volume(const Vec3& semi_axes);

// A reaction panel's ellipsoid, fixed in the vehicle.
inline PlacedEllipsoid placed_panel(const AirbagContact& contact) {
  return {contact.panel_center, contact.panel_axes, contact.panel_semi_axes};
}

// Where the full bag's centre starts: out from the deployment point along its x axis (an
// inflating bag), or its given centre; its -x end, the tie spring's anchor, lies a behind it.
inline Vec3 full_bag_start_center(const Airbag& bag) {
  return bag.inflating ? Vec3(bag.deployment_point + bag.semi_axes.x() * bag.orientation.row(0).transpose()) : bag.center;
}
inline Vec3 tie_anchor(const Airbag& bag) {
  return full_bag_start_center(bag) - bag.semi_axes.x() * bag.orientation.row(0).transpose();
}

// The part of `penetration_volume` that compresses the bag's gas: all of it, unless an effect
// (Airbag::penetration_term, e.g. liner voids) takes some up.
inline double gas_compressing_volume(const Airbag& bag, double penetration_volume, double full_volume) {
  return bag.penetration_term.compressing
             ? bag.penetration_term.compressing(bag.penetration_term.parameters, penetration_volume, full_volume)
             : penetration_volume;
}

// One principal plane of the spherical lens: circles of the bag's radius (clamped to >= depth,
// as ATB does) and the body's (+infinity for a plane) whose outlines overlap by `depth`.
struct LensSection {
  double volume = 0.0;      // m^3, the lens this plane's circles imply as spheres
  double half_chord = 0.0;  // m, alpha
};
LensSection spherical_lens(double bag_radius, double body_radius, double depth, LensFormula formula = LensFormula::atb);

} // namespace cvs
