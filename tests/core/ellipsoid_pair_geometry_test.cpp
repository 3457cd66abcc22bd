#include "core/ellipsoid_pair_geometry.hpp"

#include "core/rotation.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cvs {
namespace {

TEST(EllipsoidPairGeometry, SpheresOverlapByTheSumOfRadiiLessTheDistance) {
  const auto pair = ellipsoid_pair_deflection(Vec3::Zero(), Mat3::Identity(), Vec3::Constant(0.1), Vec3(0.25, 0, 0),
                                              Mat3::Identity(), Vec3::Constant(0.2));
  EXPECT_NEAR(pair.deflection, 0.05, 1e-10);
  EXPECT_NEAR((pair.normal - Vec3::UnitX()).norm(), 0.0, 1e-10);
  // The touching point of the scaled spheres divides the centre line as the radii do.
  EXPECT_NEAR(pair.point.x(), 0.25 * 0.1 / 0.3, 1e-9);
  const auto apart = ellipsoid_pair_deflection(Vec3::Zero(), Mat3::Identity(), Vec3::Constant(0.1), Vec3(0, 0.4, 0),
                                               Mat3::Identity(), Vec3::Constant(0.2));
  EXPECT_NEAR(apart.deflection, -0.1, 1e-10);
  EXPECT_FALSE(apart.in_contact());
}

TEST(EllipsoidPairGeometry, AxisAlignedEllipsoidsAlongAnAxisAddTheirSemiAxes) {
  // Along x the pair presents semi-axes 0.3 and 0.15 (the second turned 90 deg in yaw).
  const Mat3 turned = ypr_matrix(90 * degree, 0, 0);
  const auto pair = ellipsoid_pair_deflection(Vec3::Zero(), Mat3::Identity(), Vec3(0.3, 0.1, 0.1), Vec3(0.4, 0, 0), turned,
                                              Vec3(0.05, 0.15, 0.1));
  EXPECT_NEAR(pair.deflection, 0.3 + 0.15 - 0.4, 1e-9);
}

TEST(EllipsoidPairGeometry, JustTouchingAtTheScaleOne) {
  // A general pair moved along its centre line until the contact function's scale is 1: then
  // the touching point lies on both surfaces.
  const Mat3 axes_a = ypr_matrix(0.3, -0.2, 0.5), axes_b = ypr_matrix(-0.7, 0.4, 0.1);
  const Vec3 semi_a(0.3, 0.2, 0.1), semi_b(0.15, 0.25, 0.12), direction = Vec3(1, 0.5, -0.3).normalized();
  const auto first = ellipsoid_pair_deflection(Vec3::Zero(), axes_a, semi_a, direction, axes_b, semi_b);
  // F is quadratic in r, so s is linear in it: at the distance 1/s they touch.
  const Vec3 touching = direction / first.scale; // s grows linearly with the distance
  const auto touch = ellipsoid_pair_deflection(Vec3::Zero(), axes_a, semi_a, touching, axes_b, semi_b);
  EXPECT_NEAR(touch.deflection, 0.0, 1e-9);
  auto on_surface = [](const Vec3& point, const Vec3& centre, const Mat3& axes, const Vec3& semi) {
    const Vec3 local = axes * (point - centre);
    return local.cwiseQuotient(semi).squaredNorm();
  };
  EXPECT_NEAR(on_surface(touch.point, Vec3::Zero(), axes_a, semi_a), 1.0, 1e-7);
  EXPECT_NEAR(on_surface(touch.point, touching, axes_b, semi_b), 1.0, 1e-7);
}

} // namespace
} // namespace cvs
