// The air bag's penetration geometry and ATB's spherical lens (core/airbag_penetration.hpp)
// against exact volumes: the cap of an ellipsoid cut by a plane (affine image of the unit ball,
// itself checked by line quadrature), the two-sphere lens, and the intersection of a sphere with
// the report's 10, 10, 15 in bag (Section 4.3) by deterministic quadrature. Each comparison records
// its measured error (RecordProperty) and bounds it by that measurement plus a stated margin.
#include "core/airbag_penetration.hpp"

#include "core/rotation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

namespace cvs {
namespace {

constexpr double inch = 0.0254;
using std::numbers::pi;

PlacedEllipsoid placed(const Vec3& semi_axes, const Vec3& center = Vec3::Zero(), const Mat3& axes = Mat3::Identity()) {
  PlacedEllipsoid e;
  e.semi_axes = semi_axes;
  e.center = center;
  e.axes = axes;
  return e;
}

PlacedEllipsoid sphere(double radius, const Vec3& center) { return placed(Vec3::Constant(radius), center); }

// The report's bag with its major semi-axis forward (X) and a minor one vertical (Z), as in the
// static tests ("pressed into the bag along a vertical minor semi-axis").
PlacedEllipsoid report_bag() { return placed(Vec3(15, 10, 10) * inch); }

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

// Gauss-Legendre nodes and weights on [-1, 1] (Newton's method on P_n from Chebyshev guesses).
struct GaussLegendre {
  std::vector<double> nodes, weights;
  explicit GaussLegendre(int n) {
    for (int i = 0; i < n; ++i) {
      double x = std::cos(pi * (i + 0.75) / (n + 0.5)), derivative = 0.0;
      for (int iteration = 0; iteration < 100; ++iteration) {
        double p0 = 1.0, p1 = x;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        derivative = n * (x * p1 - p0) / (x * x - 1.0);
        const double change = p1 / derivative;
        x -= change;
        if (std::abs(change) < 1e-16) break;
      }
      nodes.push_back(x);
      weights.push_back(2.0 / ((1.0 - x * x) * derivative * derivative));
    }
  }
  template <class F> double integrate(double low, double high, F f) const {
    const double half = 0.5 * (high - low), middle = 0.5 * (high + low);
    double sum = 0.0;
    for (std::size_t i = 0; i < nodes.size(); ++i) sum += weights[i] * f(middle + half * nodes[i]);
    return sum * half;
  }
};

// The exact intersection of spheres of radii R and r whose centres are d apart (the textbook
// lens, pi (R + r - d)^2 (d^2 + 2 d r - 3 r^2 + 2 d R + 6 r R - 3 R^2) / (12 d)) and the area
// pi alpha^2 of its chord circle.
struct ExactLens {
  double volume = 0.0, area = 0.0;
};
ExactLens exact_two_sphere_lens(double big_radius, double small_radius, double depth) {
  const double R = big_radius, r = small_radius, d = R + r - depth;
  ExactLens lens;
  lens.volume = pi * (R + r - d) * (R + r - d) * (d * d + 2 * d * r - 3 * r * r + 2 * d * R + 6 * r * R - 3 * R * R) / (12 * d);
  const double chord_distance = (d * d - r * r + R * R) / (2 * d);
  lens.area = pi * (R * R - chord_distance * chord_distance);
  return lens;
}

// The intersection of a sphere (radius r, centre at `centre` on the bag's first axis) with an
// axis-aligned ellipsoid of semi-axes (along, across_1, across_2), by quadrature over the sphere's
// cross-section in polar coordinates (rho = r sin theta, which removes the square-root edge): the
// length of each line parallel to the axis inside both, Gauss-Legendre in theta between the
// kinks (found by bisection), trapezoidal (spectrally accurate, periodic) in phi. The area is the
// projection of the intersection curve on the plane normal to the axis: the region where the
// bag's facing surface lies inside the sphere, whose vector area times a uniform pressure is the
// exact net pressure force.
struct NumericalIntersection {
  double volume = 0.0, area = 0.0;
};
NumericalIntersection sphere_in_ellipsoid(double along, double across_1, double across_2, double centre, double r) {
  const GaussLegendre rule(32);
  const int angles = 256, samples = 400;
  NumericalIntersection result;
  for (int k = 0; k < angles; ++k) {
    const double phi = 2 * pi * (k + 0.5) / angles;
    const double c1 = std::cos(phi) / across_1, c2 = std::sin(phi) / across_2;
    const auto half_width = [&](double theta) {
      const double rho = r * std::sin(theta);
      return along * std::sqrt(std::max(0.0, 1.0 - rho * rho * (c1 * c1 + c2 * c2)));
    };
    const auto kink = [&](int which, double theta) {
      const double x = half_width(theta), w = r * std::cos(theta);
      switch (which) {
      case 0: return x - (centre - w);
      case 1: return x - (centre + w);
      case 2: return -x - (centre - w);
      default: return -x - (centre + w);
      }
    };
    std::vector<double> breaks{0.0, pi / 2};
    for (int which = 0; which < 4; ++which)
      for (int j = 0; j < samples; ++j) {
        double low = pi / 2 * j / samples, high = pi / 2 * (j + 1) / samples;
        if ((kink(which, low) > 0) == (kink(which, high) > 0)) continue;
        for (int i = 0; i < 200 && high - low > 1e-16; ++i) {
          const double middle = 0.5 * (low + high);
          ((kink(which, middle) > 0) == (kink(which, low) > 0) ? low : high) = middle;
        }
        breaks.push_back(0.5 * (low + high));
      }
    std::sort(breaks.begin(), breaks.end());
    const auto length = [&](double theta) {
      const double x = half_width(theta), w = r * std::cos(theta);
      return std::max(0.0, std::min(x, centre + w) - std::max(-x, centre - w));
    };
    double volume = 0.0, area = 0.0;
    for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
      const double low = breaks[i], high = breaks[i + 1];
      volume += rule.integrate(low, high, [&](double theta) { return length(theta) * r * r * std::sin(theta) * std::cos(theta); });
      const double middle = 0.5 * (low + high), w = r * std::cos(middle), x = half_width(middle);
      if (centre - w < x && x < centre + w)
        area += 0.5 * r * r * (std::sin(high) * std::sin(high) - std::sin(low) * std::sin(low));
    }
    result.volume += volume * 2 * pi / angles;
    result.area += area * 2 * pi / angles;
  }
  return result;
}

// The volume of a (rotated) ellipsoid beyond the plane n.x = support - depth, by the midpoint
// rule over lines parallel to the reference x axis: each line's chord through the ellipsoid,
// clipped by the plane. Independent of the affine map the exact formula uses.
double line_quadrature_cap_volume(const PlacedEllipsoid& e, const Vec3& n, double depth, int lines) {
  const Mat3 shape = e.axes.transpose() * e.semi_axes.cwiseProduct(e.semi_axes).asDiagonal() * e.axes;
  const Mat3 form = shape.inverse();
  const double level = n.dot(e.center) + std::sqrt(n.dot(shape * n)) - depth;
  const double width_y = std::sqrt(shape(1, 1)), width_z = std::sqrt(shape(2, 2));
  const double step_y = 2 * width_y / lines, step_z = 2 * width_z / lines;
  double volume = 0.0;
  for (int i = 0; i < lines; ++i)
    for (int j = 0; j < lines; ++j) {
      const Vec3 offset(-e.center.x(), -width_y + (i + 0.5) * step_y, -width_z + (j + 0.5) * step_z);
      // (offset + t e_x)^T Q (offset + t e_x) = 1, x = e.center.x + offset.x + t.
      const double a = form(0, 0), b = form.row(0).dot(offset), c = offset.dot(form * offset) - 1.0;
      const double discriminant = b * b - a * c;
      if (discriminant <= 0) continue;
      const double root = std::sqrt(discriminant);
      double low = (-b - root) / a, high = (-b + root) / a;
      // Clip by n_x x >= level - n_y y - n_z z, with x = t (the line passes x = 0 at t = 0).
      const double y = e.center.y() + offset.y(), z = e.center.z() + offset.z();
      const double bound = (level - n.y() * y - n.z() * z) / n.x();
      if (n.x() > 0) low = std::max(low, bound);
      else high = std::min(high, bound);
      volume += std::max(0.0, high - low) * step_y * step_z;
    }
  return volume;
}

double relative(double value, double reference) { return value / reference - 1.0; }

// ---- Volumes of the bag and of ellipsoid caps ----

TEST(AirbagPenetration, ReportBagVolumeIs6283CubicInches) {
  // Report Section 4.3: "semi-axes 10 in., 10 in. and 15 in. long ... a bag volume of 6283 in^3":
  // 4/3 pi a b c, the cap cut at twice the extent, whichever the direction.
  const PlacedEllipsoid bag = placed(Vec3(10, 10, 15) * inch, Vec3(0.1, 0.2, 0.3), ypr_matrix(0.3, 0.2, 0.1));
  for (const Vec3& normal : {Vec3(0, 0, 1), Vec3(1, 2, -3).normalized()})
    EXPECT_NEAR(exact_ellipsoid_cap_volume(bag, normal, 1.0) / std::pow(inch, 3), 6283.2, 0.05);
  EXPECT_NEAR(ellipsoid_volume(Vec3(10, 10, 15) * inch) / std::pow(inch, 3), 6283.2, 0.05);
}

TEST(AirbagPenetration, ExactCapVolumeMatchesLineQuadratureOfARotatedEllipsoid) {
  const PlacedEllipsoid e = placed(Vec3(10, 10, 15) * inch, Vec3(0.1, -0.05, 0.2), ypr_matrix(0.4, -0.3, 0.7));
  const Vec3 normal = Vec3(0.6, -0.3, 0.74).normalized();
  double worst = 0.0;
  for (double depth : {1.0, 3.0, 8.0, 15.0}) {
    const double exact = exact_ellipsoid_cap_volume(e, normal, depth * inch);
    const double numerical = line_quadrature_cap_volume(e, normal, depth * inch, 2000);
    worst = std::max(worst, std::abs(relative(exact, numerical)));
  }
  RecordProperty("worst_relative_difference", format("%.3g", worst));
  // Measured 2.5e-6 (the midpoint rule's error at the rim and the clipping line, 2000^2 lines).
  EXPECT_LT(worst, 1e-5);
  // And the whole ellipsoid beyond twice its extent.
  EXPECT_NEAR(exact_ellipsoid_cap_volume(e, normal, 1.0), 4.0 / 3.0 * pi * e.semi_axes.prod(), 1e-15);
}

// ---- A plane against the bag ----

TEST(AirbagPenetration, PlaneLensIsTheExactCapOfASphericalBag) {
  const double radius = 10 * inch;
  const PlacedEllipsoid bag = sphere(radius, Vec3(0.02, -0.01, 0.03));
  double worst = 0.0;
  for (const Vec3& direction : {Vec3(0, 0, 1), Vec3(1, -2, 0.5), Vec3(-0.3, 0.1, -1)})
    for (double depth = 0.25 * inch; depth <= radius + 1e-12; depth += 0.25 * inch) {
      const Vec3 normal = direction.normalized();
      const Vec3 point = bag.center - (radius - depth) * normal;
      const BagPenetration p = plane_bag_penetration(bag, point, normal);
      ASSERT_NEAR(p.depth, depth, 1e-12);
      const double cap = pi * depth * depth * (radius - depth / 3);
      EXPECT_NEAR(p.volume / cap, 1.0, 1e-9) << depth / inch;
      EXPECT_NEAR(p.area / (pi * (2 * radius * depth - depth * depth)), 1.0, 1e-9) << depth / inch;
      EXPECT_NEAR(p.volume / exact_ellipsoid_cap_volume(bag, -normal, depth), 1.0, 1e-9);
      EXPECT_EQ(p.radii_body[0], std::numeric_limits<double>::infinity());
      worst = std::max(worst, std::abs(relative(p.volume, cap)));
    }
  RecordProperty("worst_relative_error", format("%.3g", worst));
  // Beyond the bag's radius ATB's clamp R_a = h takes over: the lens becomes the cap 2/3 pi h^3
  // of a sphere of radius h, more than the bag's cap (the bag's centre is then past the plane).
  const double depth = 1.5 * radius;
  const BagPenetration beyond = plane_bag_penetration(bag, bag.center - (radius - depth) * Vec3::UnitZ(), Vec3::UnitZ());
  EXPECT_NEAR(beyond.volume / (2.0 / 3.0 * pi * depth * depth * depth), 1.0, 1e-12);
  EXPECT_GT(beyond.volume, exact_ellipsoid_cap_volume(bag, -Vec3::UnitZ(), depth));
}

TEST(AirbagPenetration, PlaneAlongEachSemiAxisFindsTheAxisEndAndTheRadiiASquaredOverC) {
  const Vec3 semi = Vec3(10, 10, 15) * inch;
  const PlacedEllipsoid bag = placed(semi);
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {1.0, -1.0}) {
      // The plane's solid lies beyond the axis end; its normal points back at the bag.
      const Vec3 outward = sign * Vec3::Unit(axis), normal = -outward;
      const double depth = 2 * inch;
      const BagPenetration p = plane_bag_penetration(bag, (semi[axis] - depth) * outward, normal);
      EXPECT_NEAR(p.depth, depth, 1e-12);
      EXPECT_NEAR((p.bag_point - semi[axis] * outward).norm(), 0.0, 1e-12);
      EXPECT_NEAR((p.body_point - (semi[axis] - depth) * outward).norm(), 0.0, 1e-12);
      EXPECT_NEAR((p.direction - outward).norm(), 0.0, 1e-12);
      // The other semi-axes squared over this one, the smaller first.
      const double r1 = semi[(axis + 1) % 3] * semi[(axis + 1) % 3] / semi[axis];
      const double r2 = semi[(axis + 2) % 3] * semi[(axis + 2) % 3] / semi[axis];
      EXPECT_NEAR(p.radii_bag[0], std::min(r1, r2), 1e-12);
      EXPECT_NEAR(p.radii_bag[1], std::max(r1, r2), 1e-12);
    }
}

