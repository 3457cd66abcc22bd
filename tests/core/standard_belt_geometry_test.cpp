// The standard belt's geometry against the note's F.4.1 check: over a sphere of radius r with
// anchors at distance d in the belt's plane, each straight part is sqrt(d^2 - r^2) long and each
// wrap arc r times its angle, to 1e-9; on an ellipsoid the tangent points lie on the surface with
// the anchors' lines tangent there; a fixed point facing an anchor is reported, not wrapped.
#include "core/standard_belt_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace cvs {
namespace {

TEST(StandardBeltGeometry, SphereGivesTangentLengthAndWrapArcToOneInABillion) {
  const double r = 0.12, d = 0.3, alpha = 0.4;
  const Vec3 a(d * std::cos(alpha), d * std::sin(alpha), 0.0), b(d * std::cos(alpha), -d * std::sin(alpha), 0.0);
  const Vec3 c(-r, 0.0, 0.0); // the far side
  const StandardBeltPath path = standard_belt_path(Vec3::Constant(r), a, b, c);
  ASSERT_TRUE(path.wraps_fixed_point);
  // The tangent point from A is at angle alpha + acos(r/d); the arc from C (angle pi) to it.
  const double arc = r * (M_PI - alpha - std::acos(r / d));
  EXPECT_NEAR(path.arc_a, arc, 1e-9);
  EXPECT_NEAR(path.arc_b, arc, 1e-9);
  EXPECT_NEAR(path.length_a - path.arc_a, std::sqrt(d * d - r * r), 1e-9);
  EXPECT_NEAR(path.length_b, path.length_a, 1e-12);
  EXPECT_NEAR(path.tangent_a.y(), r * std::sin(alpha + std::acos(r / d)), 1e-12);
  EXPECT_NEAR(path.tangent_b.y(), -path.tangent_a.y(), 1e-12);
}

TEST(StandardBeltGeometry, OnAnEllipsoidTheAnchorsLinesTouchAtTheTangentPoints) {
  const Vec3 semi_axes(0.12, 0.17, 0.22);
  const Vec3 a(0.25, 0.3, -0.1), b(0.2, -0.35, 0.15);
  // C: the surface point facing away from both anchors' mean direction.
  const Vec3 away = -(a + b).normalized();
  const Vec3 c = away / std::sqrt(away.cwiseQuotient(semi_axes).squaredNorm());
  const StandardBeltPath path = standard_belt_path(semi_axes, a, b, c);
  ASSERT_TRUE(path.wraps_fixed_point);
  for (const auto& [tangent, anchor] : {std::pair{path.tangent_a, a}, std::pair{path.tangent_b, b}}) {
    EXPECT_NEAR(tangent.cwiseQuotient(semi_axes).squaredNorm(), 1.0, 1e-12) << "on the surface";
    const Vec3 normal = tangent.cwiseQuotient(semi_axes.cwiseProduct(semi_axes)).normalized();
    EXPECT_NEAR((anchor - tangent).normalized().dot(normal), 0.0, 1e-9) << "the line touches";
  }
  EXPECT_GT(path.arc_a, 0.0);
  EXPECT_GT(path.arc_b, 0.0);
}

TEST(StandardBeltGeometry, AFixedPointFacingAnAnchorIsNotWrapped) {
  const double r = 0.12, d = 0.3;
  const Vec3 a(d, 0.05, 0.0), b(d, -0.05, 0.0);
  const StandardBeltPath path = standard_belt_path(Vec3::Constant(r), a, b, Vec3(r, 0.0, 0.0));
  EXPECT_FALSE(path.wraps_fixed_point) << "C on the near side, between the anchors' sight lines";
  EXPECT_THROW(standard_belt_path(Vec3::Constant(r), Vec3(0.05, 0.0, 0.0), b, Vec3(-r, 0.0, 0.0)), std::invalid_argument)
      << "an anchor inside the ellipsoid (ATB STOP 88/89)";
}

} // namespace
} // namespace cvs
