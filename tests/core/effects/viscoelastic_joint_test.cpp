// viscoelastic_joint: every spring axis's torque is scaled by 1 + |rate| / doubling_rate.
#include "core/effects/effect_library.hpp"

#include "core/joint_characteristics.hpp"
#include "core/joint_torque.hpp"
#include "core/kinematics.hpp"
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

EffectParameters doubling(double rate, double static_ratio = 1.0) { return test::effect_parameters({rate, static_ratio}); }

// A pure rotor on a pin (CG on the axis, no gravity) with a linear spring k: w0 = sqrt(k / I).
Model rotor(double stiffness, double inertia, double angle, double rate) {
  Model model = test::pin_rotor(inertia, angle, rate);
  model.joints[0].axes[0].spring.linear = stiffness;
  return model;
}

TEST(ViscoelasticJoint, LoadingTorqueScalesByOnePlusRateOverTheDoublingRateUnloadingIsStatic) {
  const double k = 50.0, angle = 0.3, doubling_rate = 4.0;
  for (double rate : {0.0, 1.0, -2.0, 4.0, -8.0}) {
    SCOPED_TRACE(rate);
    Model model = rotor(k, 0.2, angle, rate);
    enable_effect(model, {"viscoelastic_joint", "pivot", doubling(doubling_rate)});
    const bool loading = angle * rate > 0.0;
    EXPECT_NEAR(test::initial_pin_torque(model), k * angle * (1.0 + (loading ? std::abs(rate) / doubling_rate : 0.0)), 1e-12);
  }
  // At the doubling rate the loading stiffness has doubled, either side.
  Model at_doubling = rotor(k, 0.2, -angle, -doubling_rate);
  enable_effect(at_doubling, {"viscoelastic_joint", "pivot", doubling(doubling_rate)});
  EXPECT_NEAR(test::initial_pin_torque(at_doubling), 2.0 * k * -angle, 1e-12);
}

TEST(ViscoelasticJoint, EveryEulerAxisIsScaledByItsOwnRate) {
  Model model;
  model.segments.push_back(test::make_segment("head", 4.0, Vec3(0.02, 0.03, 0.01)));
  model.joints.push_back(test::make_joint("neck", JointType::euler, reference_frame, 0, Vec3::Zero(), Vec3::Zero()));
  for (int axis = 0; axis < 3; ++axis) model.joints[0].axes[axis].spring.linear = 10.0 * (axis + 1);
  model.initial_state.resize(1);
  model.initial_state[0].angles = Vec3(0.1, 0.4, -0.2);
  model.initial_state[0].rates = Vec3(2.0, -1.0, 0.5);
  finalize_model(model);
  Model stiffened = model;
  enable_effect(stiffened, {"viscoelastic_joint", "neck", doubling(2.0)});
  ASSERT_EQ(stiffened.joints[0].torque_terms.size(), 3u);
  // Compare the Euler axis torques through the generalized forces: tau_i = S_i . T; the terms
  // add (|rate_i| / 2) x spring_i on axis i, so the difference is that torque along each axis.
  State plain = make_state(model), stiff = make_state(stiffened);
  compute_kinematics(model, plain);
  compute_kinematics(stiffened, stiff);
  compute_joint_torques(model, plain);
  compute_joint_torques(stiffened, stiff);
  Vec3 extra_on_parent = Vec3::Zero();
  for (int axis = 0; axis < 3; ++axis) {
    const double angle = model.initial_state[0].angles[axis], rate = model.initial_state[0].rates[axis];
    const double spring = spring_torque(model.joints[0].axes[axis].spring, angle, rate);
    const double loading = angle * rate > 0.0 ? 1.0 : 0.0;
    extra_on_parent += loading * spring * std::abs(rate) / 2.0 * Vec3(stiff.joints[0].full_subspace.col(axis).head<3>());
  }
  EXPECT_LT((stiff.joints[0].torque_on_child - plain.joints[0].torque_on_child + extra_on_parent).norm(), 1e-12);
}

// A passive (visco)elastic joint never returns more work than it took. Loaded at a constant rate
// w_l to A and unloaded at w_u, this law takes 1/2 k A^2 (1 + w_l / D) and returns
// 1/2 k A^2 (1 + w_u / D): more than it took whenever it unloads faster than it loaded (a neck
// loaded slowly by inertia and released in a rebound). Disabled: documents the passivity defect
// reported with these tests (the stiffening is even in the rate; a dissipative rate term is odd).
TEST(ViscoelasticJoint, NeverReturnsMoreWorkThanItTook) {
  const double k = 50.0, amplitude = 0.3, doubling_rate = 5.0, slow = 0.1, fast = 5.0;
  Model model = rotor(k, 0.2, 0.0, 0.0);
  enable_effect(model, {"viscoelastic_joint", "pivot", doubling(doubling_rate)});
  State state = make_state(model);
  const auto torque = [&](double angle, double rate) { return test::pin_torque_at(model, state, angle, rate); };
  const int steps = 1000;
  double taken = 0.0, returned = 0.0;
  for (int n = 0; n < steps; ++n) {
    const double angle = (n + 0.5) * amplitude / steps;
    taken += torque(angle, slow) * amplitude / steps;
    returned += torque(angle, -fast) * amplitude / steps;
  }
  EXPECT_NEAR(taken, 0.5 * k * amplitude * amplitude * (1.0 + slow / doubling_rate), 1e-9);
  // Unloading follows the static spring: it returns 1/2 k A^2 whatever the rate.
  EXPECT_NEAR(returned, 0.5 * k * amplitude * amplitude, 1e-9);
  EXPECT_LE(returned, taken);
}

