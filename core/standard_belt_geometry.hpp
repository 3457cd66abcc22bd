// The geometry of CVS/ATB's standard two-point belt (ATB BELTG; the model of the report's run
// R2049K): a belt from anchor A over one ellipsoid through its fixed point C to anchor B, lying in
// the plane of A, B and C. In that plane the ellipsoid's section is an ellipse (centre
// x_e = (n.C)/(n^T S^2 n) S^2 n for the plane's normal n and S the semi-axes); the belt leaves
// the anchors' straight lines at their tangent points and wraps the section's arc through C.
// When C faces an anchor (it lies outside the arc between the tangent points) the belt cannot
// wrap through it: the failure the report names for R2049K.
#pragma once

#include "core/spatial.hpp"

namespace cvs {

struct StandardBeltPath {
  bool wraps_fixed_point = false; // false: C lies outside the tangent points (the run must stop)
  Vec3 tangent_a = Vec3::Zero();  // where the belt from A meets the ellipsoid
  Vec3 tangent_b = Vec3::Zero();
  double arc_a = 0.0;             // along the section from C to tangent_a, m
  double arc_b = 0.0;
  double length_a = 0.0;          // arc_a + |A - tangent_a|
  double length_b = 0.0;
  // How far C lies inside the arc hidden from both anchors, as an angle on the section's unit
  // circle (x1/p1, x2/p2), rad: positive while the belt wraps through C, negative past the failure.
  double wrap_margin = 0.0;
};

// In the ellipsoid's own axes, from its centre; `fixed_point` on its surface, the anchors outside
// it and not in line with C. Throws std::invalid_argument when an anchor lies inside the section
// (ATB stops the run there, STOP 88/89) or the three points are in line.
StandardBeltPath standard_belt_path(const Vec3& semi_axes, const Vec3& anchor_a, const Vec3& anchor_b,
                                    const Vec3& fixed_point);

} // namespace cvs
