// asymmetric_joint: on the extension side (pin: negative angle; ball: flexure towards the joint's
// -x axis) the spring torque is the CVS torque times the extension ratio; a ball joint scales by
// 1 + (ratio - 1) max(0, -cos azimuth).
#include "core/effects/effect_library.hpp"

#include "core/joint_characteristics.hpp"
#include "core/joint_torque.hpp"
#include "core/kinematics.hpp"
#include "core/simulate.hpp"
#include "core/state.hpp"
#include "pipeline/case/case_loader.hpp"
#include "tests/core/effects/pin_torque.hpp"
#include "tests/core/test_models.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <unistd.h>
#include <vector>

namespace cvs {
namespace {

constexpr double ratio = 2.5;

EffectParameters extension(double value) { return test::effect_parameters({value}); }

// A CVS spring with a linear part and a quadratic stop, so that "the CVS torque" is not just k theta.
JointSpring spring() { return {.linear = 40.0, .quadratic = 300.0, .stop = 0.2}; }

// The torque of the joint on its axis (resisting a positive angle) at a pin angle.
double pin_torque(const Model& model, double angle) {
  Model posed = model;
  posed.initial_state[0].angles[0] = angle;
  return test::initial_pin_torque(posed);
}

TEST(AsymmetricJoint, PinTorqueOnTheNegativeSideIsTheRatioTimesTheCvsTorque) {
  Model model = test::pin_pendulum(3.0, 0.2, 0.4, 0.0, 0.0);
  model.joints[0].axes[0].spring = spring();
  Model asymmetric = model;
  enable_effect(asymmetric, {"asymmetric_joint", "pivot", extension(ratio)});
  for (double angle : {0.1, 0.3, 0.6}) {
    const double cvs = spring_torque(spring(), angle, 0.0);
    EXPECT_NEAR(pin_torque(model, angle), cvs, 1e-12 * cvs);
    EXPECT_NEAR(pin_torque(asymmetric, angle), cvs, 1e-12 * cvs) << "flexion side unchanged";
    const double negative = spring_torque(spring(), -angle, 0.0);
    EXPECT_LT(negative, 0.0);
    EXPECT_NEAR(pin_torque(model, -angle), negative, 1e-12 * std::abs(negative));
    EXPECT_NEAR(pin_torque(asymmetric, -angle), ratio * negative, 1e-12 * std::abs(negative));
  }
  EXPECT_EQ(pin_torque(asymmetric, 0.0), 0.0);
}

// A rotation whose child z axis, in parent joint axes, is flexed by `flexure` towards azimuth
// `azimuth` (child_z = (sin f cos a, sin f sin a, cos f)): R = A^T with A the active rotation
// about z x (cos a, sin a, 0).
Mat3 flexed(double flexure, double azimuth) {
  const Vec3 axis(-std::sin(azimuth), std::cos(azimuth), 0.0);
  const Mat3 active = Eigen::AngleAxisd(flexure, axis).toRotationMatrix();
  return active.transpose();
}

TEST(AsymmetricJoint, BallTorqueScalesWithTheFlexureAzimuth) {
  Model model;
  model.segments.push_back(test::make_segment("head", 4.0, Vec3(0.02, 0.02, 0.01)));
  model.joints.push_back(test::make_joint("neck", JointType::ball, reference_frame, 0, Vec3::Zero(), Vec3(0, 0, 0.1)));
  model.joints[0].axes[0].spring = spring();
  model.initial_state.resize(1);
  finalize_model(model);
  enable_effect(model, {"asymmetric_joint", "neck", extension(ratio)});
  const double flexure = 0.35;
  const double cvs = spring_torque(spring(), flexure, 0.0);
  for (double azimuth_deg : {0.0, 60.0, 90.0, 120.0, 180.0, -135.0, -90.0, -30.0}) {
    SCOPED_TRACE(azimuth_deg);
    const double azimuth = azimuth_deg * degree;
    model.initial_state[0].relative_rotation = flexed(flexure, azimuth);
    State state = make_state(model);
    compute_kinematics(model, state);
    compute_joint_torques(model, state);
    const JointWorkspace& work = state.joints[0];
    ASSERT_NEAR(work.angles[0], flexure, 1e-12);
    ASSERT_NEAR(std::remainder(work.angles[1] - azimuth, 2 * std::numbers::pi), 0.0, 1e-12);
    const double factor = 1.0 + (ratio - 1.0) * std::max(0.0, -std::cos(azimuth));
    // The flexure torque acts about z x child_z; its magnitude is the scaled CVS torque.
    EXPECT_NEAR(work.torque_on_child.norm(), factor * cvs, 1e-10 * cvs);
  }
}

TEST(AsymmetricJoint, BilinearOscillatorSwingsLessAndFasterOnTheStifferSide) {
  // A rotor I on a linear spring k, ratio r on the negative side: a bilinear oscillator. Energy:
  // 1/2 k A+^2 = 1/2 r k A-^2, so A- = A+ / sqrt(r); each half is half a harmonic period of its
  // own stiffness: T = pi sqrt(I / k) (1 + 1 / sqrt(r)).
  const double k = 100.0, inertia = 1.0, amplitude = 0.3;
  Model model = test::pin_rotor(inertia, amplitude, 0.0);
  model.joints[0].axes[0].spring.linear = k;
  model.outputs = {test::output_request("pivot", OutputRequest::Kind::joint_angle, 0, {"flexure"}),
                   test::output_request("energy", OutputRequest::Kind::energy, -1, {"total", "dissipated"})};
  test::use_precise_adams(model.solver);
  model.solver.output_interval = 1e-4;
  model.solver.end_time = 2.0;
  enable_effect(model, {"asymmetric_joint", "pivot", extension(ratio)});
  const Results results = simulate(model);
  const auto& theta = results.find_channel("pivot.flexure")->values;
  const double most_negative = *std::min_element(theta.begin(), theta.end());
  EXPECT_NEAR(most_negative, -amplitude / std::sqrt(ratio), 1e-6 * amplitude);
  std::vector<double> upward;
  for (std::size_t i = 1; i < theta.size(); ++i)
    if (theta[i - 1] < 0.0 && theta[i] >= 0.0)
      upward.push_back(results.time[i - 1] + 1e-4 * -theta[i - 1] / (theta[i] - theta[i - 1]));
  ASSERT_GE(upward.size(), 3u);
  const double period = (upward.back() - upward.front()) / (upward.size() - 1);
  const double expected = std::numbers::pi * std::sqrt(inertia / k) * (1.0 + 1.0 / std::sqrt(ratio));
  EXPECT_NEAR(period, expected, 1e-5 * expected);
  // The energy books balance (the effect's stored energy is booked as "dissipated" meanwhile).
  const auto& total = results.find_channel("energy.total")->values;
  for (double value : total) ASSERT_NEAR(value, total.front(), 1e-7 * 0.5 * k * amplitude * amplitude);
  const auto& dissipated = results.find_channel("energy.dissipated")->values;
  RecordProperty("largest_dissipated_over_stored",
                 ::testing::PrintToString(*std::max_element(dissipated.begin(), dissipated.end()) / (0.5 * k * amplitude * amplitude)));
  RecordProperty("smallest_dissipated_over_stored",
                 ::testing::PrintToString(*std::min_element(dissipated.begin(), dissipated.end()) / (0.5 * k * amplitude * amplitude)));
}

TEST(AsymmetricJoint, TermSeesOnlyTheSpringTorque) {
  // The extra torque is (ratio - 1) times the spring torque it is given, whatever the rate.
  Model model = test::pin_pendulum(3.0, 0.2, 0.4, 0.0, 0.0);
  enable_effect(model, {"asymmetric_joint", "pivot", extension(0.5)});
  const JointTorqueTerm& term = model.joints[0].torque_terms.at(0);
  EXPECT_NEAR(term.torque(term.parameters, {-0.2, 3.0, 0.0, -8.0}), 4.0, 1e-15);
  EXPECT_NEAR(term.torque(term.parameters, {-0.2, -3.0, 0.0, -8.0}), 4.0, 1e-15);
  EXPECT_EQ(term.torque(term.parameters, {0.2, 3.0, 0.0, 8.0}), 0.0);
}

// A joint to the reference written in the CVS order (the segment as its parent, Appendix B's
// PT): the engine stores it reversed with the angle negated (outputs negate it back). The
// extension side must still be the case's negative angle, as the case and its outputs call it.
TEST(AsymmetricJoint, CvsOrderPinExtensionIsTheCasesNegativeAngle) {
  namespace fs = std::filesystem;
  const fs::path file = fs::temp_directory_path() / ("cvs_asymmetric_joint_" + std::to_string(::getpid()) + ".json");
  std::ofstream(file) << R"json({
    "name": "cvs_order_pin",
    "units": {"length": "in", "force": "lb", "time": "s", "angle": "deg"},
    "segments": [{"name": "PEND", "weight": 180.37, "inertia": [389.55, 389.55, 10.0]}],
    "joints": [{"name": "PT", "type": "pin", "parent": "PEND", "child": "reference",
                "location_in_parent": [0, 0, -62.6], "location_in_child": [0, 0, 0],
                "flexure": {"linear": 30}}],
    "initial_state": {"joints": {"PT": {"angle": -20, "rate": 0}}},
    "effects": [{"type": "asymmetric_joint", "on": "PT", "extension_ratio": 2.5}]
  })json";
  const LoadedCase loaded = load_case(file);
  fs::remove(file);
  const Model& model = loaded.model;
  ASSERT_TRUE(model.joints[0].proximal_is_child);
  State state = make_state(model);
  compute_kinematics(model, state);
  compute_joint_torques(model, state);
  // The case's -20 deg is the extension side: 2.5 times 30 in-lb/deg x 20 deg in magnitude.
  const double expected = 2.5 * 30.0 * 20.0 * 0.0254 * 4.4482216152605;
  EXPECT_NEAR(std::abs(state.joints[0].generalized_force[0]), expected, 1e-9 * expected);
}

} // namespace
} // namespace cvs