// The lens (mean of the principal planes' sphere caps) against the exact ellipsoid cap: at the
// end of semi-axis c the lens is pi h^2 ((a^2 + b^2)/(2c) - h/3), the cap pi h^2 (ab/c - ab h/(3c^2)).
TEST(AirbagPenetration, PlaneCapVolumeMatchesTheExactEllipsoidCapAlongEachSemiAxisWithinMeasuredError) {
  const Vec3 semi = Vec3(10, 10, 15) * inch;
  const PlacedEllipsoid bag = placed(semi);
  for (int axis = 0; axis < 3; ++axis) {
    double low = 1e9, high = -1e9;
    for (double depth = 0.25 * inch; depth <= 3 * inch + 1e-12; depth += 0.25 * inch) {
      const Vec3 outward = Vec3::Unit(axis);
      const BagPenetration p = plane_bag_penetration(bag, (semi[axis] - depth) * outward, -outward);
      const double error = relative(p.volume, exact_ellipsoid_cap_volume(bag, outward, depth));
      low = std::min(low, error);
      high = std::max(high, error);
    }
    RecordProperty("axis_" + std::to_string(axis) + "_error_range", format("%.4f", low) + " .. " + format("%.4f", high));
    if (axis < 2) {
      // Along a 10 in semi-axis (radii 10 and 22.5 in, mean 16.25 against the caps' 15): measured
      // +8.68 % at 0.25 in rising to +12.96 % at 3 in.
      EXPECT_GT(low, 0.085);
      EXPECT_LT(high, 0.132);
    } else {
      // Along the 15 in semi-axis (radii 6.67 in): exact as h -> 0, measured -0.70 % at 0.25 in
      // falling to -8.93 % at 3 in (the sphere's cap loses h/3 where the ellipsoid's loses ab h/(3 c^2)).
      EXPECT_LT(high, 0.0);
      EXPECT_GT(low, -0.091);
    }
  }
}

