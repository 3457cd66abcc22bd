// joint_hysteresis: while |angle| decreases the spring torque is scaled by 1 - h x (2 - x),
// x = min(1, |rate| / full_rate); loading is untouched.
#include "core/effects/effect_library.hpp"

#include "core/joint_characteristics.hpp"
#include "core/simulate.hpp"
#include "core/state.hpp"
#include "tests/core/effects/pin_torque.hpp"
#include "tests/core/test_models.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace cvs {
namespace {

using std::numbers::pi;

EffectParameters hysteresis(double loss, double full_rate) { return test::effect_parameters({loss, full_rate}); }

// A pure rotor on a pin, no gravity, with a CVS spring.
Model rotor(const JointSpring& spring, double angle, double rate) {
  Model model = test::pin_rotor(1.0, angle, rate);
  model.joints[0].axes[0].spring = spring;
  return model;
}

JointSpring stiffening_spring() { return {.linear = 100.0, .quadratic = 800.0, .stop = 0.15}; }

TEST(JointHysteresis, UnloadingReturnsOneMinusTheLossOfTheLoadingWork) {
  // theta = A sin(w t) prescribed: the work into the spring from 0 to A is the loading energy
  // E = integral of the CVS torque; back from A to 0 the joint returns (1 - h) E up to the short
  // stretch near the turning point where |rate| < full_rate (A - theta < V^2 / (2 w^2 A)).
  const double loss = 0.3, full_rate = 0.5 * degree, amplitude = 0.4, w = 2.0 * pi;
  Model model = rotor(stiffening_spring(), 0.0, 0.0);
  enable_effect(model, {"joint_hysteresis", "pivot", hysteresis(loss, full_rate)});
  State state = make_state(model);
  const int steps = 20000;
  const double quarter = 0.25 * 2.0 * pi / w, dt = quarter / steps;
  double loading = 0.0, unloading = 0.0;
  // Midpoint rule on T dtheta/dt dt over the first and second quarter periods.
  for (int n = 0; n < 2 * steps; ++n) {
    const double t = (n + 0.5) * dt;
    const double angle = amplitude * std::sin(w * t), rate = amplitude * w * std::cos(w * t);
    const double power = test::pin_torque_at(model, state, angle, rate) * rate;
    (n < steps ? loading : unloading) += power * dt;
  }
  const double stored = spring_potential(stiffening_spring(), amplitude); // the loading curve's energy
  EXPECT_NEAR(loading, stored, 1e-6 * stored);
  EXPECT_NEAR(-unloading, (1.0 - loss) * stored, 1e-3 * (1.0 - loss) * stored);
  RecordProperty("returned_fraction", ::testing::PrintToString(-unloading / loading));
  // The same on the negative side (third and fourth quarters by symmetry of the law).
  double negative_unloading = 0.0;
  for (int n = 0; n < steps; ++n) {
    const double t = 3.0 * quarter + (n + 0.5) * dt; // from -A back to 0
    const double angle = amplitude * std::sin(w * t), rate = amplitude * w * std::cos(w * t);
    negative_unloading += test::pin_torque_at(model, state, angle, rate) * rate * dt;
  }
  EXPECT_NEAR(-negative_unloading, (1.0 - loss) * stored, 1e-3 * (1.0 - loss) * stored);
}

TEST(JointHysteresis, LoadingIsUntouchedAndTheRampKeepsTheTorqueContinuous) {
  const double loss = 0.4, full_rate = 0.2;
  JointSpring spring;
  spring.linear = 50.0;
  Model model = rotor(spring, 0.0, 0.0);
  enable_effect(model, {"joint_hysteresis", "pivot", hysteresis(loss, full_rate)});
  State state = make_state(model);
  const double angle = 0.3, cvs = 50.0 * angle;
  EXPECT_NEAR(test::pin_torque_at(model, state, angle, 1.0), cvs, 1e-12);          // loading
  EXPECT_NEAR(test::pin_torque_at(model, state, -angle, -1.0), -cvs, 1e-12);       // loading, other side
  EXPECT_NEAR(test::pin_torque_at(model, state, angle, 0.0), cvs, 1e-12);          // at the turning point
  EXPECT_NEAR(test::pin_torque_at(model, state, angle, -0.1), cvs * (1 - loss * 0.75), 1e-12); // half ramp
  EXPECT_NEAR(test::pin_torque_at(model, state, angle, -1.0), cvs * (1 - loss), 1e-12);        // full loss
  EXPECT_NEAR(test::pin_torque_at(model, state, -angle, 1.0), -cvs * (1 - loss), 1e-12);
  EXPECT_NEAR(test::pin_torque_at(model, state, angle, -1e-9), cvs, 1e-6);          // continuous at rate 0
}

TEST(JointHysteresis, FreeOscillationKeepsTheSquareRootOfOneMinusTheLossEachHalfSwing) {
  // Each half swing turns (1 - h) of the energy stored at the last turning point into kinetic
  // energy, and all of it is stored again at the next: 1/2 k A_(n+1)^2 = (1 - h) 1/2 k A_n^2.
  const double loss = 0.3, amplitude = 0.3;
  JointSpring spring;
  spring.linear = 100.0; // w0 = 10 rad/s
  Model model = rotor(spring, amplitude, 0.0);
  model.outputs = {test::output_request("pivot", OutputRequest::Kind::joint_angle, 0, {"flexure", "flexure_rate"})};
  model.solver.method = IntegrationMethod::bdf;
  model.solver.relative_tolerance = 1e-9;
  model.solver.absolute_tolerance = 1e-11;
  model.solver.max_step = 1e-3;
  model.solver.output_interval = 1e-4;
  model.solver.end_time = 1.7; // five half swings
  enable_effect(model, {"joint_hysteresis", "pivot", hysteresis(loss, 0.5 * degree)});
  const Results results = simulate(model);
  const auto& theta = results.find_channel("pivot.flexure")->values;
  const auto& rate = results.find_channel("pivot.flexure_rate")->values;
  std::vector<double> extremes{amplitude};
  for (std::size_t k = 1; k < rate.size(); ++k)
    if (rate[k - 1] * rate[k] < 0.0) extremes.push_back(std::abs(std::abs(theta[k - 1]) > std::abs(theta[k]) ? theta[k - 1] : theta[k]));
  ASSERT_GE(extremes.size(), 5u);
  for (std::size_t n = 0; n + 1 < extremes.size(); ++n)
    EXPECT_NEAR(extremes[n + 1] / extremes[n], std::sqrt(1.0 - loss), 1e-3) << n;
  RecordProperty("ratio_first", ::testing::PrintToString(extremes[1] / extremes[0]));
  RecordProperty("ratio_last", ::testing::PrintToString(extremes.back() / extremes[extremes.size() - 2]));
}

TEST(JointHysteresis, BallAndEulerJointsGetOneTermPerSpringAxis) {
  Model model;
  model.segments.push_back(test::make_segment("a", 1.0, Vec3(0.01, 0.01, 0.01)));
  model.segments.push_back(test::make_segment("b", 1.0, Vec3(0.01, 0.01, 0.01)));
  model.joints.push_back(test::make_joint("ball", JointType::ball, reference_frame, 0, Vec3::Zero(), Vec3::Zero()));
  model.joints.push_back(test::make_joint("euler", JointType::euler, 0, 1, Vec3::Zero(), Vec3::Zero()));
  model.initial_state.resize(2);
  finalize_model(model);
  enable_effect(model, {"joint_hysteresis", "ball", hysteresis(0.3, 0.1)});
  enable_effect(model, {"joint_hysteresis", "euler", hysteresis(0.3, 0.1)});
  ASSERT_EQ(model.joints[0].torque_terms.size(), 2u); // flexure, torsion
  EXPECT_EQ(model.joints[0].torque_terms[1].axis, 1);
  ASSERT_EQ(model.joints[1].torque_terms.size(), 3u);
  EXPECT_EQ(model.joints[1].torque_terms[2].axis, 2);
}

} // namespace
} // namespace cvs
