#include "core/ellipsoid_pair_geometry.hpp"

#include <Eigen/Cholesky>

#include <cmath>

namespace cvs {

namespace {

Mat3 shape_matrix(const Mat3& axes, const Vec3& semi_axes) {
  // S = R^T diag(a^2) R with R's rows the ellipsoid axes in reference coordinates.
  return axes.transpose() * semi_axes.cwiseProduct(semi_axes).asDiagonal() * axes;
}

double contact_function(const Mat3& shape_a, const Mat3& shape_b, const Vec3& offset, double l) {
  const Mat3 combined = (1.0 - l) * shape_a + l * shape_b;
  return l * (1.0 - l) * offset.dot(combined.llt().solve(offset));
}

} // namespace

EllipsoidPairDeflection ellipsoid_pair_deflection(const Vec3& centre_a, const Mat3& axes_a, const Vec3& semi_axes_a,
                                                  const Vec3& centre_b, const Mat3& axes_b, const Vec3& semi_axes_b) {
  EllipsoidPairDeflection result;
  const Vec3 offset = centre_b - centre_a;
  const double distance = offset.norm();
  const Mat3 shape_a = shape_matrix(axes_a, semi_axes_a), shape_b = shape_matrix(axes_b, semi_axes_b);
  if (distance == 0.0) {
    result.deflection = semi_axes_a.minCoeff() + semi_axes_b.minCoeff();
    result.point = centre_a;
    result.scale = 0.0;
    return result;
  }
  // The contact function is concave in l: golden-section search for its maximum.
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  double low = 0.0, high = 1.0;
  double left = high - golden * (high - low), right = low + golden * (high - low);
  double f_left = contact_function(shape_a, shape_b, offset, left), f_right = contact_function(shape_a, shape_b, offset, right);
  for (int i = 0; i < 80 && high - low > 1e-13; ++i) {
    if (f_left < f_right) {
      low = left;
      left = right;
      f_left = f_right;
      right = low + golden * (high - low);
      f_right = contact_function(shape_a, shape_b, offset, right);
    } else {
      high = right;
      right = left;
      f_right = f_left;
      left = high - golden * (high - low);
      f_left = contact_function(shape_a, shape_b, offset, left);
    }
  }
  const double l = 0.5 * (low + high);
  const Mat3 combined = (1.0 - l) * shape_a + l * shape_b;
  const Vec3 gradient = combined.llt().solve(offset);
  result.scale = std::sqrt(std::max(0.0, l * (1.0 - l) * offset.dot(gradient)));
  result.deflection = (1.0 / result.scale - 1.0) * distance;
  // The touching point of the scaled ellipsoids: c_a + (1 - l) S_a [..]^-1 r.
  result.point = centre_a + (1.0 - l) * (shape_a * gradient);
  result.normal = gradient.normalized();
  return result;
}

} // namespace cvs