TEST(AirbagPenetration, PlaneCapVolumeMatchesTheExactEllipsoidCapObliquelyWithinMeasuredError) {
  const PlacedEllipsoid bag = placed(Vec3(10, 10, 15) * inch, Vec3(0.01, 0.02, -0.03), ypr_matrix(0.3, 0.2, -0.1));
  double worst = 0.0;
  for (const Vec3& direction : {Vec3(1, 1, 1), Vec3(1, 0, 2), Vec3(-0.2, 1, 0.4), Vec3(0.3, -0.9, -1.2)})
    for (double depth = 0.25 * inch; depth <= 3 * inch + 1e-12; depth += 0.25 * inch) {
      const Vec3 outward = direction.normalized();
      const Vec3 point = bag.center + outward * (std::sqrt(outward.dot(bag.axes.transpose() *
                                                                         bag.semi_axes.cwiseAbs2().asDiagonal() *
                                                                         bag.axes * outward)) -
                                                 depth);
      const BagPenetration p = plane_bag_penetration(bag, point, -outward);
      ASSERT_NEAR(p.depth, depth, 1e-12);
      worst = std::max(worst, std::abs(relative(p.volume, exact_ellipsoid_cap_volume(bag, outward, depth))));
    }
  RecordProperty("worst_relative_error", format("%.4f", worst));
  // Measured 0.0768, inside the along-axis extremes.
  EXPECT_LT(worst, 0.080);
}

