#include "core/restart_jacobian.hpp"

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <gtest/gtest.h>

namespace cvs {
namespace {

// y' = A y with A = [[-2, 1], [0.5, -3]]: the Jacobian is A everywhere.
int linear_system(sunrealtype, N_Vector y, N_Vector ydot, void*) {
  const sunrealtype* v = N_VGetArrayPointer(y);
  sunrealtype* d = N_VGetArrayPointer(ydot);
  d[0] = -2.0 * v[0] + 1.0 * v[1];
  d[1] = 0.5 * v[0] - 3.0 * v[1];
  return 0;
}

class RestartJacobianTest : public ::testing::Test {
 protected:
  void SetUp() override {
    SUNContext_Create(nullptr, &context);
    y = N_VNew_Serial(2, context);
    N_VGetArrayPointer(y)[0] = 1.0;
    N_VGetArrayPointer(y)[1] = -0.5;
    memory = CVodeCreate(CV_BDF, context);
    CVodeInit(memory, linear_system, 0.0, y);
    CVodeSStolerances(memory, 1e-8, 1e-10);
    matrix = SUNDenseMatrix(2, 2, context);
    solver = SUNLinSol_Dense(y, matrix, context);
    CVodeSetLinearSolver(memory, solver, matrix);
    kept.memory = memory;
    kept.right_hand_side = linear_system;
    for (N_Vector& w : work) w = N_VClone(y);
    fy = N_VClone(y);
    jacobian = SUNDenseMatrix(2, 2, context);
    sunrealtype t = 0.0;
    CVode(memory, 0.01, y, &t, CV_ONE_STEP);
  }
  void TearDown() override {
    SUNMatDestroy(jacobian);
    N_VDestroy(fy);
    for (N_Vector& w : work) N_VDestroy(w);
    SUNLinSolFree(solver);
    SUNMatDestroy(matrix);
    CVodeFree(&memory);
    N_VDestroy(y);
    SUNContext_Free(&context);
  }
  int evaluate(double first, double second) {
    N_VGetArrayPointer(y)[0] = first;
    N_VGetArrayPointer(y)[1] = second;
    linear_system(0.0, y, fy, nullptr);
    return evaluate_restart_jacobian(kept, 0.0, y, fy, jacobian, work[0], work[1], work[2]);
  }
  SUNContext context = nullptr;
  N_Vector y = nullptr, fy = nullptr;
  N_Vector work[3] = {nullptr, nullptr, nullptr};
  void* memory = nullptr;
  SUNMatrix matrix = nullptr, jacobian = nullptr;
  SUNLinearSolver solver = nullptr;
  RestartJacobian kept;
};

TEST_F(RestartJacobianTest, DifferenceQuotientsGiveTheLinearSystemsMatrix) {
  ASSERT_EQ(evaluate(1.0, -0.5), 0);
  const double expected[2][2] = {{-2.0, 1.0}, {0.5, -3.0}};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(SM_ELEMENT_D(jacobian, i, j), expected[i][j], 1e-6);
  EXPECT_EQ(kept.evaluations, 2);
  EXPECT_TRUE(kept.saved_valid);
}

TEST_F(RestartJacobianTest, AfterARestartTheSavedMatrixAnswersOnceWithoutEvaluating) {
  ASSERT_EQ(evaluate(1.0, -0.5), 0);
  SM_ELEMENT_D(kept.saved, 0, 0) = 42.0; // marks the saved copy
  kept.reuse_next = true;
  ASSERT_EQ(evaluate(3.0, 2.0), 0);
  EXPECT_EQ(SM_ELEMENT_D(jacobian, 0, 0), 42.0);
  EXPECT_EQ(kept.evaluations, 2) << "no right-hand side spent";
  EXPECT_FALSE(kept.reuse_next);
  // The next request is evaluated afresh.
  ASSERT_EQ(evaluate(3.0, 2.0), 0);
  EXPECT_NEAR(SM_ELEMENT_D(jacobian, 0, 0), -2.0, 1e-6);
  EXPECT_EQ(kept.evaluations, 4);
}

} // namespace
} // namespace cvs
