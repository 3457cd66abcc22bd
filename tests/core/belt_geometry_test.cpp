#include "core/belt_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cvs {
namespace {

Ellipsoid tilted_ellipsoid() {
  Ellipsoid ellipsoid;
  ellipsoid.semi_axes = Vec3(0.3, 0.2, 0.1);
  ellipsoid.center = Vec3(0.05, -0.02, 0.01);
  ellipsoid.orientation = Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  return ellipsoid;
}

TEST(BeltGeometry, ProjectedPointsLieOnTheSurfaceAlongTheRayFromTheCentre) {
  const Ellipsoid ellipsoid = tilted_ellipsoid();
  const Vec3 point(0.7, 0.4, -0.3);
  const Vec3 surface = project_onto_ellipsoid(ellipsoid, point);
  EXPECT_NEAR(ellipsoid_level(ellipsoid, surface), 1.0, 1e-12);
  const Vec3 ray = (point - ellipsoid.center).normalized();
  EXPECT_NEAR((surface - ellipsoid.center).normalized().dot(ray), 1.0, 1e-12);
}

TEST(BeltGeometry, OutwardNormalIsTheLevelGradientAgainstFiniteDifferences) {
  const Ellipsoid ellipsoid = tilted_ellipsoid();
  const Vec3 point = project_onto_ellipsoid(ellipsoid, Vec3(0.1, 0.3, 0.2));
  Vec3 gradient;
  const double h = 1e-6;
  for (int i = 0; i < 3; ++i) {
    Vec3 step = Vec3::Zero();
    step[i] = h;
    gradient[i] = (ellipsoid_level(ellipsoid, point + step) - ellipsoid_level(ellipsoid, point - step)) / (2 * h);
  }
  EXPECT_LT((ellipsoid_outward_normal(ellipsoid, point) - gradient.normalized()).norm(), 1e-8);
}

TEST(BeltGeometry, DeepestChordPointOfALineThroughASphereIsItsClosestPointToTheCentreAnalytic) {
  Ellipsoid sphere;
  sphere.semi_axes = Vec3::Constant(0.1);
  // The line z = -0.06 from x = -1 to x = 2 passes 0.06 from the centre: level 0.36 at x = 0.
  const DeepestChordPoint deepest = deepest_chord_point(sphere, Vec3(-1.0, 0.0, -0.06), Vec3(2.0, 0.0, -0.06));
  EXPECT_NEAR(deepest.level, 0.36, 1e-12);
  EXPECT_NEAR(deepest.point.x(), 0.0, 1e-12);
  // A stretch ending before the closest point: its end is the deepest.
  const DeepestChordPoint end = deepest_chord_point(sphere, Vec3(-1.0, 0.0, -0.06), Vec3(-0.5, 0.0, -0.06));
  EXPECT_NEAR(end.point.x(), -0.5, 1e-12);
}

TEST(BeltGeometry, PointFrameIsRightHandedWithAlongInTheBeltsDirection) {
  const Vec3 normal = Vec3(0.0, 0.0, -1.0);
  const Vec3 u_in = Vec3(1.0, 0.0, -0.2).normalized(), u_out = Vec3(1.0, 0.1, 0.2).normalized();
  const BeltPointFrame frame = belt_point_frame(normal, u_in, u_out);
  EXPECT_NEAR(frame.across.cross(frame.along).dot(frame.normal), 1.0, 1e-12);
  EXPECT_NEAR(frame.across.dot(u_in + u_out), 0.0, 1e-12);
  EXPECT_GT(frame.along.dot(u_in + u_out), 0.0);
}

TEST(BeltGeometry, FrictionLimitsClipEachTangentialComponentAndDropAnOutwardPull) {
  BeltPointFrame frame; // e1 = x, e2 = y, e3 = z
  const Vec3 limited = friction_limited_point_force(frame, Vec3(30.0, -80.0, -100.0), 0.5, 0.2);
  EXPECT_DOUBLE_EQ(limited.x(), 20.0);  // 0.2 x 100
  EXPECT_DOUBLE_EQ(limited.y(), -50.0); // 0.5 x 100
  EXPECT_DOUBLE_EQ(limited.z(), -100.0);
  EXPECT_EQ(friction_limited_point_force(frame, Vec3(30.0, 10.0, 5.0), 0.5, 1.0), Vec3::Zero());
}

TEST(BeltGeometry, TieFrictionIsACircularConeWithOneCoefficientAndAtbsClippedComponentsWithTwo) {
  const Vec3 normal = Vec3::UnitZ();
  // The belts press the tie 100 N into its surface and pull it 60 N in x and 80 N in y.
  const Vec3 pull(60.0, 80.0, -100.0);
  TiePoint tie;
  tie.friction = 0.5;
  Vec3 limited = tie_friction_limited_force(tie, normal, pull, Vec3::UnitY());
  // |F_t| = 100 N clipped to 50 N along its own direction; the normal part passes whole.
  EXPECT_NEAR(limited.x(), 30.0, 1e-12);
  EXPECT_NEAR(limited.y(), 40.0, 1e-12);
  EXPECT_NEAR(limited.z(), -100.0, 1e-12);
  EXPECT_NEAR((tie_friction_excess(tie, normal, pull, Vec3::UnitY()) - (pull - limited)).norm(), 0.0, 1e-12);
  // Two coefficients in the frame of the strongest belt (pulling in +y): 0.1 along it, 1.0 across.
  tie.directional = true;
  tie.friction_along = 0.1;
  tie.friction_across = 1.0;
  limited = tie_friction_limited_force(tie, normal, pull, Vec3(0.0, 300.0, -40.0));
  EXPECT_NEAR(limited.x(), 60.0, 1e-12); // below 1.0 x 100: held
  EXPECT_NEAR(limited.y(), 10.0, 1e-12); // clipped to 0.1 x 100
  EXPECT_NEAR(limited.z(), -100.0, 1e-12);
  EXPECT_NEAR((tie_friction_excess(tie, normal, pull, Vec3(0.0, 300.0, -40.0)) - Vec3(0.0, 70.0, 0.0)).norm(), 0.0, 1e-12);
  // Pulled out of its surface a tie keeps the normal pull (it is held on its segment) and no friction.
  limited = tie_friction_limited_force(tie, normal, Vec3(5.0, 5.0, 20.0), Vec3::UnitY());
  EXPECT_NEAR((limited - Vec3(0.0, 0.0, 20.0)).norm(), 0.0, 1e-12);
}

} // namespace
} // namespace cvs