// The bag's radii from the support function's Hessian against the shape operator: normal
// curvature t^T Q t / |Q x| in unit tangent directions t at the point x, Q = S^-1.
TEST(AirbagPenetration, BagRadiiAreThePrincipalRadiiOfTheShapeOperatorAtAnObliquePoint) {
  const PlacedEllipsoid bag = placed(Vec3(10, 12, 15) * inch, Vec3(0.1, 0.2, 0.3), ypr_matrix(0.5, -0.4, 0.2));
  const Vec3 outward = Vec3(0.4, -1.0, 0.7).normalized();
  const BagPenetration p = plane_bag_penetration(bag, bag.center + outward, -outward);
  const Mat3 shape = bag.axes.transpose() * bag.semi_axes.cwiseAbs2().asDiagonal() * bag.axes;
  const Mat3 form = shape.inverse();
  const Vec3 x = p.bag_point - bag.center;
  EXPECT_NEAR(x.dot(form * x), 1.0, 1e-12);
  const Vec3 normal = (form * x).normalized();
  EXPECT_NEAR((normal - outward).norm(), 0.0, 1e-12);
  const Vec3 t1 = normal.unitOrthogonal(), t2 = normal.cross(t1);
  double smallest_curvature = 1e9, largest_curvature = 0.0;
  for (int k = 0; k < 36000; ++k) {
    const Vec3 t = std::cos(pi * k / 36000) * t1 + std::sin(pi * k / 36000) * t2;
    const double curvature = t.dot(form * t) / (form * x).norm();
    smallest_curvature = std::min(smallest_curvature, curvature);
    largest_curvature = std::max(largest_curvature, curvature);
  }
  EXPECT_NEAR(p.radii_bag[0] * largest_curvature, 1.0, 1e-7);
  EXPECT_NEAR(p.radii_bag[1] * smallest_curvature, 1.0, 1e-7);
}

// ---- Spheres against the bag ----

TEST(AirbagPenetration, SphereIntersectionQuadratureMatchesTheExactTwoSphereLens) {
  // The numerical reference itself: a spherical bag against a sphere.
  const double bag_radius = 10 * inch;
  for (double r : {3.25 * inch, 4 * inch})
    for (double depth : {0.5 * inch, 3 * inch, 6 * inch}) {
      const NumericalIntersection numerical = sphere_in_ellipsoid(bag_radius, bag_radius, bag_radius, bag_radius + r - depth, r);
      const ExactLens exact = exact_two_sphere_lens(bag_radius, r, depth);
      EXPECT_NEAR(numerical.volume / exact.volume, 1.0, 1e-10) << r / inch << " " << depth / inch;
      EXPECT_NEAR(numerical.area / exact.area, 1.0, 1e-10) << r / inch << " " << depth / inch;
    }
}

TEST(AirbagPenetration, EqualSpheresLensIsTheExactTwoSphereIntersection) {
  // Up to depth = radius: beyond it ATB's clamp (bag radius >= depth) changes the bag's sphere.
  for (double radius : {3.25 * inch, 10 * inch})
    for (double depth = 0.05 * radius; depth <= radius * (1 + 1e-12); depth += 0.05 * radius) {
      const PlacedEllipsoid bag = sphere(radius, Vec3(0.1, 0.2, 0.3));
      const Vec3 towards = Vec3(1, -2, 3).normalized();
      const BagPenetration p = ellipsoid_bag_penetration(bag, sphere(radius, bag.center + (2 * radius - depth) * towards));
      const ExactLens exact = exact_two_sphere_lens(radius, radius, depth);
      EXPECT_NEAR(p.depth, depth, 1e-12);
      EXPECT_NEAR(p.volume / exact.volume, 1.0, 1e-9) << depth / radius;
      EXPECT_NEAR(p.area / exact.area, 1.0, 1e-9) << depth / radius;
    }
  // A body flatter than the bag takes ATB's two-circle branch: exact as well.
  const double bag_radius = 4 * inch, body_radius = 9 * inch;
  for (double depth : {0.5 * inch, 2 * inch, 4 * inch}) {
    const BagPenetration p = ellipsoid_bag_penetration(sphere(bag_radius, Vec3::Zero()),
                                                       sphere(body_radius, Vec3(0, 0, -(bag_radius + body_radius - depth))));
    const ExactLens exact = exact_two_sphere_lens(body_radius, bag_radius, depth);
    EXPECT_NEAR(p.volume / exact.volume, 1.0, 1e-9);
    EXPECT_NEAR(p.area / exact.area, 1.0, 1e-9);
  }
}

