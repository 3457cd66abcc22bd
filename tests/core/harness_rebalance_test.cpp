#include "core/harness_rebalance.hpp"

#include "core/belt_geometry.hpp"
#include "tests/core/harness_test_models.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cvs {
namespace {

using test::body_points;
using test::capstan_rig;
using test::linear_webbing;
using test::pulled_force;
using test::straight_belt;
using test::total_slip;

// The belt's pull on each of its points in play, split into its part along the surface normal
// (pressing, > 0) and the rest.
struct PointPull {
  double pressing = 0.0, tangential = 0.0;
};
std::vector<PointPull> point_pulls(const Model& model, const State& state, int belt) {
  const HarnessBelt& model_belt = model.harnesses[0].belts[belt];
  const BeltWorkspace& work = state.harnesses[0].belts[belt];
  std::vector<PointPull> pulls;
  for (std::size_t k = 1; k + 1 < work.play.size(); ++k) {
    const int v = work.play[k];
    const BeltStretchWorkspace& in = work.stretches[work.play[k - 1]];
    const BeltStretchWorkspace& out = work.stretches[v];
    const Vec3 pull = out.force * out.direction - in.force * in.direction;
    const BeltPoint& point = model_belt.points[v - 1];
    const Vec3 normal = state.segments[point.segment].attitude.transpose() *
                        ellipsoid_outward_normal(model.segments[point.segment].ellipsoids[point.ellipsoid],
                                                 work.vertices[v].local);
    pulls.push_back({-pull.dot(normal), (pull - pull.dot(normal) * normal).norm()});
  }
  return pulls;
}

// A belt over the top of a sphere of radius 0.1 m (Z down: the top is z = -0.1) between vehicle
// anchors, its points placed unevenly and off the belt's plane.
Model belt_over_sphere(double friction_along, double friction_across, double slack) {
  Model model = test::belt_rig(Vec3::Constant(0.1), Vec3(0.0, 0.0, 1.0));
  const std::string harness_name = "over_sphere";
  HarnessBelt belt;
  belt.name = "belt";
  belt.first = test::vehicle_anchor(Vec3(-0.3, 0.0, 0.05));
  belt.last = test::vehicle_anchor(Vec3(0.3, 0.0, 0.05));
  std::vector<Vec3> positions;
  const double degrees[] = {-50.0, -30.0, -5.0, 10.0, 35.0, 50.0};
  const double off_plane[] = {0.0, 0.01, 0.0, -0.02, 0.0, 0.01};
  for (int i = 0; i < 6; ++i) {
    const double a = degrees[i] * std::numbers::pi / 180.0;
    positions.push_back(Vec3(0.1 * std::sin(a), off_plane[i], -0.1 * std::cos(a)));
  }
  belt.points = body_points(positions, friction_along, friction_across);
  belt.webbing = linear_webbing(1e5);
  belt.slack = slack;
  test::wear_belt(model, harness_name, belt, 1e-6, 200);
  return model;
}

TEST(HarnessRebalance, FrictionlessBeltOverASphereEndsWithEqualStrainsAndPointForcesOnTheNormals) {
  const Model model = belt_over_sphere(0.0, 0.0, -0.005);
  const State state = test::settled_state(model);
  const BeltWorkspace& work = state.harnesses[0].belts[0];
  ASSERT_EQ(work.play.size(), 8u) << "every point lies on the sphere";
  double lowest = 1.0, highest = 0.0;
  for (std::size_t k = 0; k + 1 < work.play.size(); ++k) {
    lowest = std::min(lowest, work.stretches[work.play[k]].strain);
    highest = std::max(highest, work.stretches[work.play[k]].strain);
  }
  EXPECT_GT(lowest, 0.0);
  EXPECT_LT(highest - lowest, 1e-4 * highest) << "strains " << lowest << " to " << highest;
  for (const PointPull& pull : point_pulls(model, state, 0)) {
    EXPECT_GT(pull.pressing, 0.0);
    EXPECT_LT(pull.tangential, 1e-3 * pull.pressing);
  }
  // The points came into the belt's plane y = 0 (the great circle through both anchors).
  for (int v = 1; v <= 6; ++v) EXPECT_NEAR(work.vertices[v].local.y(), 0.0, 1e-5);
}

// A slack belt carries nothing, so nothing moves its points: moved by the wrap's geometry alone
// they crowded together, and a stretch of 1.6 mm drained to no webbing held 111 kN on the
// belted sled's pelvis.
TEST(HarnessRebalance, SlackBeltsPointsStayWhereTheyLieOnTheirSurface) {
  const Model model = belt_over_sphere(0.5, 1.0, 0.2);
  State state = test::settled_state(model);
  const BeltWorkspace& work = state.harnesses[0].belts[0];
  ASSERT_EQ(work.play.size(), 8u);
  std::vector<Vec3> before;
  for (const BeltVertexWorkspace& vertex : work.vertices) before.push_back(vertex.local);
  // The sphere 1 cm aside, the belt still slack: a taut belt's points would slide to wrap it
  // symmetrically again.
  test::set_free_position(model, state, 0, Vec3(0.01, 0.0, 0.0));
  double move = 0.0;
  rebalance_harness(model, state, 0, 200, 1e-9, move);
  for (std::size_t k = 0; k + 1 < work.play.size(); ++k) EXPECT_EQ(work.stretches[work.play[k]].force, 0.0);
  for (int v = 1; v <= 6; ++v) EXPECT_EQ(work.vertices[v].local, before[v]) << "point " << v;
  EXPECT_EQ(total_slip(work), 0.0);
  EXPECT_EQ(move, 0.0);
}

TEST(HarnessRebalance, BelowTheFrictionLimitNothingSlips) {
  const Model model = capstan_rig(8, 0.5, -0.002);
  State state = test::settled_state(model);
  const double before = state.harnesses[0].belts[0].end_force[1];
  ASSERT_GT(before, 100.0);
  test::set_free_position(model, state, 1, Vec3(0.05, 0.0, 0.5 + 1e-5));
  double move = 0.0;
  rebalance_harness(model, state, 0, 500, 1e-9, move);
  const BeltWorkspace& work = state.harnesses[0].belts[0];
  EXPECT_GT(work.end_force[1], before + 1.0) << "the pull rose";
  EXPECT_EQ(total_slip(work), 0.0);
  EXPECT_LT(work.end_force[0], before + 1e-6 * before) << "and did not reach the far end";
}

TEST(HarnessRebalance, SlippingBeltFollowsTheCapstanLawWithinFivePercentForEightPoints) {
  const double mu = 0.5, theta = std::numbers::pi / 2.0;
  for (int points : {8, 16}) {
    const Model model = capstan_rig(points, mu, -0.002);
    State state = test::settled_state(model);
    test::pull_capstan_down(model, state);
    const BeltWorkspace& work = state.harnesses[0].belts[0];
    EXPECT_GT(total_slip(work), 1e-3) << "the webbing slipped";
    const double ratio = work.end_force[1] / work.end_force[0];
    EXPECT_NEAR(ratio / std::exp(mu * theta), 1.0, 0.05) << points << " points: T_high / T_low = " << ratio;
    // Every point on its friction limit: pull along the surface = mu times the pressing pull.
    for (const PointPull& pull : point_pulls(model, state, 0)) EXPECT_NEAR(pull.tangential, mu * pull.pressing, 1e-3 * pull.pressing);
  }
}

TEST(HarnessRebalance, SlackGivesNoForceUntilTakenUpAnalytic) {
  const Model model = straight_belt(0.02, {});
  State state = test::settled_state(model);
  EXPECT_NEAR(state.harnesses[0].belts[0].stretches[0].reference_length, 1.02, 1e-12);
  EXPECT_EQ(pulled_force(model, state, 0.5), 0.0);
  EXPECT_EQ(pulled_force(model, state, 0.519), 0.0);
  EXPECT_NEAR(pulled_force(model, state, 0.54), 1e5 * (1.04 / 1.02 - 1.0), 1e-9);
}

TEST(HarnessRebalance, LimiterHoldsItsForceKeepsItsStrokeAndReloadsOnlyPastItAnalytic) {
  const Model model = straight_belt(0.0, {1000.0, 1.0});
  State state = test::settled_state(model);
  for (int step = 1; step <= 30; ++step) pulled_force(model, state, 0.5 + 1e-3 * step);
  const BeltWorkspace& work = state.harnesses[0].belts[0];
  EXPECT_NEAR(work.end_force[0], 1000.0, 1e-6);
  // On the plateau the strain is 0.01: L0 = 1.03 / 1.01.
  EXPECT_NEAR(work.stroke[0], 1.03 / 1.01 - 1.0, 1e-9);
  EXPECT_EQ(pulled_force(model, state, 0.515), 0.0) << "unloaded";
  EXPECT_NEAR(work.stroke[0], 1.03 / 1.01 - 1.0, 1e-9) << "the stroke is kept";
  EXPECT_EQ(pulled_force(model, state, 0.5198), 0.0) << "no force before the stroke is taken up";
  EXPECT_NEAR(pulled_force(model, state, 0.525), 1e5 * (1.025 * 1.01 / 1.03 - 1.0), 1e-6);
}

TEST(HarnessRebalance, LimiterBottomsOutAtItsLargestStrokeAnalytic) {
  const Model model = straight_belt(0.0, {1000.0, 0.01});
  State state = test::settled_state(model);
  double force = 0.0;
  for (int step = 1; step <= 30; ++step) force = pulled_force(model, state, 0.5 + 1e-3 * step);
  EXPECT_NEAR(state.harnesses[0].belts[0].stroke[0], 0.01, 1e-12);
  EXPECT_NEAR(force, 1e5 * (1.03 / 1.01 - 1.0), 1e-6);
}

TEST(HarnessRebalance, TiePointSettlesInsideItsFrictionCone) {
  // Two belts from vehicle anchors each over one point of a sphere to a tie on its top; the
  // stretch from each point to the tie is a chord, so the pulls press the tie into the surface.
  Model model = test::belt_rig(Vec3::Constant(0.1), Vec3(0.0, 0.0, 1.0));
  Harness harness;
  harness.name = "two_belts";
  TiePoint tie;
  tie.name = "latch";
  tie.position = Vec3(0.0, 0.0, -0.1);
  tie.friction = 0.3;
  harness.ties.push_back(tie);
  for (double side : {-1.0, 1.0}) {
    HarnessBelt belt;
    belt.name = side < 0 ? "left" : "right";
    belt.first = test::vehicle_anchor(Vec3(0.4 * side, side > 0 ? 0.1 : 0.0, 0.0));
    belt.last = test::tie_end(0);
    belt.points = body_points({Vec3(0.07 * side, side > 0 ? 0.01 : 0.0, -0.07)}, 0.5, 1.0);
    belt.webbing = linear_webbing(1e5);
    belt.slack = side < 0 ? -0.004 : -0.001;
    harness.belts.push_back(belt);
  }
  harness.tolerance = 1e-9;
  harness.max_iterations = 500;
  model.harnesses.push_back(harness);
  finalize_model(model);
  State state = test::settled_state(model);
  const TieWorkspace& tie_work = state.harnesses[0].ties[0];
  EXPECT_GT((tie_work.local - Vec3(0.0, 0.0, -0.1)).norm(), 1e-3) << "the unequal pulls slid it";
  Vec3 pull = Vec3::Zero();
  for (const BeltWorkspace& belt : state.harnesses[0].belts) {
    const BeltStretchWorkspace& last = belt.stretches[belt.play[belt.play.size() - 2]];
    pull -= last.force * last.direction;
  }
  const Vec3 normal = ellipsoid_outward_normal(model.segments[0].ellipsoids[0], tie_work.local);
  const double pressing = -pull.dot(normal);
  const double tangential = (pull - pull.dot(normal) * normal).norm();
  ASSERT_GT(pressing, 10.0);
  EXPECT_NEAR(tangential, 0.3 * pressing, 1e-3 * pressing) << "it stopped on its cone";
}

} // namespace
} // namespace cvs
