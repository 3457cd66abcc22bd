// The bag as a rigid body (core/airbag_body, core/airbag_forces): its mass and moments from the
// fabric and the gas; the pressure's forces on a body and on the bag are equal and opposite, so
// with nothing else acting the pair keeps its momentum; and while it deploys the vehicle holds it
// still against gravity and the vehicle's deceleration.
#include "core/airbag_body.hpp"

#include "core/airbag_penetration.hpp"
#include "core/simulate.hpp"
#include "tests/core/airbag_test_models.hpp"
#include "tests/core/test_models.hpp"
#include "tests/test_support/result_channels.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cvs {
namespace {

const Vec3 free_bag_axes(0.2, 0.3, 0.2);

// A pre-inflated 3 kPa bag with a body at the origin and a 10 kg ball of radius 0.1 m just
// touching its rear (-x), moving into it at 3 m/s; no gravity.
Model ball_into_free_bag(double friction) {
  Model model;
  model.name = "ball_into_free_bag";
  model.gravity = Vec3::Zero();
  test::add_free_ball(model, 10.0, 0.1, Vec3(-free_bag_axes.x() - 0.1 + 1e-4, 0.01, 0.0), Vec3(3.0, 0.0, 0.0));
  Airbag bag;
  bag.name = "bag";
  bag.semi_axes = free_bag_axes;
  bag.initial_gauge_pressure = 3000.0;
  bag.mass = 0.9;
  bag.friction = friction;
  AirbagContact ball;
  ball.name = "ball";
  ball.target = AirbagContact::Target::ellipsoid;
  bag.contacts.push_back(ball);
  model.airbags.push_back(bag);
  add_airbag_body(model, 0);
  for (const char* segment : {"ball", "bag_body"}) {
    OutputRequest velocity;
    velocity.name = std::string(segment) + ".velocity";
    velocity.kind = OutputRequest::Kind::segment_velocity;
    velocity.segment = segment == std::string("ball") ? 0 : 1;
    velocity.components = {"x", "y", "z"};
    model.outputs.push_back(velocity);
  }
  model.outputs.push_back(test::bag_output("bag", OutputRequest::Kind::airbag, {"pressure"}));
  model.solver.method = IntegrationMethod::adams;
  model.solver.relative_tolerance = 1e-10;
  model.solver.absolute_tolerance = 1e-12;
  model.solver.end_time = 0.04;
  model.solver.output_interval = 1e-3;
  finalize_model(model);
  return model;
}

// The bag's body recorded by its position ("bag_body.position") instead of its velocity.
void record_bag_body_position(Model& model) {
  for (OutputRequest& output : model.outputs)
    if (output.kind == OutputRequest::Kind::segment_velocity && output.segment == 1) {
      output.kind = OutputRequest::Kind::segment_position;
      output.name = "bag_body.position";
    }
}

TEST(AirbagBody, MassIsTheFabricsAndTheGasAndTheMomentsASolidGasInAShell) {
  const Model model = ball_into_free_bag(0.0);
  const Segment& body = model.segments[model.airbags[0].body_segment];
  const double gas = (101325.0 + 3000.0) * ellipsoid_volume(free_bag_axes) / (287.05 * 293.15);
  EXPECT_NEAR(airbag_gas_mass(model.airbags[0]), gas, 1e-12);
  EXPECT_NEAR(body.mass, gas + 0.9, 1e-12);
  const double per_mass = (gas + 5.0 / 3.0 * 0.9) / 5.0;
  EXPECT_NEAR(body.principal_moments.x(), per_mass * (0.09 + 0.04), 1e-12);
  EXPECT_NEAR(body.principal_moments.y(), per_mass * (0.04 + 0.04), 1e-12);
  EXPECT_EQ(body.name, "bag_body");
  EXPECT_EQ(model.joints.back().type, JointType::free);
}

TEST(AirbagBody, BallAndFreeBagKeepTheirMomentumThroughThePressureAndTheFrictionAnalytic) {
  for (const double friction : {0.0, 0.3}) {
    const Model model = ball_into_free_bag(friction);
    const Results results = simulate(model);
    const double ball_mass = model.segments[0].mass, bag_mass = model.segments[1].mass;
    ASSERT_GT(test::channel(results, "bag.pressure").back(), 0.0);
    for (const char* axis : {"x", "y"}) {
      const std::vector<double>& ball = test::channel(results, std::string("ball.velocity.") + axis);
      const std::vector<double>& bag = test::channel(results, std::string("bag_body.velocity.") + axis);
      for (std::size_t k = 0; k < results.time.size(); ++k)
        EXPECT_NEAR(ball_mass * ball[k] + bag_mass * bag[k], ball_mass * ball.front(), 1e-6) << axis << " at " << results.time[k];
    }
    // The bag has taken some of the ball's speed.
    EXPECT_GT(test::channel(results, "bag_body.velocity.x").back(), 0.1);
    EXPECT_LT(test::channel(results, "ball.velocity.x").back(), 2.9);
  }
}

TEST(AirbagBody, DeployingBagsBodyStaysWhereTheFullBagWillBeAgainstGravityAndThePulse) {
  Model model = ball_into_free_bag(0.0);
  model.gravity = Vec3(0.0, 0.0, standard_gravity);
  model.vehicle.kind = VehicleMotion::Kind::half_sine;
  model.vehicle.initial_speed = 13.4;
  model.vehicle.duration = 0.1;
  model.initial_state[0].position = Vec3(-2.0, 0.0, 0.0); // the ball far away
  model.initial_state[0].linear_velocity = Vec3::Zero();
  Airbag& bag = model.airbags[0];
  bag.inflating = true;
  bag.initial_gauge_pressure = 0.0;
  bag.orientation = Vec3(-1.0, -1.0, 1.0).asDiagonal();
  bag.deployment_point = Vec3(0.5, 0.0, 0.0);
  bag.supply.supply_gauge_pressure = 2.0e7;
  bag.supply.throat_area = 2.0e-4;
  bag.supply.cylinder_volume = 0.9 * ellipsoid_volume(free_bag_axes) * 1.4 * bag.supply.ambient_pressure /
                               (bag.supply.ambient_pressure + bag.supply.supply_gauge_pressure);
  // Rebuild the body for the inflating bag: its start is the full bag out from the deployment point.
  model.segments.pop_back();
  model.joints.pop_back();
  model.initial_state.pop_back();
  record_bag_body_position(model);
  add_airbag_body(model, 0);
  finalize_model(model);
  // The supply holds 90 % of the bag: it never fills, and its body stays put.
  const Results results = simulate(model);
  EXPECT_LT(test::scalar(results, "bag.time_full"), 0.0);
  const Vec3 rest = bag.deployment_point + free_bag_axes.x() * Vec3(-1.0, 0.0, 0.0);
  for (std::size_t k = 0; k < results.time.size(); ++k) {
    EXPECT_NEAR(test::channel(results, "bag_body.position.x")[k], rest.x(), 1e-9) << results.time[k];
    EXPECT_NEAR(test::channel(results, "bag_body.position.z")[k], rest.z(), 1e-9) << results.time[k];
  }
}

TEST(AirbagBody, TieSpringMakesTheFreeBagOscillateAtTheSquareRootOfKOverMAnalytic) {
  // The ball far away, the bag launched along its axis: the spring at its -x end pulls through
  // its CG, x(t) = (v0 / w) sin(w t).
  Model model = ball_into_free_bag(0.0);
  model.initial_state[0].position = Vec3(-2.0, 0.0, 0.0);
  model.initial_state[0].linear_velocity = Vec3::Zero();
  model.airbags[0].tie_stiffness = 2000.0;
  model.initial_state[1].linear_velocity = Vec3(0.5, 0.0, 0.0);
  record_bag_body_position(model);
  finalize_model(model);
  const Results results = simulate(model);
  const double omega = std::sqrt(2000.0 / model.segments[1].mass);
  for (std::size_t k = 0; k < results.time.size(); ++k)
    EXPECT_NEAR(test::channel(results, "bag_body.position.x")[k], 0.5 / omega * std::sin(omega * results.time[k]), 1e-8)
        << results.time[k];
}

} // namespace
} // namespace cvs