// The other branch, a body more curved than the bag: ATB's caps of equal relative height less its
// correction, against the exact lens of the same two spheres.
TEST(AirbagPenetration, SphereMoreCurvedThanTheBagOverestimatesTheTwoSphereLensByAMeasuredAmount) {
  const double bag_radius = 10 * inch;
  for (double r : {3.25 * inch, 4 * inch}) {
    std::string volumes, areas;
    double worst = 0.0;
    for (double depth = 0.5 * inch; depth <= 3 * inch + 1e-12; depth += 0.5 * inch) {
      const BagPenetration p = ellipsoid_bag_penetration(sphere(bag_radius, Vec3::Zero()), sphere(r, Vec3(0, 0, -(bag_radius + r - depth))));
      const ExactLens exact = exact_two_sphere_lens(bag_radius, r, depth);
      const double volume_error = relative(p.volume, exact.volume), area_error = relative(p.area, exact.area);
      volumes += format(" %+.4f", volume_error);
      areas += format(" %+.4f", area_error);
      EXPECT_GT(volume_error, 0.0);
      worst = std::max(worst, volume_error);
    }
    RecordProperty(format("sphere_%.2f_in_volume_errors_0.5_to_3_in", r / inch), volumes);
    // LensFormula::two_spheres is that exact lens.
    for (double depth = 0.5 * inch; depth <= 3 * inch + 1e-12; depth += 0.5 * inch) {
      const BagPenetration p = ellipsoid_bag_penetration(sphere(bag_radius, Vec3::Zero()), sphere(r, Vec3(0, 0, -(bag_radius + r - depth))),
                                                         LensFormula::two_spheres);
      const ExactLens exact = exact_two_sphere_lens(bag_radius, r, depth);
      EXPECT_NEAR(p.volume / exact.volume, 1.0, 1e-9);
      EXPECT_NEAR(p.area / exact.area, 1.0, 1e-9);
    }
    RecordProperty(format("sphere_%.2f_in_area_errors_0.5_to_3_in", r / inch), areas);
    // Measured volume errors: r = 3.25 in +0.4972 .. +0.7235, r = 4 in +0.3161 .. +0.4286 (areas
    // +0.389 .. +0.766 and +0.246 .. +0.424).
    EXPECT_LT(worst, r < 3.5 * inch ? 0.725 : 0.430);
  }
}

// The report's hemispheres (6.5 and 8 in diameter, taken as spheres) pressed into the 10, 10,
// 15 in bag from above along one of its semi-axes, to 0.5 .. 3 in (the static tests' stroke per
// penetrator in configuration 2) and on to 6 in (configuration 1's stroke): lens volume and area
// against the numerical sphere-ellipsoid intersection, for ATB's formula and for the exact
// two-sphere lens in both principal planes.
const std::vector<double> report_depths{0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0}; // in

struct LensErrors {
  std::vector<double> volume, area; // relative, per depth
};
struct HemisphereErrors {
  LensErrors atb, two_spheres;
};

HemisphereErrors hemisphere_errors(int pressing_axis, double r) {
  const PlacedEllipsoid bag = report_bag();
  const double along = bag.semi_axes[pressing_axis];
  const double across_1 = bag.semi_axes[(pressing_axis + 1) % 3], across_2 = bag.semi_axes[(pressing_axis + 2) % 3];
  HemisphereErrors errors;
  for (double depth_in_inches : report_depths) {
    const double depth = depth_in_inches * inch;
    const PlacedEllipsoid body = sphere(r, -(along + r - depth) * Vec3::Unit(pressing_axis));
    const NumericalIntersection numerical = sphere_in_ellipsoid(along, across_1, across_2, along + r - depth, r);
    const BagPenetration atb = ellipsoid_bag_penetration(bag, body, LensFormula::atb);
    const BagPenetration two_spheres = ellipsoid_bag_penetration(bag, body, LensFormula::two_spheres);
    EXPECT_NEAR(atb.depth, depth, 1e-12);
    errors.atb.volume.push_back(relative(atb.volume, numerical.volume));
    errors.atb.area.push_back(relative(atb.area, numerical.area));
    errors.two_spheres.volume.push_back(relative(two_spheres.volume, numerical.volume));
    errors.two_spheres.area.push_back(relative(two_spheres.area, numerical.area));
  }
  return errors;
}

std::string listed(const std::vector<double>& values) {
  std::string text;
  for (double value : values) text += format(" %+.4f", value);
  return text;
}

// ATB's errors against their measured table (values to 4 decimals, the quadrature good to 1e-10):
// each within a margin of 0.001 of its measurement.
void expect_measured(const std::vector<double>& errors, const std::vector<double>& measured, const char* what) {
  ASSERT_EQ(errors.size(), measured.size());
  for (std::size_t i = 0; i < errors.size(); ++i)
    EXPECT_NEAR(errors[i], measured[i], 0.001) << what << " at " << report_depths[i] << " in";
}

void record(const std::string& prefix, const HemisphereErrors& errors) {
  ::testing::Test::RecordProperty(prefix + "_atb_volume_errors_0.5_1_1.5_2_2.5_3_4_5_6_in", listed(errors.atb.volume));
  ::testing::Test::RecordProperty(prefix + "_atb_area_errors", listed(errors.atb.area));
  ::testing::Test::RecordProperty(prefix + "_two_spheres_volume_errors", listed(errors.two_spheres.volume));
  ::testing::Test::RecordProperty(prefix + "_two_spheres_area_errors", listed(errors.two_spheres.area));
}

double largest_magnitude(const std::vector<double>& values) {
  double largest = 0.0;
  for (double value : values) largest = std::max(largest, std::abs(value));
  return largest;
}

