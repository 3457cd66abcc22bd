// The standard two-point belt (ATB BELTRT) against the geometry of a belt over a sphere: tangent
// length sqrt(d^2 - r^2) and wrap arc r (beta - acos(r / d)) for an anchor at distance d whose
// direction makes beta with the fixed point's; slack, the frictionless equal pull, the sides
// parting under friction, and the run stopping where the fixed point leaves the tangent points.
#include "core/standard_belt_forces.hpp"

#include "core/simulate.hpp"
#include "tests/core/harness_test_models.hpp"
#include "tests/test_support/result_channels.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cvs {
namespace {

constexpr double radius = 0.1;     // m, the sphere
constexpr double stiffness = 2.0e4; // N per unit strain

// Length from an anchor at `anchor` (sphere's centre at the origin) to the fixed point `fixed`
// on the sphere, in their common plane through the centre: tangent line and wrap arc.
double side_length_over_sphere(const Vec3& anchor, const Vec3& fixed) {
  const double d = anchor.norm();
  const double beta = std::acos(anchor.normalized().dot(fixed.normalized()));
  return std::sqrt(d * d - radius * radius) + radius * (beta - std::acos(radius / d));
}

// The sphere "body" and the "puller" holding both anchors (A at (0.3, -0.4, 0), B at (0.3, 0.4, 0)
// from the sphere's centre at the start); the fixed point at the sphere's back, (-r, 0, 0).
Model sphere_belt_rig(double slack, bool friction) {
  Model model = test::belt_rig(Vec3::Constant(radius), Vec3(0.3, 0.0, 0.0));
  StandardBelt belt;
  belt.name = "lap";
  belt.segment = 0;
  belt.ellipsoid = 0;
  belt.fixed_point = Vec3(-radius, 0.0, 0.0);
  belt.anchor_a = {1, Vec3(0.0, -0.4, 0.0)};
  belt.anchor_b = {1, Vec3(0.0, 0.4, 0.0)};
  belt.webbing = test::linear_webbing(stiffness);
  belt.slack = slack;
  belt.friction = friction;
  model.standard_belts.push_back(belt);
  finalize_model(model);
  return model;
}

State started(const Model& model) {
  State state = make_state(model);
  compute_kinematics(model, state);
  initialize_standard_belts(model, state);
  return state;
}

// Both sides' lengths with the puller at x = 0.3 + dx, y = dy.
std::array<double, 2> sides_after_move(double dx, double dy) {
  const Vec3 fixed(-radius, 0.0, 0.0);
  return {side_length_over_sphere(Vec3(0.3 + dx, -0.4 + dy, 0.0), fixed),
          side_length_over_sphere(Vec3(0.3 + dx, 0.4 + dy, 0.0), fixed)};
}

TEST(StandardBeltForces, PathOverASphereHasTheTangentLengthAndWrapArcAnalytic) {
  const Model model = sphere_belt_rig(0.0, false);
  State state = started(model);
  const StandardBeltWorkspace& work = state.standard_belts[0];
  const std::array<double, 2> expected = sides_after_move(0.0, 0.0);
  EXPECT_NEAR(work.side_length[0], expected[0], 1e-9);
  EXPECT_NEAR(work.side_length[1], expected[1], 1e-9);
  EXPECT_NEAR(work.reference_length, expected[0] + expected[1], 1e-9) << "no slack: L0 = L";
  // The tangent points lie on the sphere with the anchors' lines tangent there.
  for (int side = 0; side < 2; ++side) {
    const Vec3& tangent = work.tangent_point[side];
    EXPECT_NEAR(tangent.norm(), radius, 1e-9);
    EXPECT_NEAR(tangent.dot(work.anchor_point[side] - tangent), 0.0, 1e-9);
  }
}

TEST(StandardBeltForces, SlackGivesNoForceUntilTakenUpThenBothSidesPullWithTheWholeBeltsStrain) {
  const double slack = 0.02;
  const Model model = sphere_belt_rig(slack, false);
  State state = started(model);
  const std::array<double, 2> start = sides_after_move(0.0, 0.0);
  const double reference = start[0] + start[1] + slack;
  EXPECT_NEAR(state.standard_belts[0].reference_length, reference, 1e-12);
  // 5 mm pulls out about 8 mm of belt: still slack.
  test::set_free_position(model, state, 1, Vec3(0.305, 0.0, 0.0));
  state.segments[0].external_force.setZero();
  apply_standard_belt_forces(model, state);
  EXPECT_EQ(state.standard_belts[0].force[0], 0.0);
  EXPECT_EQ(state.segments[0].external_force.norm(), 0.0);
  // 3 cm: taut; F_A = F_B = k (L / L0 - 1), the body pulled towards both anchors.
  test::set_free_position(model, state, 1, Vec3(0.33, 0.02, 0.0));
  state.segments[0].external_force.setZero();
  apply_standard_belt_forces(model, state);
  const std::array<double, 2> moved = sides_after_move(0.03, 0.02);
  const double force = stiffness * ((moved[0] + moved[1]) / reference - 1.0);
  ASSERT_GT(force, 0.0);
  const StandardBeltWorkspace& work = state.standard_belts[0];
  EXPECT_NEAR(work.force[0], force, 1e-6);
  EXPECT_NEAR(work.force[1], force, 1e-6) << "frictionless: equal pull on both sides";
  Vec3 pull = Vec3::Zero();
  for (int side = 0; side < 2; ++side)
    pull += force * (work.anchor_point[side] - work.tangent_point[side]).normalized();
  EXPECT_NEAR((state.segments[0].external_force.tail<3>() - pull).norm(), 0.0, 1e-6);
  // The puller takes the reaction.
  EXPECT_NEAR((state.segments[1].external_force.tail<3>() + pull).norm(), 0.0, 1e-6);
}

TEST(StandardBeltForces, WithFrictionTheSidesKeepTheirOwnReferenceLengthsOnceTaut) {
  for (const bool friction : {false, true}) {
    const Model model = sphere_belt_rig(0.0, friction);
    State state = started(model);
    // Taut at a common strain, accepted: with friction the sides part here.
    test::set_free_position(model, state, 1, Vec3(0.31, 0.0, 0.0));
    ASSERT_EQ(accept_standard_belt_step(model, state), "");
    const std::array<double, 2> at_take_up = sides_after_move(0.01, 0.0);
    const std::array<double, 2> start = sides_after_move(0.0, 0.0);
    const double reference = start[0] + start[1];
    // Then the puller moves sideways: side A lengthens, side B shortens.
    test::set_free_position(model, state, 1, Vec3(0.31, 0.03, 0.0));
    compute_standard_belts(model, state);
    const std::array<double, 2> after = sides_after_move(0.01, 0.03);
    const StandardBeltWorkspace& work = state.standard_belts[0];
    if (!friction) {
      const double force = stiffness * ((after[0] + after[1]) / reference - 1.0);
      EXPECT_NEAR(work.force[0], force, 1e-6);
      EXPECT_NEAR(work.force[1], force, 1e-6);
      continue;
    }
    const double scale = reference / (at_take_up[0] + at_take_up[1]);
    for (int side = 0; side < 2; ++side)
      EXPECT_NEAR(work.force[side], stiffness * std::max(0.0, after[side] / (at_take_up[side] * scale) - 1.0), 1e-6)
          << "side " << side;
    EXPECT_GT(work.force[1], work.force[0]) << "the side whose anchor moved away pulls harder";
  }
}

TEST(StandardBeltForces, RunStopsWhereTheFixedPointReachesATangentPointAndKeepsItsResultsAnalytic) {
  // The sphere spins at 2 rad/s about z with the belt slack (no force): the fixed point turns
  // towards anchor A's tangent point, reached after (beta - acos(r / d)) / omega.
  Model model = sphere_belt_rig(1.0, false);
  const double omega = 2.0;
  model.initial_state[0].angular_velocity = Vec3(0.0, 0.0, omega);
  model.solver.method = IntegrationMethod::adams;
  model.solver.relative_tolerance = 1e-10;
  model.solver.absolute_tolerance = 1e-12;
  model.solver.max_step = 1e-3;
  model.solver.end_time = 1.0;
  model.solver.output_interval = 1e-3;
  OutputRequest request;
  request.name = "belt.lap";
  request.kind = OutputRequest::Kind::standard_belt;
  request.standard_belt = 0;
  request.components = {"force", "wrap_margin"};
  model.outputs.push_back(request);
  finalize_model(model);
  const Vec3 anchor(0.3, -0.4, 0.0);
  const double start_margin = std::acos(anchor.normalized().dot(Vec3(-1.0, 0.0, 0.0))) - std::acos(radius / anchor.norm());
  const double failure_time = start_margin / omega;
  const Results results = simulate(model);
  ASSERT_FALSE(results.solver.stopped_early.empty()) << "the run should stop";
  EXPECT_NE(results.solver.stopped_early.find("standard belt lap"), std::string::npos) << results.solver.stopped_early;
  EXPECT_NE(results.solver.stopped_early.find("outside the tangent points"), std::string::npos);
  char when[32];
  std::snprintf(when, sizeof when, "at t = %.2f", failure_time);
  EXPECT_NE(results.solver.stopped_early.find(when), std::string::npos) << results.solver.stopped_early << " vs " << when;
  // The results run up to the failure, every channel as long as the time.
  ASSERT_FALSE(results.time.empty());
  EXPECT_LE(results.time.back(), failure_time + 1e-3);
  EXPECT_GE(results.time.back(), failure_time - 2e-3);
  const std::vector<double>& margin = test::channel(results, "belt.lap.wrap_margin");
  ASSERT_EQ(margin.size(), results.time.size());
  for (std::size_t k = 0; k < margin.size(); k += 50)
    EXPECT_NEAR(margin[k], start_margin - omega * results.time[k], 1e-6) << "t = " << results.time[k];
  for (double force : test::channel(results, "belt.lap.force")) EXPECT_EQ(force, 0.0);
}

TEST(StandardBeltForces, AnAnchorInsideTheEllipsoidAtTheStartIsRefusedNamingTheBelt) {
  Model model = sphere_belt_rig(0.0, false);
  model.standard_belts[0].anchor_a = {reference_frame, Vec3(0.05, 0.0, 0.0)};
  State state = make_state(model);
  compute_kinematics(model, state);
  try {
    initialize_standard_belts(model, state);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("standard belt lap"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("anchor A lies inside"), std::string::npos) << error.what();
  }
}

} // namespace
} // namespace cvs
