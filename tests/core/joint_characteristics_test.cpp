#include "core/joint_characteristics.hpp"
#include "core/rotation.hpp"
#include "core/simulate.hpp"
#include "tests/core/test_models.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cvs {
namespace {

JointSpring pin_spine_run2() {
  // Appendix C pin spine: 8.25 in-lb/deg linear, 1.25 in-lb/deg^2 beyond a 40 deg stop,
  // 84 % dissipation on unloading (coefficient 0.16). Work in in-lb and degrees here.
  return {.linear = 8.25, .quadratic = 1.25, .energy_dissipation = 0.16, .stop = 40.0};
}

TEST(SpringTorque, ReportPinSpineReaches995InLbAt60Degrees) {
  // Section 4.2.3: "the resistive torque increased to 1000 in.-lb. at 60 degrees".
  EXPECT_NEAR(spring_torque(pin_spine_run2(), 60.0, +1.0), 8.25 * 60 + 1.25 * 400, 1e-12);
  EXPECT_NEAR(spring_torque(pin_spine_run2(), -60.0, -1.0), -995.0, 1e-12);
}

TEST(SpringTorque, LinearInsideTheStop) {
  EXPECT_DOUBLE_EQ(spring_torque(pin_spine_run2(), 30.0, 5.0), 8.25 * 30.0);
  EXPECT_DOUBLE_EQ(spring_torque(pin_spine_run2(), 30.0, -5.0), 8.25 * 30.0);
}

TEST(SpringTorque, DissipationScalesOnlyTheStopPartWhileUnloading) {
  const double unloading = spring_torque(pin_spine_run2(), 60.0, -1.0);
  EXPECT_NEAR(unloading, 8.25 * 60 + 0.16 * 1.25 * 400, 1e-12);
  const double unloading_negative = spring_torque(pin_spine_run2(), -60.0, +1.0);
  EXPECT_NEAR(unloading_negative, -(8.25 * 60 + 0.16 * 1.25 * 400), 1e-12);
}

TEST(SpringTorque, CubicTermBeyondStop) {
  JointSpring spring;
  spring.linear = 7.5;
  spring.quadratic = 75;
  spring.cubic = 75;
  spring.stop = 77;
  EXPECT_NEAR(spring_torque(spring, 80.0, 0.0), 7.5 * 80 + 75 * 9 + 75 * 27, 1e-9);
}

TEST(SpringPotential, IsTheIntegralOfTheLoadingTorque) {
  const JointSpring spring = pin_spine_run2();
  // Trapezoid integral of the loading curve from 0 to 70 deg.
  const int n = 70000;
  double integral = 0.0;
  for (int i = 0; i < n; ++i) {
    const double a = 70.0 * i / n, b = 70.0 * (i + 1) / n;
    integral += 0.5 * (spring_loading_torque(spring, a) + spring_loading_torque(spring, b)) * (b - a);
  }
  EXPECT_NEAR(spring_potential(spring, 70.0), integral, 1e-6 * integral);
}

TEST(CoulombTorque, ParabolicRampMatchesReportAppendixBJointP) {
  // Appendix B joint P: 50 in-lb/deg, 1 in-lb-s/deg viscous, 10 in-lb Coulomb full at 30 deg/s;
  // flexure 1.9483 deg, relative speed 0.099630 rad/s; printed torque 88.26310 in-lb.
  JointDamping damping;
  damping.viscous = 1.0;
  damping.coulomb = 10.0;
  damping.full_coulomb_speed = 30.0;
  const double speed = 0.099630 / degree; // deg/s
  const double torque = 50.0 * 1.9483 - damping_coefficient(damping, speed) * speed;
  EXPECT_NEAR(torque, 88.26310, 0.005);
  // A linear ramp would give 89.80: the report's figure rules it out.
  const double linear_ramp = 50.0 * 1.9483 - (1.0 * speed + 10.0 * speed / 30.0);
  EXPECT_GT(std::abs(linear_ramp - 88.26310), 1.0);
}

TEST(CoulombTorque, FullAtAndBeyondFullSpeedZeroSlopeThere) {
  JointDamping damping;
  damping.coulomb = 100.0;
  damping.full_coulomb_speed = 30.0;
  EXPECT_DOUBLE_EQ(coulomb_torque(damping, 30.0), 100.0);
  EXPECT_DOUBLE_EQ(coulomb_torque(damping, 300.0), 100.0);
  EXPECT_NEAR(coulomb_torque(damping, 29.999) , 100.0, 1e-6);
  EXPECT_NEAR(coulomb_torque(damping, 15.0), 75.0, 1e-12);
  EXPECT_DOUBLE_EQ(coulomb_torque(damping, 0.0), 0.0);
}

TEST(DampingCoefficient, FiniteAtRestAndConsistentWithTorque) {
  JointDamping damping;
  damping.viscous = 0.5;
  damping.coulomb = 20.0;
  damping.full_coulomb_speed = 10.0;
  EXPECT_DOUBLE_EQ(damping_coefficient(damping, 0.0), 0.5 + 2.0 * 20.0 / 10.0);
  for (double speed : {0.1, 3.0, 9.99, 10.0, 50.0})
    EXPECT_NEAR(damping_coefficient(damping, speed) * speed, 0.5 * speed + coulomb_torque(damping, speed), 1e-12);
}

} // namespace
} // namespace cvs