TEST(AirbagPenetration, ReportHemispheresAlongTheMinorSemiAxisAgainstNumericalIntersection) {
  // The bag's radii at the end of its vertical 10 in semi-axis: 10 in (across the other minor
  // semi-axis) and 22.5 in (across the major one), both larger than the spheres', so ATB's
  // equal-relative-height branch applies in both planes. Measured relative errors at 0.5, 1,
  // 1.5, 2, 2.5, 3, 4, 5, 6 in; past the sphere's radius the exact area (the projection of the
  // intersection curve) shrinks as the sphere sinks in while ATB's keeps growing.
  const HemisphereErrors small = hemisphere_errors(2, 3.25 * inch), large = hemisphere_errors(2, 4.0 * inch);
  record("sphere_3.25_in", small);
  record("sphere_4.00_in", large);
  expect_measured(small.atb.volume, {1.1913, 1.2613, 1.3402, 1.4298, 1.5325, 1.6515, 1.9577, 2.4098, 3.1494}, "volume, 3.25 in");
  expect_measured(small.atb.area, {0.8213, 0.9061, 1.0081, 1.1330, 1.2895, 1.4911, 2.1382, 3.6534, 11.2476}, "area, 3.25 in");
  expect_measured(large.atb.volume, {0.8698, 0.9107, 0.9557, 1.0055, 1.0607, 1.1225, 1.2713, 1.4676, 1.7399}, "volume, 4 in");
  expect_measured(large.atb.area, {0.5886, 0.6376, 0.6942, 0.7604, 0.8387, 0.9329, 1.1929, 1.6281, 2.5018}, "area, 4 in");
  // The exact two-sphere lens per plane: measured within 0.34 % (volume) and 0.21 % (area).
  EXPECT_LT(largest_magnitude(small.two_spheres.volume), 0.004);
  EXPECT_LT(largest_magnitude(large.two_spheres.volume), 0.004);
  EXPECT_LT(largest_magnitude(small.two_spheres.area), 0.003);
  EXPECT_LT(largest_magnitude(large.two_spheres.area), 0.003);
}

TEST(AirbagPenetration, ReportHemispheresAlongTheMajorSemiAxisAgainstNumericalIntersection) {
  // At the end of the 15 in semi-axis both radii are 100/15 = 6.67 in.
  const HemisphereErrors small = hemisphere_errors(0, 3.25 * inch), large = hemisphere_errors(0, 4.0 * inch);
  record("sphere_3.25_in", small);
  record("sphere_4.00_in", large);
  expect_measured(small.atb.volume, {0.1906, 0.2035, 0.2188, 0.2370, 0.2588, 0.2852, 0.3578, 0.4757, 0.6946}, "volume, 3.25 in");
  expect_measured(small.atb.area, {0.1492, 0.1678, 0.1915, 0.2222, 0.2626, 0.3168, 0.4996, 0.9462, 3.2236}, "area, 3.25 in");
  expect_measured(large.atb.volume, {0.0922, 0.0963, 0.1013, 0.1074, 0.1148, 0.1237, 0.1478, 0.1842, 0.2418}, "volume, 4 in");
  expect_measured(large.atb.area, {0.0709, 0.0767, 0.0844, 0.0947, 0.1081, 0.1258, 0.1801, 0.2809, 0.4974}, "area, 4 in");
  // The exact two-sphere lens per plane: measured within 0.89 % (volume) and 1.04 % (area).
  EXPECT_LT(largest_magnitude(small.two_spheres.volume), 0.010);
  EXPECT_LT(largest_magnitude(large.two_spheres.volume), 0.010);
  EXPECT_LT(largest_magnitude(small.two_spheres.area), 0.012);
  EXPECT_LT(largest_magnitude(large.two_spheres.area), 0.012);
}

// ---- Direction, points and contact ----

