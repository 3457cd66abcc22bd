// The penetration of a plane or an ellipsoid into an ellipsoidal air bag (ATB V.3, Rev. 12/15/2002:
// subroutines BGG, which AIRBGG calls once per reaction panel and once per contacting segment,
// and EDEPTH for the points of maximum penetration).
//
// Deepest points. ATB's EDEPTH solves by Newton for the pair of surface points x_a (bag) and x_b
// (body) whose connecting segment is normal to both surfaces, each point inside the other body.
// The same pair is found here as the direction d minimising the overlap of the two bodies'
// projections on d,
//   f(d) = h_bag(d) + h_body(-d),  h(u) = c.u + sqrt(u^T S u) an ellipsoid's support function,
//   S = axes^T diag(semi_axes^2) axes,
// over unit d (the support function of the Minkowski difference bag - body: its minimum is the
// penetration depth, the least translation that separates them; negative, minus the gap, when
// apart). At the minimum the support points x_a = c_a + S_a d / |d|_Sa and x_b = c_b - S_b d / |d|_Sb
// satisfy x_a - x_b = f d: EDEPTH's common normal. Newton's method on the sphere starts from the
// Perram-Wertheim contact normal (core/ellipsoid_pair_geometry.hpp), as EDEPTH starts from the
// INTERS contact point, and finds the local minimum next to it. For a plane, d = -normal.
//
// Radii of curvature. The Hessian of a support function restricted to the plane normal to u is
// the tensor of the surface's radii of curvature at the point with normal u (the inverse of its
// shape operator; for an ellipsoid S/q - (S u)(S u)^T/q^3 with q = sqrt(u^T S u): at the end of
// semi-axis c, a^2/c and b^2/c). The bag's principal radii are its eigenvalues, the principal
// planes its eigenvectors; the body's normal radius in each of these planes comes from Euler's
// formula, 1/R = t^T W t, with W the inverse of the body's tensor (a sphere: its radius; a plane:
// infinity). ATB evaluates both radii (RCRT) in the two planes through the penetration line of
// the orthonormal frame ORTHO builds around it (neither routine's text was available); taking the
// bag's principal planes makes the result independent of that frame.
//
// The lens, per plane (BGG, the block after "estimates of volume and area based on radii of
// curvature and penetration"), with h the depth, R_a = max(bag radius, h) (ATB: IF PP > RA,
// RA = PP), R_b the body's radius and v = h / (R_a + R_b):
//  (i) R_b > R_a (the body flatter than the bag; a plane): the exact intersection of two spheres
//    whose centres are d = R_a + R_b - h apart, two caps on their common chord circle:
//    h_a = h (2 R_b - h) / (2 d), h_b = h (2 R_a - h) / (2 d),
//    V = pi [h_a^2 (R_a - h_a/3) + h_b^2 (R_b - h_b/3)], alpha^2 = h_a (2 R_a - h_a).
//    (ATB writes beta = (R_a^2 - R_b^2 + d^2)/(2 d), alpha = sqrt(R_a^2 - beta^2), relative cap
//    heights 1 - beta/R_a and (h + beta - R_a)/R_b, the same caps.) Here h_b and R_b h_b are
//    computed with 1/R_b so that the plane, R_b = infinity, gives the bag sphere's cap exactly:
//    V = pi h^2 (R_a - h/3), alpha^2 = 2 R_a h - h^2.
//  (ii) R_a >= R_b: caps of the same relative height v on both circles, less a correction:
//    V = pi [(R_a^3 + R_b^3) v^2 (1 - v/3) - alpha r^2 (pi - 2 (asin(1 - v) + (1 - v) alpha / m))],
//    r = (R_a - R_b)/2, m = (R_a + R_b)/2, alpha = m sqrt(v (2 - v)).
//    Exact for R_a = R_b (both branches agree there); otherwise larger than the two spheres'
//    intersection: +50 % (volume) and +39 % (area) at 0.5 in for R_a = 10 in, R_b = 3.25 in.
//    For the report's hemispheres along the bag's minor semi-axis at 0.5 to 3 in the lens volume
//    is 2.2 to 2.7 times (6.5 in) and 1.9 to 2.1 times (8 in) the exact sphere-ellipsoid
//    intersection, where (i) in both planes stays within 0.4 % (tests). The report (Section 4.3)
//    finds CVS's bag force too high, "primarily because the volume change calculated by the
//    model is too large".
// Volume = mean of the two planes' V; area = pi alpha_1 alpha_2.
// LensFormula::two_spheres applies (i) in both cases; when the body's circle lies wholly inside
// the bag's (R_b < R_a and h >= 2 R_b) its lens is that whole sphere, 4/3 pi R_b^3, alpha = 0.
#include "core/airbag_penetration.hpp"

