#include "core/standard_belt_geometry.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace cvs {

namespace {

// Arc length of the ellipse (p1 cos t, p2 sin t) from t0 to t1 (t1 > t0): composite 5-point
// Gauss-Legendre on 64 panels, exact to rounding for the smooth integrand.
double ellipse_arc(double p1, double p2, double t0, double t1) {
  static const double nodes[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                  0.9061798459386640};
  static const double weights[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                    0.4786286704993665, 0.2369268850561891};
  constexpr int panels = 64;
  const double width = (t1 - t0) / panels;
  double sum = 0.0;
  for (int k = 0; k < panels; ++k) {
    const double middle = t0 + (k + 0.5) * width;
    for (int i = 0; i < 5; ++i) {
      const double t = middle + 0.5 * width * nodes[i];
      sum += weights[i] * std::hypot(p1 * std::sin(t), p2 * std::cos(t));
    }
  }
  return 0.5 * width * sum;
}

// Angle brought into [0, 2 pi).
double turn(double angle) {
  const double full = 2.0 * M_PI;
  angle = std::fmod(angle, full);
  return angle < 0.0 ? angle + full : angle;
}

} // namespace

StandardBeltPath standard_belt_path(const Vec3& semi_axes, const Vec3& anchor_a, const Vec3& anchor_b,
                                    const Vec3& fixed_point) {
  const Vec3 normal_raw = (fixed_point - anchor_a).cross(fixed_point - anchor_b);
  if (normal_raw.norm() <= 1e-12 * (fixed_point - anchor_a).norm() * (fixed_point - anchor_b).norm())
    throw std::invalid_argument("standard belt: its anchors and fixed point are in line");
  const Vec3 n = normal_raw.normalized();
  const Vec3 squares = semi_axes.cwiseProduct(semi_axes);
  const Vec3 inverse_squares = squares.cwiseInverse();
  // The section's centre and its quadratic form in an orthonormal basis (u, v) of the plane.
  const Vec3 centre = n.dot(fixed_point) / n.dot(squares.cwiseProduct(n)) * squares.cwiseProduct(n);
  const Vec3 u = n.unitOrthogonal(), v = n.cross(u);
  Eigen::Matrix2d form;
  form << u.dot(inverse_squares.cwiseProduct(u)), u.dot(inverse_squares.cwiseProduct(v)),
      v.dot(inverse_squares.cwiseProduct(u)), v.dot(inverse_squares.cwiseProduct(v));
  const double level = 1.0 - centre.dot(inverse_squares.cwiseProduct(centre));
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> principal(form);
  const double p1 = std::sqrt(level / principal.eigenvalues()(0)), p2 = std::sqrt(level / principal.eigenvalues()(1));
  const Vec3 w1 = u * principal.eigenvectors()(0, 0) + v * principal.eigenvectors()(1, 0);
  const Vec3 w2 = u * principal.eigenvectors()(0, 1) + v * principal.eigenvectors()(1, 1);
  auto in_plane = [&](const Vec3& x) { return Eigen::Vector2d((x - centre).dot(w1), (x - centre).dot(w2)); };
  auto on_section = [&](double t) { return Vec3(centre + p1 * std::cos(t) * w1 + p2 * std::sin(t) * w2); };
  // An anchor q sees the arc |t - phi| < alpha: its tangent points are phi -/+ alpha, where
  // R cos(t - phi) = 1, R = |(q1/p1, q2/p2)|.
  struct Sight {
    double phi = 0.0, alpha = 0.0;
  };
  auto sight = [&](const Vec3& anchor, const char* name) {
    const Eigen::Vector2d q = in_plane(anchor);
    const double reach = std::hypot(q.x() / p1, q.y() / p2);
    if (!(reach > 1.0)) throw std::invalid_argument(std::string("standard belt: anchor ") + name + " lies inside the ellipsoid");
    return Sight{std::atan2(q.y() / p2, q.x() / p1), std::acos(1.0 / reach)};
  };
  const Sight from_a = sight(anchor_a, "A"), from_b = sight(anchor_b, "B");
  const Eigen::Vector2d c = in_plane(fixed_point);
  const double theta_c = std::atan2(c.y() / p2, c.x() / p1);
  StandardBeltPath path;
  // C must be hidden from both anchors: outside each one's seen arc.
  auto hidden_by = [&](const Sight& s) { return std::abs(turn(theta_c - s.phi + M_PI) - M_PI) - s.alpha; };
  const double margin = std::min(hidden_by(from_a), hidden_by(from_b));
  path.wraps_fixed_point = margin > 0.0;
  path.wrap_margin = margin;
  if (!path.wraps_fixed_point) return path;
  // From C the belt runs one way round to A's tangent point and the other way to B's; of the two
  // ways the taut belt takes the shorter.
  double best = std::numeric_limits<double>::infinity();
  for (const int direction : {+1, -1}) {
    // Going `direction` from C, the first tangent point of A met; the other way, B's.
    const double to_a = direction > 0 ? turn(from_a.phi - from_a.alpha - theta_c) : turn(theta_c - from_a.phi - from_a.alpha);
    const double to_b = direction > 0 ? turn(theta_c - from_b.phi - from_b.alpha) : turn(from_b.phi - from_b.alpha - theta_c);
    const double t_a = theta_c + direction * to_a, t_b = theta_c - direction * to_b;
    const double arc_a = direction > 0 ? ellipse_arc(p1, p2, theta_c, t_a) : ellipse_arc(p1, p2, t_a, theta_c);
    const double arc_b = direction > 0 ? ellipse_arc(p1, p2, t_b, theta_c) : ellipse_arc(p1, p2, theta_c, t_b);
    const Vec3 tangent_a = on_section(t_a), tangent_b = on_section(t_b);
    const StandardBeltPath candidate{true,  tangent_a, tangent_b, arc_a, arc_b, arc_a + (anchor_a - tangent_a).norm(),
                                     arc_b + (anchor_b - tangent_b).norm(), margin};
    if (candidate.length_a + candidate.length_b < best) {
      best = candidate.length_a + candidate.length_b;
      path = candidate;
    }
  }
  return path;
}

} // namespace cvs