TEST(AirbagPenetration, SphereAboveTheBagTopPushesTheBagDownAndTheBodyUp) {
  const PlacedEllipsoid bag = report_bag();
  const double r = 3.25 * inch, depth = 1.5 * inch;
  // Z down: above the bag's top (z = -10 in) is smaller z.
  const BagPenetration p = ellipsoid_bag_penetration(bag, sphere(r, Vec3(0, 0, -(10 * inch + r - depth))));
  EXPECT_NEAR(p.depth, depth, 1e-12);
  EXPECT_NEAR((p.direction - Vec3(0, 0, -1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((p.bag_point - Vec3(0, 0, -10 * inch)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((p.body_point - Vec3(0, 0, -10 * inch + depth)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(p.radii_body[0], r, 1e-12);
  EXPECT_NEAR(p.radii_body[1], r, 1e-12);
  EXPECT_NEAR(p.radii_bag[0], 10 * inch, 1e-12);
  EXPECT_NEAR(p.radii_bag[1], 22.5 * inch, 1e-12);
  EXPECT_GT(p.volume, 0.0);
  EXPECT_GT(p.area, 0.0);
  // A floor under the bag (its normal up, -Z): direction +Z, the pressure pushing the floor down
  // (+direction) and the bag up (-direction).
  const BagPenetration floor = plane_bag_penetration(bag, Vec3(0, 0, 10 * inch - depth), -Vec3::UnitZ());
  EXPECT_NEAR((floor.direction - Vec3::UnitZ()).norm(), 0.0, 1e-15);
  EXPECT_NEAR(floor.depth, depth, 1e-12);
}

TEST(AirbagPenetration, OutOfContactGivesNoVolumeNorAreaAndMinusTheGap) {
  const PlacedEllipsoid bag = report_bag();
  const double r = 4 * inch, gap = 0.7 * inch;
  const BagPenetration apart = ellipsoid_bag_penetration(bag, sphere(r, Vec3(0, 0, -(10 * inch + r + gap))));
  EXPECT_FALSE(apart.in_contact());
  EXPECT_NEAR(apart.depth, -gap, 1e-12);
  EXPECT_EQ(apart.volume, 0.0);
  EXPECT_EQ(apart.area, 0.0);
  const BagPenetration touching = ellipsoid_bag_penetration(bag, sphere(r, Vec3(0, 0, -(10 * inch + r))));
  EXPECT_NEAR(touching.depth, 0.0, 1e-12);
  EXPECT_NEAR(touching.volume, 0.0, 1e-18);
  const BagPenetration plane = plane_bag_penetration(bag, Vec3(0, 0, -(10 * inch + gap)), Vec3::UnitZ());
  EXPECT_FALSE(plane.in_contact());
  EXPECT_NEAR(plane.depth, -gap, 1e-12);
  EXPECT_EQ(plane.volume, 0.0);
  EXPECT_EQ(plane.area, 0.0);
  // And an oblique ellipsoid some way off.
  const BagPenetration far = ellipsoid_bag_penetration(bag, placed(Vec3(3, 5, 4) * inch, Vec3(0.3, 0.4, -0.3), ypr_matrix(0.3, 0.5, 0.1)));
  EXPECT_LT(far.depth, 0.0);
  EXPECT_EQ(far.volume, 0.0);
}

TEST(AirbagPenetration, EllipsoidBodyRadiiFollowEulersFormulaInTheBagsPrincipalPlanes) {
  // The bag's top (z = -15 in) has radii 100/15 in across x and 144/15 in across y; the body's
  // bottom (its 4 in semi-axis vertical) has principal radii 9/4 and 25/4 in along its own axes,
  // turned 30 degrees about Z.
  const PlacedEllipsoid bag = placed(Vec3(10, 12, 15) * inch);
  const double depth = 1.2 * inch, turn = 30 * degree;
  const PlacedEllipsoid body = placed(Vec3(3, 5, 4) * inch, Vec3(0, 0, -(15 + 4) * inch + depth), ypr_matrix(turn, 0, 0));
  const BagPenetration p = ellipsoid_bag_penetration(bag, body);
  EXPECT_NEAR(p.depth, depth, 1e-12);
  EXPECT_NEAR((p.direction + Vec3::UnitZ()).norm(), 0.0, 1e-10);
  EXPECT_NEAR(p.radii_bag[0], 100.0 / 15 * inch, 1e-12);
  EXPECT_NEAR(p.radii_bag[1], 144.0 / 15 * inch, 1e-12);
  const double r1 = 9.0 / 4 * inch, r2 = 25.0 / 4 * inch, c = std::cos(turn), s = std::sin(turn);
  // Euler: 1/R(theta) = cos^2 theta / R_1 + sin^2 theta / R_2, theta from the body's first axis.
  EXPECT_NEAR(p.radii_body[0], 1.0 / (c * c / r1 + s * s / r2), 1e-12);
  EXPECT_NEAR(p.radii_body[1], 1.0 / (s * s / r1 + c * c / r2), 1e-12);
}

// A rotated bag and an oblique ellipsoidal body pressed into it from a direction, by a distance
// between their centres (m).
PlacedEllipsoid general_bag() { return placed(Vec3(15, 10, 10) * inch, Vec3(0.01, -0.02, 0.03), ypr_matrix(0.2, -0.1, 0.3)); }
PlacedEllipsoid general_body(const Vec3& from, double distance) {
  return placed(Vec3(3, 5, 4) * inch, general_bag().center + distance * from.normalized(), ypr_matrix(-0.6, 0.4, 1.1));
}

TEST(AirbagPenetration, DeepestPointsOfAGeneralPairHaveOpposedNormalsAlongTheDirection) {
  const PlacedEllipsoid bag = general_bag();
  const auto outward_normal = [](const PlacedEllipsoid& e, const Vec3& x) {
    const Mat3 form = e.axes.transpose() * e.semi_axes.cwiseAbs2().cwiseInverse().asDiagonal() * e.axes;
    const Vec3 local = x - e.center;
    EXPECT_NEAR(local.dot(form * local), 1.0, 1e-10);
    return Vec3((form * local).normalized());
  };
  int in_contact = 0;
  // Apart, just in and deep (up to 8 in), from four directions.
  for (const Vec3& from : {Vec3(0.2, 0.9, -0.4), Vec3(1, 0.1, 0.1), Vec3(-0.5, -0.5, 0.7), Vec3(0.1, 0.2, -1)})
    for (double distance : {0.45, 0.35, 0.3, 0.25}) {
      SCOPED_TRACE(format("distance %.2f m", distance));
      const PlacedEllipsoid body = general_body(from, distance);
      const BagPenetration p = ellipsoid_bag_penetration(bag, body);
      in_contact += p.in_contact();
      EXPECT_NEAR((outward_normal(bag, p.bag_point) - p.direction).norm(), 0.0, 1e-10);
      EXPECT_NEAR((outward_normal(body, p.body_point) + p.direction).norm(), 0.0, 1e-10);
      EXPECT_NEAR(((p.bag_point - p.body_point) - p.depth * p.direction).norm(), 0.0, 1e-12);
      // The least overlap of the projections: no nearby direction's is smaller.
      const auto overlap = [&](const Vec3& d) {
        const auto extent = [&](const PlacedEllipsoid& e) {
          return std::sqrt(d.dot(e.axes.transpose() * e.semi_axes.cwiseAbs2().asDiagonal() * e.axes * d));
        };
        return (bag.center - body.center).dot(d) + extent(bag) + extent(body);
      };
      EXPECT_NEAR(overlap(p.direction), p.depth, 1e-12);
      for (const Vec3& nudge : {Vec3(0.01, 0, 0), Vec3(0, -0.01, 0), Vec3(0, 0, 0.01), Vec3(0.007, 0.007, -0.007)})
        EXPECT_GT(overlap((p.direction + nudge).normalized()), p.depth);
    }
  EXPECT_EQ(in_contact, 13);
}

TEST(AirbagPenetration, RotatingTheSceneRotatesTheDirectionAndKeepsVolumeAndArea) {
  const PlacedEllipsoid bag = general_bag(), body = general_body(Vec3(0.2, 0.9, -0.4), 0.3);
  // x -> turn x + shift; an ellipsoid's rows-are-axes matrix becomes axes turn^T.
  const Mat3 turn = ypr_matrix(1.1, -0.7, 2.3).transpose();
  const Vec3 shift(0.3, -0.2, 0.5);
  const auto moved = [&](const PlacedEllipsoid& e) { return placed(e.semi_axes, turn * e.center + shift, e.axes * turn.transpose()); };
  const BagPenetration p = ellipsoid_bag_penetration(bag, body), q = ellipsoid_bag_penetration(moved(bag), moved(body));
  ASSERT_TRUE(p.in_contact());
  EXPECT_NEAR(q.depth, p.depth, 1e-12);
  EXPECT_NEAR(q.volume / p.volume, 1.0, 1e-9);
  EXPECT_NEAR(q.area / p.area, 1.0, 1e-9);
  EXPECT_NEAR((q.direction - turn * p.direction).norm(), 0.0, 1e-9);
  EXPECT_NEAR((q.bag_point - (turn * p.bag_point + shift)).norm(), 0.0, 1e-11);
  EXPECT_NEAR((q.body_point - (turn * p.body_point + shift)).norm(), 0.0, 1e-11);
  EXPECT_NEAR((q.radii_bag - p.radii_bag).norm(), 0.0, 1e-11);
  EXPECT_NEAR((q.radii_body - p.radii_body).norm(), 0.0, 1e-11);
  // A plane likewise.
  const Vec3 normal = Vec3(-0.3, 0.2, -1).normalized(), point(0.02, 0.01, 0.2);
  const BagPenetration a = plane_bag_penetration(bag, point, normal);
  const BagPenetration b = plane_bag_penetration(moved(bag), turn * point + shift, turn * normal);
  ASSERT_TRUE(a.in_contact());
  EXPECT_NEAR(b.volume / a.volume, 1.0, 1e-9);
  EXPECT_NEAR(b.area / a.area, 1.0, 1e-9);
  EXPECT_NEAR((b.direction - turn * a.direction).norm(), 0.0, 1e-12);
}

TEST(AirbagPenetration, VolumeGrowsMonotonicallyWithDepth) {
  const PlacedEllipsoid bag = report_bag();
  const Vec3 towards = Vec3(0.3, -0.2, -1).normalized();
  double sphere_volume = 0.0, plane_volume = 0.0, ellipsoid_volume_before = 0.0, area_before = 0.0;
  for (double depth = 0.02 * inch; depth <= 6 * inch; depth += 0.02 * inch) {
    const BagPenetration s = ellipsoid_bag_penetration(bag, sphere(3.25 * inch, -(10 * inch + 3.25 * inch - depth) * Vec3::UnitZ()));
    EXPECT_GT(s.volume, sphere_volume) << depth / inch;
    EXPECT_GT(s.area, area_before) << depth / inch;
    sphere_volume = s.volume;
    area_before = s.area;
    const BagPenetration plane = plane_bag_penetration(bag, Vec3(0, 0, -10 * inch + depth), Vec3::UnitZ());
    EXPECT_GT(plane.volume, plane_volume) << depth / inch;
    plane_volume = plane.volume;
    // An oblique ellipsoid moved towards the bag.
    const BagPenetration e = ellipsoid_bag_penetration(
        bag, placed(Vec3(3, 5, 4) * inch, towards * (14 * inch - depth), ypr_matrix(0.3, 0.5, 0.1)));
    if (e.in_contact()) {
      EXPECT_GT(e.volume, ellipsoid_volume_before) << depth / inch;
    }
    ellipsoid_volume_before = e.volume;
  }
}

TEST(AirbagPenetration, LensIsContinuousWhereTheBodyRadiusPassesTheBagRadius) {
  const double bag_radius = 0.2;
  for (double depth : {0.001, 0.05, 0.15}) {
    const LensSection below = spherical_lens(bag_radius, bag_radius * (1 - 1e-9), depth);
    const LensSection above = spherical_lens(bag_radius, bag_radius * (1 + 1e-9), depth);
    EXPECT_NEAR(above.volume / below.volume, 1.0, 1e-7);
    EXPECT_NEAR(above.half_chord / below.half_chord, 1.0, 1e-7);
  }
  // The clamp: a bag radius below the depth counts as the depth.
  const LensSection clamped = spherical_lens(0.01, 0.5, 0.03), at_depth = spherical_lens(0.03, 0.5, 0.03);
  EXPECT_EQ(clamped.volume, at_depth.volume);
  // The exact two-sphere lens once the body's circle is inside the bag's: that whole sphere, no chord.
  const LensSection inside = spherical_lens(bag_radius, 0.02, 0.05, LensFormula::two_spheres);
  EXPECT_NEAR(inside.volume, 4.0 / 3.0 * pi * 0.02 * 0.02 * 0.02, 1e-18);
  EXPECT_EQ(inside.half_chord, 0.0);
  const LensSection just_inside = spherical_lens(bag_radius, 0.02, 0.04 * (1 - 1e-9), LensFormula::two_spheres);
  EXPECT_NEAR(just_inside.volume / inside.volume, 1.0, 1e-6);
  // And a huge body sphere tends to the plane.
  const LensSection huge = spherical_lens(bag_radius, 1e9, 0.05), plane = spherical_lens(bag_radius, std::numeric_limits<double>::infinity(), 0.05);
  EXPECT_NEAR(huge.volume / plane.volume, 1.0, 1e-9);
  EXPECT_NEAR(plane.volume, pi * 0.05 * 0.05 * (bag_radius - 0.05 / 3), 1e-15);
}

} // namespace
} // namespace cvs