#include "core/ellipsoid_pair_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace cvs {

namespace {

using Mat2 = Eigen::Matrix2d;
using Vec2 = Eigen::Vector2d;
using TangentBasis = Eigen::Matrix<double, 3, 2>;

constexpr double infinity = std::numeric_limits<double>::infinity();

// S = axes^T diag(semi_axes^2) axes, the matrix of the support function sqrt(u^T S u).
Mat3 shape_matrix(const PlacedEllipsoid& ellipsoid) {
  return ellipsoid.axes.transpose() * ellipsoid.semi_axes.cwiseProduct(ellipsoid.semi_axes).asDiagonal() *
         ellipsoid.axes;
}

// An ellipsoid's support in the unit direction u: the surface point with outward normal u (from
// the centre), its distance along u and the Hessian of the support function.
struct Support {
  Vec3 offset = Vec3::Zero();
  double extent = 0.0;
  Mat3 hessian = Mat3::Zero();
};

Support support(const Mat3& shape, const Vec3& u) {
  Support result;
  const Vec3 shape_u = shape * u;
  result.extent = std::sqrt(u.dot(shape_u));
  result.offset = shape_u / result.extent;
  result.hessian = shape / result.extent - shape_u * shape_u.transpose() / (result.extent * result.extent * result.extent);
  return result;
}

// Two unit vectors completing the unit d to a right-handed orthonormal frame.
TangentBasis tangent_basis(const Vec3& d) {
  Eigen::Index least = 0;
  d.cwiseAbs().minCoeff(&least);
  const Vec3 first = d.cross(Vec3::Unit(least)).normalized();
  TangentBasis basis;
  basis.col(0) = first;
  basis.col(1) = d.cross(first);
  return basis;
}

// The 2x2 tensor of radii of curvature, in the tangent basis.
Mat2 radius_tensor(const Support& s, const TangentBasis& basis) {
  const Mat2 tensor = basis.transpose() * s.hessian * basis;
  return 0.5 * (tensor + tensor.transpose());
}

// Eigen-decomposition of a symmetric 2x2 tensor: eigenvalues ascending, unit eigenvectors as columns.
void symmetric_eigen(const Mat2& tensor, Vec2& values, Mat2& vectors) {
  const double mean = 0.5 * (tensor(0, 0) + tensor(1, 1));
  const double half_difference = 0.5 * (tensor(0, 0) - tensor(1, 1));
  const double root = std::hypot(half_difference, tensor(0, 1));
  values << mean - root, mean + root;
  // The larger eigenvalue's direction makes the angle 1/2 atan2(2 t01, t00 - t11) with the first axis.
  const double angle = 0.5 * std::atan2(2.0 * tensor(0, 1), tensor(0, 0) - tensor(1, 1));
  const double c = std::cos(angle), s = std::sin(angle);
  vectors << -s, c, c, s;
}

// The bag's principal radii and planes, the body's normal radii in them (from its curvature
// tensor, the inverse of its radius tensor: zero for a plane) and the lens.
void evaluate_lens(BagPenetration& result, const Mat2& bag_radii, const Mat2& body_curvature, LensFormula formula) {
  Vec2 principal_radii;
  Mat2 principal_directions;
  symmetric_eigen(bag_radii, principal_radii, principal_directions);
  double volume_sum = 0.0, area = std::numbers::pi;
  for (int plane = 0; plane < 2; ++plane) {
    const Vec2 t = principal_directions.col(plane);
    const double body_curvature_in_plane = t.dot(body_curvature * t);
    result.radii_bag[plane] = principal_radii[plane];
    result.radii_body[plane] = body_curvature_in_plane > 0.0 ? 1.0 / body_curvature_in_plane : infinity;
    const LensSection section = spherical_lens(result.radii_bag[plane], result.radii_body[plane], result.depth, formula);
    volume_sum += section.volume;
    area *= section.half_chord;
  }
  result.radii_bag[2] = result.radii_body[2] = 0.0;
  if (result.in_contact()) {
    result.volume = 0.5 * volume_sum;
    result.area = area;
  }
}

} // namespace

