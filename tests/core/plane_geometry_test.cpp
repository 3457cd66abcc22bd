#include "core/plane_geometry.hpp"

#include "core/rotation.hpp"

#include <gtest/gtest.h>

namespace cvs {
namespace {

// Appendix B's honeycomb plane (inches): x = 2.5, facing -x, 10 in square.
PlaneGeometry honeycomb() {
  return plane_from_points(Vec3(2.5, -5.0, 70.25), Vec3(2.5, 5.0, 70.25), Vec3(2.5, -5.0, 60.25));
}

TEST(PlaneGeometry, AppendixBHoneycombFacesThePendulum) {
  const PlaneGeometry plane = honeycomb();
  EXPECT_NEAR((plane.normal - Vec3(-1, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(plane.width_1, 10.0, 1e-12);
  EXPECT_NEAR(plane.width_2, 10.0, 1e-12);
}

TEST(PlaneGeometry, SphereDeflectionIsTheOverlapAndTheContactPointTheDeepestPoint) {
  Ellipsoid sphere;
  sphere.semi_axes = Vec3(2.5, 2.5, 2.5);
  // Segment CG at x = -0.3, sphere centre 0 from it: overlap 2.5 - 2.8 + ... = 2.5 - (2.5 + 0.3) = -0.3 -> none.
  EXPECT_FALSE(ellipsoid_plane_deflection(honeycomb(), sphere, Mat3::Identity(), Vec3(-0.3, 0, 65), 0.0).in_contact());
  const auto touching = ellipsoid_plane_deflection(honeycomb(), sphere, Mat3::Identity(), Vec3(0.4, 0, 65), 0.0);
  EXPECT_TRUE(touching.in_contact());
  EXPECT_NEAR(touching.deflection, 0.4, 1e-12);
  EXPECT_NEAR((touching.point - Vec3(2.9, 0, 65)).norm(), 0.0, 1e-12);
  // Off the face (z outside 60.25..70.25): no contact.
  EXPECT_FALSE(ellipsoid_plane_deflection(honeycomb(), sphere, Mat3::Identity(), Vec3(0.4, 0, 75), 0.0).in_contact());
}

TEST(PlaneGeometry, RotatedEllipsoidSupportDistance) {
  // An ellipsoid (a, b, c) = (3, 2, 1) turned 90 deg in yaw presents its 2 in semi-axis along x.
  Ellipsoid ellipsoid;
  ellipsoid.semi_axes = Vec3(3, 2, 1);
  const auto result = ellipsoid_plane_deflection(honeycomb(), ellipsoid, ypr_matrix(90 * degree, 0, 0), Vec3(0.0, 0, 65), 0.0);
  EXPECT_NEAR(result.deflection, 2.0 - 2.5, 1e-12);
  // Pitched 90 deg, its 1 in semi-axis faces the plane... and a general attitude gives
  // h = sqrt(sum a_i^2 n_i^2) in the ellipsoid's axes.
  const Mat3 attitude = ypr_matrix(0.3, 0.5, -0.2);
  const Vec3 n = attitude * Vec3(-1, 0, 0);
  const double h = std::sqrt(9 * n.x() * n.x() + 4 * n.y() * n.y() + n.z() * n.z());
  const auto general = ellipsoid_plane_deflection(honeycomb(), ellipsoid, attitude, Vec3(1.0, 0, 65), 0.0);
  EXPECT_NEAR(general.deflection, h - 1.5, 1e-12);
  // The deepest point lies on the ellipsoid surface.
  const Vec3 local = attitude * (general.point - Vec3(1.0, 0, 65));
  EXPECT_NEAR(local.x() * local.x() / 9 + local.y() * local.y() / 4 + local.z() * local.z(), 1.0, 1e-12);
}

} // namespace
} // namespace cvs
