// The integrator's Jacobian kept across a restart at a belt update. CVODE computes a fresh dense
// difference-quotient Jacobian (one right-hand side per state) after every re-initialisation; a
// belt update moves the right-hand side only a little, so the first Jacobian asked for after it
// is the one saved just before (a modified Newton iteration converges to the same corrector; if it
// does not, CVODE asks again and gets a fresh one). Joint events restart without it.
#pragma once

#include <cvodes/cvodes.h>
#include <sundials/sundials_matrix.h>

namespace cvs {

struct RestartJacobian {
  void* memory = nullptr;          // CVODE's, for the error weights and the step size
  CVRhsFn right_hand_side = nullptr;
  void* user_data = nullptr;       // the right-hand side's
  SUNMatrix saved = nullptr;       // the last Jacobian computed, owned
  bool saved_valid = false;
  bool reuse_next = false;         // set at a belt restart: answer the next request with `saved`
  long evaluations = 0;            // right-hand sides spent on Jacobians
  RestartJacobian() = default;
  RestartJacobian(const RestartJacobian&) = delete;
  RestartJacobian& operator=(const RestartJacobian&) = delete;
  ~RestartJacobian();
};

// The Jacobian for CVODE's Jacobian function (CVLsJacFn): CVODE's own dense
// difference quotients (cvLsDenseDQJac: increments max(sqrt(u)|y_j|, m / w_j) with
// m = 1000 |h| u N ||f||_wrms), or the saved matrix when a belt restart asked for it.
int evaluate_restart_jacobian(RestartJacobian& kept, sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix jacobian,
                              N_Vector work_1, N_Vector work_2, N_Vector work_3);

} // namespace cvs