LensSection spherical_lens(double bag_radius, double body_radius, double depth, LensFormula formula) {
  LensSection lens;
  if (!(depth > 0.0)) return lens;
  const double pi = std::numbers::pi;
  const double h = depth;
  const double radius_a = std::max(bag_radius, h);
  const double radius_b = body_radius;
  if (radius_b > radius_a || formula == LensFormula::two_spheres) {
    // Two spheres d = R_a + R_b - h apart, in terms of the body's curvature k = 1/R_b (0 for a
    // plane): h_a = h (2 - h k) / (2 (1 + (R_a - h) k)), R_b h_b = h (2 R_a - h) / (2 (1 + (R_a - h) k)).
    const double curvature_b = 1.0 / radius_b;
    const double denominator = 2.0 * (1.0 + (radius_a - h) * curvature_b);
    const double cap_a = h * (2.0 - h * curvature_b) / denominator;
    if (cap_a <= 0.0) {
      // The body's sphere wholly inside the bag's.
      lens.volume = 4.0 / 3.0 * pi * radius_b * radius_b * radius_b;
      return lens;
    }
    const double radius_times_cap_b = h * (2.0 * radius_a - h) / denominator;
    const double cap_b = radius_times_cap_b * curvature_b;
    lens.volume = pi * (cap_a * cap_a * (radius_a - cap_a / 3.0) + cap_b * radius_times_cap_b - cap_b * cap_b * cap_b / 3.0);
    lens.half_chord = std::sqrt(std::max(0.0, cap_a * (2.0 * radius_a - cap_a)));
    return lens;
  }
  // Caps of equal relative height v, less ATB's correction for the unequal radii.
  const double half_difference = 0.5 * (radius_a - radius_b);
  const double mean_radius = 0.5 * (radius_a + radius_b);
  const double v = h / (radius_a + radius_b);
  const double alpha = mean_radius * std::sqrt(v * (2.0 - v));
  const double caps = (radius_a * radius_a * radius_a + radius_b * radius_b * radius_b) * v * v * (1.0 - v / 3.0);
  const double correction = alpha * half_difference * half_difference *
                            (pi - 2.0 * (std::asin(1.0 - v) + (1.0 - v) * alpha / mean_radius));
  lens.volume = pi * (caps - correction);
  lens.half_chord = alpha;
  return lens;
}

BagPenetration plane_bag_penetration(const PlacedEllipsoid& bag, const Vec3& point, const Vec3& normal, LensFormula formula) {
  BagPenetration result;
  // The bag's support point along -normal, its depth below the plane and its foot on the plane.
  const Vec3 d = -normal;
  const TangentBasis basis = tangent_basis(d);
  const Support bag_support = support(shape_matrix(bag), d);
  result.direction = d;
  result.bag_point = bag.center + bag_support.offset;
  result.depth = normal.dot(point - result.bag_point);
  result.body_point = result.bag_point + result.depth * normal;
  evaluate_lens(result, radius_tensor(bag_support, basis), Mat2::Zero(), formula);
  return result;
}

