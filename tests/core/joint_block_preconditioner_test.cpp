// The Krylov solver's joint-block preconditioner (core/joint_block_preconditioner): exact where a
// joint's block is the whole Jacobian, and a run with it agrees with the dense solver's.
#include "core/joint_block_preconditioner.hpp"
#include "core/simulate.hpp"
#include "tests/core/test_models.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cvs {
namespace joint_block_preconditioner_test {

// A rotor on a pin with a spring k and viscous damping c: y = (angle, rate, dissipated energy),
// J = [[0, 1], [-k / I, -c / I]], and the preconditioner is (I - gamma J)^-1 itself.
TEST(JointBlockPreconditioner, OnOneJointIsTheInverseOfTheNewtonMatrix) {
  const double inertia = 0.02, k = 30.0, c = 0.4, gamma = 2e-3;
  Model model = test::pin_rotor(inertia, 0.3, -1.5);
  model.joints[0].axes[0].spring.linear = k;
  model.joints[0].axes[0].damping.viscous = c;
  State state = make_state(model);
  const double i = inertia; // the rotor's CG is on the axis: its articulated inertia is its own
  std::vector<double> y(flat_state_size(state));
  store_state(state, y.data());
  JointBlockPreconditioner preconditioner(model, state);
  preconditioner.setup(model, state, 0.0, y.data(), gamma);
  const double r[3] = {0.7, -2.0, 5.0};
  double z[3];
  preconditioner.solve(r, z);
  // (I - gamma J) z = r, solved by hand.
  const double a = 1.0, b = -gamma, d = gamma * k / i, e = 1.0 + gamma * c / i;
  const double determinant = a * e - b * d;
  EXPECT_NEAR(z[0], (e * r[0] - b * r[1]) / determinant, 1e-6 * std::abs(z[0]));
  EXPECT_NEAR(z[1], (a * r[1] - d * r[0]) / determinant, 1e-6 * std::abs(z[1]));
  EXPECT_EQ(z[2], r[2]);
}

// A 32-segment ball chain over 20 ms: GMRES with the joint blocks against the dense LU, each
// to its tolerances (relative 1e-8, absolute 1e-10).
TEST(JointBlockPreconditioner, KrylovRunAgreesWithTheDenseRun) {
  Model model = test::straight_ball_chain(32);
  for (auto& joint : model.joints) {
    joint.axes[0].spring.linear = 0.56;
    joint.axes[1].spring.linear = 0.23;
    joint.axes[0].damping.viscous = 0.0011;
  }
  model.solver.end_time = 0.02;
  model.solver.output_interval = 0.001;
  model.outputs.push_back(test::output_request("tip", OutputRequest::Kind::segment_position, 31, {"x", "y", "z"}));
  finalize_model(model);
  const Results dense = simulate(model);
  model.solver.linear_solver = LinearSolver::krylov;
  const Results krylov = simulate(model);
  ASSERT_EQ(dense.time.size(), krylov.time.size());
  const auto& a = dense.find_channel("tip.x")->values;
  const auto& b = krylov.find_channel("tip.x")->values;
  const double travel = std::abs(a.back() - a.front());
  EXPECT_GT(travel, 1e-3); // m: the tip falls
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_NEAR(b[k], a[k], 1e-6 * travel) << dense.time[k];
}

} // namespace joint_block_preconditioner_test
} // namespace cvs
