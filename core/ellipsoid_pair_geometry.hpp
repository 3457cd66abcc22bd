// The overlap of two ellipsoids (segment-segment contact, ATB SEGSEG) by the Perram-Wertheim
// contact function (J. W. Perram, M. S. Wertheim, J. Comput. Phys. 58 (1985) 409):
// F = max over l in [0, 1] of l (1 - l) r^T [(1 - l) S_a + l S_b]^-1 r, with r = c_b - c_a and
// S = R diag(a^2) R^T each ellipsoid's shape. Scaled about their centres by s = sqrt(F) the two
// just touch; they overlap when s < 1, by the deflection (1/s - 1)|r| along the line of centres
// (the depth of two spheres' overlap exactly; ATB writes delta = (1/TB - 1)|r|).
#pragma once

#include "core/model.hpp"

#include <Eigen/Geometry>

namespace cvs {

struct EllipsoidPairDeflection {
  double deflection = 0.0;       // m; negative when apart
  Vec3 point = Vec3::Zero();     // the touching point of the scaled ellipsoids, reference axes
  Vec3 normal = Vec3::UnitX();   // unit, from ellipsoid a towards b at the contact
  double scale = 1.0;            // s = sqrt(F)
  bool in_contact() const { return deflection > 0.0; }
};

// Ellipsoids given by their centres (reference axes) and rows-are-axes orientations against the
// reference (ellipsoid orientation times segment attitude).
EllipsoidPairDeflection ellipsoid_pair_deflection(const Vec3& centre_a, const Mat3& axes_a, const Vec3& semi_axes_a,
                                                  const Vec3& centre_b, const Mat3& axes_b, const Vec3& semi_axes_b);

} // namespace cvs