// Pin angle samples of a free oscillation; upward zero crossings and the largest |angle|.
struct Swing {
  std::vector<double> crossings;
  double amplitude = 0.0;
  double last_amplitude = 0.0; // over the last period
};

// A rotor released from `amplitude` at rest, its flexure angle recorded every 0.1 ms for 6 s by Adams at 1e-10.
Model recorded_rotor(double stiffness, double inertia, double amplitude) {
  Model model = rotor(stiffness, inertia, amplitude, 0.0);
  model.outputs = {test::output_request("pivot", OutputRequest::Kind::joint_angle, 0, {"flexure"})};
  test::use_precise_adams(model.solver);
  model.solver.output_interval = 1e-4;
  model.solver.end_time = 6.0;
  return model;
}

Swing swing_of(const Model& model, double period) {
  const Results results = simulate(model);
  const auto& angle = results.find_channel("pivot.flexure")->values;
  Swing swing;
  for (std::size_t k = 1; k < angle.size(); ++k) {
    if (angle[k - 1] < 0.0 && angle[k] >= 0.0)
      swing.crossings.push_back(results.time[k - 1] + (results.time[k] - results.time[k - 1]) * -angle[k - 1] / (angle[k] - angle[k - 1]));
    swing.amplitude = std::max(swing.amplitude, std::abs(angle[k]));
    if (results.time[k] > results.time.back() - period) swing.last_amplitude = std::max(swing.last_amplitude, std::abs(angle[k]));
  }
  return swing;
}

TEST(ViscoelasticJoint, FreeOscillationLosesTheLoadingWorkAndRunsFasterAsHarmonicBalancePredicts) {
  // I theta'' + k theta (1 + H(theta theta') |theta'| / D) = 0. Each loading quarter from 0 to A
  // (theta' = w sqrt(A^2 - theta^2)) absorbs k w A^3 / (3 D), two per period: the energy falls by
  // 4 eps / 3 per period to first order in eps = A w0 / D. The cos harmonic of the loading term
  // is (2 / 3 pi) k A^2 w / D, so w / w0 = 1 + eps / (3 pi).
  const double k = 100.0, inertia = 1.0, amplitude = 0.2;
  const double w0 = std::sqrt(k / inertia), eps = 0.01, doubling_rate = amplitude * w0 / eps;
  Model model = recorded_rotor(k, inertia, amplitude); // 6 s: about 9.5 periods
  Model stiffened = model;
  enable_effect(stiffened, {"viscoelastic_joint", "pivot", doubling(doubling_rate)});

  const double period = 2.0 * pi / w0;
  const Swing plain = swing_of(model, period), fast = swing_of(stiffened, period);
  ASSERT_GE(plain.crossings.size(), 8u);
  ASSERT_GE(fast.crossings.size(), 8u);
  const auto frequency = [](const Swing& swing) {
    return (swing.crossings.size() - 1) / (swing.crossings.back() - swing.crossings.front());
  };
  EXPECT_NEAR(frequency(plain), w0 / (2.0 * pi), 1e-6 * w0);
  const double measured_shift = frequency(fast) / frequency(plain) - 1.0;
  const double expected_shift = eps / (3.0 * pi);
  EXPECT_NEAR(measured_shift, expected_shift, 5e-2 * expected_shift);
  // The energy (amplitude squared) after about 9 periods: (1 - 4 eps / 3)^periods, first order.
  const double periods = std::round((stiffened.solver.end_time - period) / period);
  const double energy_ratio = std::pow(fast.last_amplitude / amplitude, 2.0);
  const double expected_ratio = std::exp(-4.0 * eps / 3.0 * (periods + 0.5));
  RecordProperty("measured_shift", ::testing::PrintToString(measured_shift));
  RecordProperty("energy_ratio", ::testing::PrintToString(energy_ratio));
  EXPECT_LT(fast.last_amplitude, amplitude);
  EXPECT_NEAR(std::log(energy_ratio), std::log(expected_ratio), 0.1 * std::abs(std::log(expected_ratio)));
}

TEST(ViscoelasticJoint, StaticRatioSetsTheSlowFrequencyToItsSquareRoot) {
  // Slow and small: eps = A w0 / D = 3e-4, so w = w0 sqrt(static_ratio) to 1e-4.
  const double k = 100.0, inertia = 1.0, amplitude = 0.01, static_ratio = 0.64;
  const double w0 = std::sqrt(k / inertia);
  Model model = recorded_rotor(k, inertia, amplitude);
  model.solver.absolute_tolerance = 1e-13;
  enable_effect(model, {"viscoelastic_joint", "pivot", doubling(20000.0 * degree, static_ratio)});
  const Swing slow = swing_of(model, 2.0 * pi / w0);
  ASSERT_GE(slow.crossings.size(), 6u);
  const double frequency = (slow.crossings.size() - 1) / (slow.crossings.back() - slow.crossings.front());
  EXPECT_NEAR(frequency, w0 * std::sqrt(static_ratio) / (2.0 * pi), 1e-4 * w0);
}

} // namespace
} // namespace cvs
