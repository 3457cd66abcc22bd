// An inflating bag in a dynamic run (core/airbag_forces), against the closed forms of its gas
// supply: with nothing in its way the bag's gas volume is the delivered V_g(t) exactly, its centre
// travels s a, it is full at the closed form's time (a root, the integrator restarting), and then
// its pressure is pa (m_in(t) v_s / V_full)^g with v_s = V_g / m_in at full. With a body in its
// path, CVS-IV's 1980 bag (penetration not accommodated) steps to pa (V_full / (V_full - V_pen))^g
// at full, the report's 0 to 1.3 psi in 2 ms; ATB V.3's starts from zero.
#include "core/airbag_forces.hpp"

#include "core/airbag_deployment.hpp"
#include "core/airbag_penetration.hpp"
#include "core/simulate.hpp"
#include "tests/core/airbag_test_models.hpp"
#include "tests/core/test_models.hpp"
#include "tests/test_support/result_channels.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cvs {
namespace {

const Vec3 bag_axes(0.2, 0.3, 0.2);

// A bag deploying rearward (-x) from (0.5, 0, 0), fed by a supply able to deliver 2 % more than it
// holds, opening at 2 ms; a 10 kg sphere of radius `ball_radius` at `ball_at`, no gravity; the
// bag's outputs every `output_interval` s to 60 ms.
Model deploying_bag(double ball_radius, const Vec3& ball_at, bool accommodate, double output_interval = 5e-4) {
  Model model;
  model.name = "deploying_bag";
  model.gravity = Vec3::Zero();
  model.segments.push_back(test::sphere_segment("ball", 10.0, ball_radius));
  model.joints.push_back(test::make_joint("free", JointType::free, reference_frame, 0, Vec3::Zero(), Vec3::Zero()));
  JointInitialState start;
  start.position = ball_at;
  model.initial_state.push_back(start);
  Airbag bag;
  bag.name = "bag";
  bag.semi_axes = bag_axes;
  bag.orientation = Vec3(-1.0, -1.0, 1.0).asDiagonal(); // x rearward, a right-handed frame
  bag.polytropic_exponent = 1.4;
  bag.inflating = true;
  bag.deployment_point = Vec3(0.5, 0.0, 0.0);
  bag.accommodate_penetration_during_deployment = accommodate;
  bag.supply.deployment_time = 0.002;
  bag.supply.supply_gauge_pressure = 2.0e7;
  bag.supply.throat_area = 2.0e-4;
  bag.supply.cylinder_volume = 1.02 * ellipsoid_volume(bag_axes) * 1.4 * bag.supply.ambient_pressure /
                               (bag.supply.ambient_pressure + bag.supply.supply_gauge_pressure);
  AirbagContact contact;
  contact.name = "ball";
  contact.target = AirbagContact::Target::ellipsoid;
  bag.contacts.push_back(contact);
  model.airbags.push_back(bag);
  model.outputs.push_back(test::bag_output("bag", OutputRequest::Kind::airbag, {"pressure", "volume", "travel", "relative_volume_change"}));
  model.outputs.push_back(test::bag_output("bag.ball", OutputRequest::Kind::airbag_contact, {"depth"}, 0));
  model.solver.method = IntegrationMethod::adams;
  model.solver.relative_tolerance = 1e-10;
  model.solver.absolute_tolerance = 1e-12;
  model.solver.end_time = 0.06;
  model.solver.output_interval = output_interval;
  finalize_model(model);
  return model;
}

double scalar_value(const Results& results, const std::string& name) {
  if (const Scalar* scalar = results.find_scalar(name)) return scalar->value;
  ADD_FAILURE() << "no scalar " << name;
  return 0.0;
}

TEST(AirbagForces, BagWithNothingInItsWayDeploysAndFillsAsItsSupplysClosedFormsSayAnalytic) {
  const Model model = deploying_bag(0.01, Vec3(-2.0, 0.0, 0.0), true);
  const Airbag& bag = model.airbags[0];
  const double full_volume = ellipsoid_volume(bag_axes), gamma = bag.supply.heat_capacity_ratio;
  const double full_time =
      bag.supply.deployment_time + (std::pow(1.0 - 1.0 / 1.02, -(gamma - 1.0) / (2.0 * gamma)) - 1.0) / blowdown_rate(bag.supply);
  ASSERT_LT(full_time, 0.05);
  const Results results = simulate(model);
  EXPECT_NEAR(scalar_value(results, "bag.time_full"), full_time, 1e-9);
  const GasSupplyState at_full = gas_supply_state(bag.supply, full_time);
  const double specific_volume = at_full.delivered_volume / at_full.delivered_mass;
  const std::vector<double>& pressure = test::channel(results, "bag.pressure");
  const std::vector<double>& volume = test::channel(results, "bag.volume");
  const std::vector<double>& travel = test::channel(results, "bag.travel");
  for (std::size_t k = 0; k < results.time.size(); ++k) {
    const double t = results.time[k];
    const GasSupplyState gas = gas_supply_state(bag.supply, t);
    if (t < full_time) {
      EXPECT_NEAR(volume[k], gas.delivered_volume, 1e-12) << "t = " << t;
      EXPECT_NEAR(travel[k], std::cbrt(gas.delivered_volume / full_volume) * bag_axes.x(), 1e-12) << "t = " << t;
      EXPECT_EQ(pressure[k], 0.0) << "no pressure while deploying";
    } else {
      EXPECT_NEAR(volume[k], full_volume, 1e-12);
      const double expected =
          bag.ambient_pressure * std::pow(gas.delivered_mass * specific_volume / full_volume, gamma) - bag.ambient_pressure;
      EXPECT_NEAR(pressure[k], expected, 1e-9 * bag.ambient_pressure) << "t = " << t;
    }
  }
  EXPECT_GT(pressure.back(), 0.0) << "the supply's last 2 % pressurise the full bag";
  // It starts with no gas: its volume change is over the full bag's volume (not 0/0).
  const std::vector<double>& change = test::channel(results, "bag.relative_volume_change");
  for (std::size_t k = 0; k < results.time.size(); ++k) EXPECT_NEAR(change[k], volume[k] / full_volume, 1e-12);
  // Before the supply opens (2 ms) the bag is a point: the ball's depth is 0, not a NaN.
  EXPECT_EQ(test::channel(results, "bag.ball.depth").front(), 0.0);
}

TEST(AirbagForces, WithoutAccommodatingTheBodyTheFullBagsPressureStepsAsTheReportsDid) {
  // A sphere in the bag's path, 10 cm inside the full bag's rear surface.
  const double radius = 0.1;
  const Vec3 ball_at(0.5 - 2.0 * bag_axes.x() + 0.1 - radius, 0.0, 0.0);
  // Outputs every 10 us, so that the first after full shows the pressure there (the supply still
  // flows and pressurises the full bag within a fraction of a millisecond).
  const Results cvs_1980 = simulate(deploying_bag(radius, ball_at, false, 1e-5));
  const Results atb = simulate(deploying_bag(radius, ball_at, true, 1e-5));
  auto first_after_full = [](const Results& results) {
    const double full = scalar_value(results, "bag.time_full");
    const std::vector<double>& pressure = test::channel(results, "bag.pressure");
    for (std::size_t k = 0; k < results.time.size(); ++k)
      if (results.time[k] > full) return pressure[k];
    return -1.0;
  };
  const double step = first_after_full(cvs_1980), gradual = first_after_full(atb);
  // The step the penetration volume makes, pa ((V_full / (V_full - V_pen))^g - 1), with V_pen the
  // lens of a 10 cm depth: several kPa; ATB's bag starts from zero.
  EXPECT_GT(step, 2000.0);
  EXPECT_LT(gradual, 0.05 * step);
  EXPECT_LT(scalar_value(atb, "bag.time_full"), scalar_value(cvs_1980, "bag.time_full"))
      << "counting the body's volume fills the bag sooner";
}


// A pre-inflated bag fixed in the vehicle at the origin (no gravity), 3 kPa gauge at the start,
// with a flat panel ellipsoid pressing 2 cm into its front and a 10 kg ball of radius 0.1 m 2 cm
// into its rear, moving across the bag at `ball_speed` (m/s, along y); fabric friction `friction`.
Model panel_and_ball(double friction, double ball_speed) {
  Model model;
  model.name = "panel_and_ball";
  model.gravity = Vec3::Zero();
  test::add_free_ball(model, 10.0, 0.1, Vec3(-bag_axes.x() - 0.1 + 0.02, 0.0, 0.0), Vec3(0.0, ball_speed, 0.0));
  Airbag bag;
  bag.name = "bag";
  bag.semi_axes = bag_axes;
  bag.initial_gauge_pressure = 3000.0;
  bag.friction = friction;
  AirbagContact panel;
  panel.name = "panel";
  panel.target = AirbagContact::Target::panel;
  panel.panel_semi_axes = Vec3(0.01, 0.15, 0.1);
  panel.panel_center = Vec3(bag_axes.x() + 0.01 - 0.02, 0.0, 0.0);
  bag.contacts.push_back(panel);
  AirbagContact ball;
  ball.name = "ball";
  ball.target = AirbagContact::Target::ellipsoid;
  bag.contacts.push_back(ball);
  model.airbags.push_back(bag);
  for (const int contact : {0, 1})
    model.outputs.push_back(test::bag_output(contact == 0 ? "bag.panel" : "bag.ball", OutputRequest::Kind::airbag_contact,
                                             {"normal", "friction", "x", "y", "z", "area"}, contact));
  model.outputs.push_back(test::bag_output("bag", OutputRequest::Kind::airbag, {"pressure", "volume"}));
  model.solver.method = IntegrationMethod::adams;
  model.solver.end_time = 1e-3;
  model.solver.output_interval = 1e-3;
  finalize_model(model);
  return model;
}

TEST(AirbagForces, PanelEllipsoidTakesTheGaugePressureTimesItsLensAreaAndTheGasLosesItsLensVolumeAnalytic) {
  const Model model = panel_and_ball(0.0, 0.0);
  const Results results = simulate(model);
  const AirbagContact& panel = model.airbags[0].contacts[0];
  const PlacedEllipsoid bag{Vec3::Zero(), Mat3::Identity(), bag_axes};
  const BagPenetration pressed = ellipsoid_bag_penetration(bag, {panel.panel_center, panel.panel_axes, panel.panel_semi_axes});
  ASSERT_TRUE(pressed.in_contact());
  EXPECT_NEAR(pressed.depth, 0.02, 1e-9);
  const PlacedEllipsoid ball{model.initial_state[0].position, Mat3::Identity(), Vec3::Constant(0.1)};
  const BagPenetration ball_in = ellipsoid_bag_penetration(bag, ball);
  // At t = 0: 3 kPa, the gas the bag less both lenses, the panel's load p A along +x (out of the bag).
  EXPECT_NEAR(test::channel(results, "bag.pressure").front(), 3000.0, 1e-6);
  EXPECT_NEAR(test::channel(results, "bag.volume").front(), ellipsoid_volume(bag_axes) - pressed.volume - ball_in.volume, 1e-15);
  EXPECT_NEAR(test::channel(results, "bag.panel.normal").front(), 3000.0 * pressed.area, 1e-9);
  EXPECT_NEAR(test::channel(results, "bag.panel.x").front(), 3000.0 * pressed.area, 1e-9);
  EXPECT_NEAR(test::channel(results, "bag.panel.area").front(), pressed.area, 1e-15);
  EXPECT_NEAR(test::channel(results, "bag.ball.x").front(), -3000.0 * ball_in.area, 1e-9);
  // The pressure pushes the ball away, and the gas expands into the room it leaves.
  EXPECT_LT(test::channel(results, "bag.pressure").back(), 3000.0);
}

TEST(AirbagForces, FabricFrictionOnABodySlidingFasterThanTheRampIsMuTimesThePressureForceAgainstTheSlip) {
  // 1 m/s across the bag, beyond ATB's 10 in/s ramp: mu p A against +y; the panel does not move.
  const Results results = simulate(panel_and_ball(0.3, 1.0));
  const double normal = test::channel(results, "bag.ball.normal").front();
  ASSERT_GT(normal, 0.0);
  EXPECT_NEAR(test::channel(results, "bag.ball.friction").front(), 0.3 * normal, 1e-9 * normal);
  EXPECT_NEAR(test::channel(results, "bag.ball.y").front(), -0.3 * normal, 1e-9 * normal);
  EXPECT_EQ(test::channel(results, "bag.panel.friction").front(), 0.0);
  // Slower than the ramp: the contacts' ramp, (v / V)(2 - v / V) of the full friction.
  const Results slow = simulate(panel_and_ball(0.3, 0.1));
  const double slow_normal = test::channel(slow, "bag.ball.normal").front(), ratio = 0.1 / 0.254;
  EXPECT_NEAR(test::channel(slow, "bag.ball.friction").front(), 0.3 * slow_normal * ratio * (2.0 - ratio), 1e-9 * slow_normal);
}

} // namespace
} // namespace cvs