namespace cvs {
namespace {

TEST(SpringTorque, StopTorqueFallsContinuouslyToItsUnloadingShareWithinOneDegreePerSecond) {
  const JointSpring spring = pin_spine_run2();
  const double loading = spring_torque(spring, 60.0, 0.0);
  const double unloading = spring_torque(spring, 60.0, -1.0);
  // Just turned back: still (almost) the loading torque; from 1 deg/s on the dissipated share.
  EXPECT_NEAR(spring_torque(spring, 60.0, -1e-9), loading, 1e-6 * loading);
  EXPECT_DOUBLE_EQ(spring_torque(spring, 60.0, -1.0 * degree), unloading);
  double previous = loading;
  for (double rate = 0.05; rate <= 1.0; rate += 0.05) {
    const double torque = spring_torque(spring, 60.0, -rate * degree);
    EXPECT_LT(torque, previous);
    EXPECT_GT(torque, unloading);
    previous = torque;
  }
}

TEST(SpringTorque, PendulumHeldInAStopWithoutRecoveryComesToRestThere) {
  // Gravity leaning 45 deg pushes a pendulum into its 10 deg stop, which returns nothing of its
  // energy (dissipation 0). At rest in the stop the torque may be anything from the unloading
  // share (0) to the loading value q (|a| - stop)^2, so the pendulum must come to rest (within the
  // 1 deg/s of the switch) where the loading torque is at least the gravity torque
  // m g' r sin(45 deg - |a|), instead of chattering between the stop's two branches.
  const double mass = 2.0, arm = 0.3, stop = 10.0 * degree, quadratic = 40.0;
  Model model = test::pin_pendulum(mass, 0.05, arm, 0.0, 0.0);
  model.gravity = Vec3(standard_gravity, 0.0, standard_gravity);
  JointSpring& spring = model.joints[0].axes[0].spring;
  spring.stop = stop;
  spring.quadratic = quadratic;
  spring.energy_dissipation = 0.0;
  model.joints[0].axes[0].damping.viscous = 0.5;
  model.solver.method = IntegrationMethod::bdf;
  model.solver.end_time = 3.0;
  model.solver.output_interval = 1e-2;
  model.solver.relative_tolerance = 1e-6;
  model.solver.absolute_tolerance = 1e-8;
  model.outputs.push_back(test::output_request("angle", OutputRequest::Kind::joint_angle, 0, {"flexure", "flexure_rate"}));
  const Results results = simulate(model);
  EXPECT_LT(results.solver.steps, 20000);
  const double angle = std::abs(results.find_channel("angle.flexure")->values.back());
  const double rate = std::abs(results.find_channel("angle.flexure_rate")->values.back());
  const double lean = std::sqrt(2.0) * standard_gravity;
  EXPECT_GT(angle, stop);
  EXPECT_LT(rate, 1.0 * degree);
  EXPECT_GE(quadratic * (angle - stop) * (angle - stop), 0.999 * mass * lean * arm * std::sin(0.25 * M_PI - angle));
}

} // namespace
} // namespace cvs
