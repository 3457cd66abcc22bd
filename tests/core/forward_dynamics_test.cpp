#include "core/forward_dynamics.hpp"
#include "core/kinematics.hpp"
#include "core/outputs.hpp"
#include "tests/core/test_models.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cvs {
namespace {

TEST(ForwardDynamics, PinPendulumMatchesTheAnalyticAngularAcceleration) {
  const double m = 3.0, i = 0.2, r = 0.4, angle = 0.7;
  const Model model = test::pin_pendulum(m, i, r, angle, 1.3);
  State state = make_state(model);
  forward_dynamics(model, state);
  // (I + m r^2) theta'' = -m g r sin(theta) for a rotation about y with the CG below the pivot.
  EXPECT_NEAR(state.accelerations[0], -m * standard_gravity * r * std::sin(angle) / (i + m * r * r), 1e-12);
  EXPECT_NEAR(state.position_derivatives[0], 1.3, 1e-15);
}

TEST(ForwardDynamics, TorqueFreeRigidBodyFollowsEulersEquations) {
  Model model;
  model.segments.push_back(test::make_segment("body", 2.0, Vec3(0.3, 0.2, 0.1), Vec3(0.3, -0.2, 0.5)));
  model.joints.push_back(test::make_joint("free", JointType::free, reference_frame, 0, Vec3::Zero(), Vec3::Zero()));
  JointInitialState initial;
  initial.relative_rotation = ypr_matrix(0.4, 0.1, -0.3);
  initial.angular_velocity = Vec3(1.0, -2.0, 3.0);
  model.initial_state.push_back(initial);
  finalize_model(model);
  State state = make_state(model);
  forward_dynamics(model, state);
  const Mat3& inertia = model.segments[0].inertia;
  const Vec3 w = state.velocities.head<3>();
  const Vec3 expected = inertia.inverse() * (-w.cross(inertia * w));
  EXPECT_LT((state.accelerations.head<3>() - expected).norm(), 1e-10);
  // The CG falls with g: d(v_body)/dt + w x v_body = D g.
  const Vec3 classical = state.accelerations.tail<3>() + w.cross(Vec3(state.velocities.tail<3>()));
  EXPECT_LT((state.segments[0].attitude.transpose() * classical - model.gravity).norm(), 1e-10);
}

// Kinetic energy at velocities v (all dofs unlocked) from the segment velocities.
double kinetic_energy(const Model& model, State& state, const Eigen::VectorXd& v) {
  state.velocities = v;
  compute_kinematics(model, state);
  return compute_energies(model, state).kinetic;
}

TEST(ImpulseResponse, IsTheInverseOfTheMassMatrixFromKineticEnergy) {
  const Model model = test::mixed_chain(6);
  State state = make_state(model);
  for (auto& locks : state.locked) locks = {false, false, false};
  const int n = state.velocity_size;
  // M_ij by polarization of the kinetic energy quadratic form.
  Eigen::MatrixXd mass(n, n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      Eigen::VectorXd plus = Eigen::VectorXd::Unit(n, a) + Eigen::VectorXd::Unit(n, b);
      Eigen::VectorXd minus = Eigen::VectorXd::Unit(n, a) - Eigen::VectorXd::Unit(n, b);
      mass(a, b) = 0.5 * (kinetic_energy(model, state, plus) - kinetic_energy(model, state, minus));
    }
  state.velocities.setZero();
  compute_kinematics(model, state);
  Eigen::MatrixXd inverse(n, n);
  for (std::size_t j = 0; j < model.joints.size(); ++j)
    for (int d = 0; d < state.layout[j].velocity_count; ++d) {
      Vec6 unit = Vec6::Zero();
      unit[d] = 1.0;
      impulse_response(model, state, static_cast<int>(j), unit, inverse.col(state.layout[j].velocity_offset + d));
    }
  EXPECT_LT((mass * inverse - Eigen::MatrixXd::Identity(n, n)).norm(), 1e-9);
}

// The inertia pass of the articulated-body algorithm as I^A - U D^-1 U^T amplified its rounding
// about 1.8 times per joint along a straight ball chain: at 64 segments the root's accelerations
// changed by 300 rad/s^2 for a change of one unit in the last place of the attitudes. In the
// congruence form P^T I^A P they are smooth; compared with M^-1 from the kinetic energy.
TEST(ImpulseResponse, LongStraightBallChainIsTheInverseOfTheMassMatrixFromKineticEnergy) {
  const Model model = test::straight_ball_chain(64);
  State state = make_state(model);
  const int n = state.velocity_size;
  // A slight bend, so that no term vanishes by symmetry.
  for (int j = 0; j < static_cast<int>(model.joints.size()); ++j) {
    double* q = state.positions.data() + state.layout[j].position_offset;
    q[1] = 1e-7 * std::sin(j);
    q[2] = 1e-7 * std::cos(j);
  }
  Eigen::MatrixXd mass(n, n);
  for (int a = 0; a < n; ++a)
    for (int b = a; b < n; ++b) {
      const Eigen::VectorXd plus = Eigen::VectorXd::Unit(n, a) + Eigen::VectorXd::Unit(n, b);
      const Eigen::VectorXd minus = Eigen::VectorXd::Unit(n, a) - Eigen::VectorXd::Unit(n, b);
      mass(a, b) = mass(b, a) = 0.5 * (kinetic_energy(model, state, plus) - kinetic_energy(model, state, minus));
    }
  state.velocities.setZero();
  compute_kinematics(model, state);
  Eigen::MatrixXd inverse(n, n);
  for (std::size_t j = 0; j < model.joints.size(); ++j)
    for (int d = 0; d < 3; ++d) {
      Vec6 unit = Vec6::Zero();
      unit[d] = 1.0;
      impulse_response(model, state, static_cast<int>(j), unit, inverse.col(state.layout[j].velocity_offset + d));
    }
  const Eigen::MatrixXd expected = mass.ldlt().solve(Eigen::MatrixXd::Identity(n, n));
  EXPECT_LT((inverse - expected).cwiseAbs().maxCoeff(), 1e-6 * expected.cwiseAbs().maxCoeff());
}

TEST(ForwardDynamics, LongStraightBallChainAccelerationsDoNotAmplifyRounding) {
  const Model model = test::straight_ball_chain(64);
  State state = make_state(model);
  for (int j = 0; j < static_cast<int>(model.joints.size()); ++j) {
    double* q = state.positions.data() + state.layout[j].position_offset;
    q[1] = 1e-7 * std::sin(j);
    q[2] = 1e-7 * std::cos(j);
  }
  forward_dynamics(model, state);
  const Eigen::VectorXd first = state.accelerations;
  // One unit in the last place of every attitude's x component.
  for (int j = 0; j < static_cast<int>(model.joints.size()); ++j) {
    double* q = state.positions.data() + state.layout[j].position_offset;
    q[1] = std::nextafter(q[1], 1.0);
  }
  forward_dynamics(model, state);
  const double largest = first.cwiseAbs().maxCoeff();
  EXPECT_GT(largest, 10.0); // rad/s^2: the root swings under the chain's weight
  EXPECT_LT((state.accelerations - first).cwiseAbs().maxCoeff(), 1e-9 * largest);
}

TEST(JointReactions, HangingPendulumPivotCarriesWeightAndCentripetalForce) {
  const double m = 3.0, i = 0.2, r = 0.4, rate = 2.0;
  const Model model = test::pin_pendulum(m, i, r, 0.0, rate);
  State state = make_state(model);
  forward_dynamics(model, state);
  compute_joint_reactions(model, state);
  // Force of the pivot on the body, reference axes: up (-z) with m (g + w^2 r).
  const Vec3 force = state.segments[0].attitude.transpose() * state.joints[0].reaction.tail<3>();
  EXPECT_NEAR(force.z(), -m * (standard_gravity + rate * rate * r), 1e-10);
  EXPECT_NEAR(force.x(), 0.0, 1e-10);
}

TEST(ForwardDynamics, PowerBalanceOfJointTorquesMatchesEnergyRate) {
  // d(kinetic + potential + spring)/dt = -dissipation power, by a central difference in time.
  const Model model = test::mixed_chain(7);
  State state = make_state(model);
  forward_dynamics(model, state);
  const double power = state.dissipation_power;
  const Eigen::VectorXd q0 = state.positions, v0 = state.velocities;
  const Eigen::VectorXd qdot = state.position_derivatives, vdot = state.accelerations;
  const double h = 1e-6;
  auto energy_at = [&](double step) {
    state.positions = q0 + step * qdot;
    state.velocities = v0 + step * vdot;
    forward_dynamics(model, state);
    const Energies e = compute_energies(model, state);
    return e.kinetic + e.potential + e.spring;
  };
  const double rate = (energy_at(h) - energy_at(-h)) / (2 * h);
  EXPECT_NEAR(rate, -power, 1e-5 * (1.0 + std::abs(power)));
}

} // namespace
} // namespace cvs