BagPenetration ellipsoid_bag_penetration(const PlacedEllipsoid& bag, const PlacedEllipsoid& body, LensFormula formula) {
  const Mat3 shape_bag = shape_matrix(bag), shape_body = shape_matrix(body);
  const Vec3 centre_offset = bag.center - body.center;
  const double length_scale = bag.semi_axes.maxCoeff() + body.semi_axes.maxCoeff() + centre_offset.norm();
  // The overlap of the projections on the unit d: f(d) = (c_bag - c_body).d + |d|_Sbag + |d|_Sbody.
  const auto overlap = [&](const Vec3& u) {
    return centre_offset.dot(u) + std::sqrt(u.dot(shape_bag * u)) + std::sqrt(u.dot(shape_body * u));
  };
  // Start from the Perram-Wertheim normal, from the bag towards the body.
  Vec3 d = ellipsoid_pair_deflection(bag.center, bag.axes, bag.semi_axes, body.center, body.axes, body.semi_axes).normal;
  // Newton's method on the unit sphere with a backtracking line search on f.
  for (int iteration = 0; iteration < 100; ++iteration) {
    const Support bag_support = support(shape_bag, d), body_support = support(shape_body, d);
    const Vec3 gradient = centre_offset + bag_support.offset + body_support.offset;
    const TangentBasis basis = tangent_basis(d);
    const Vec2 tangential_gradient = basis.transpose() * gradient;
    if (tangential_gradient.norm() <= 1e-14 * length_scale) break;
    // The Riemannian Hessian: the tangential Hessian less f times the identity; shifted to be
    // positive definite away from a minimum.
    const double value = d.dot(gradient);
    Mat2 hessian = radius_tensor(bag_support, basis) + radius_tensor(body_support, basis) - value * Mat2::Identity();
    Vec2 eigenvalues;
    Mat2 eigenvectors;
    symmetric_eigen(hessian, eigenvalues, eigenvectors);
    if (eigenvalues[0] <= 1e-3 * std::abs(eigenvalues[1]))
      hessian += (1e-3 * std::abs(eigenvalues[1]) - eigenvalues[0] + 1e-9 * length_scale) * Mat2::Identity();
    Vec2 step = -hessian.inverse() * tangential_gradient;
    const double step_length = step.norm();
    if (step_length > 0.5) step *= 0.5 / step_length;
    // Halve the step until f does not grow (beyond its rounding).
    const double allowed = value + 1e-15 * length_scale;
    Vec3 next = (d + basis * step).normalized();
    for (int halving = 0; halving < 40 && overlap(next) > allowed; ++halving) {
      step *= 0.5;
      next = (d + basis * step).normalized();
    }
    if (overlap(next) > allowed) break;
    d = next;
  }
  BagPenetration result;
  const TangentBasis basis = tangent_basis(d);
  const Support bag_support = support(shape_bag, d), body_support = support(shape_body, d);
  result.direction = d;
  result.bag_point = bag.center + bag_support.offset;
  result.body_point = body.center - body_support.offset;
  result.depth = d.dot(result.bag_point - result.body_point);
  evaluate_lens(result, radius_tensor(bag_support, basis), radius_tensor(body_support, basis).inverse(), formula);
  return result;
}

double exact_ellipsoid_cap_volume(const PlacedEllipsoid& ellipsoid, const Vec3& normal, double depth) {
  // x = c + axes^T diag(semi_axes) u maps the unit ball onto the ellipsoid; the plane at `depth`
  // below the support point along n becomes the plane at depth / sqrt(n^T S n) in the ball.
  const double extent = std::sqrt(normal.dot(shape_matrix(ellipsoid) * normal));
  const double h = std::clamp(depth / extent, 0.0, 2.0);
  const Vec3& s = ellipsoid.semi_axes;
  return std::numbers::pi * s.prod() * h * h * (3.0 - h) / 3.0;
}

double ellipsoid_volume(const Vec3& semi_axes) { return 4.0 / 3.0 * std::numbers::pi * semi_axes.prod(); }

} // namespace cvs
