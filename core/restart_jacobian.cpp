#include "core/restart_jacobian.hpp"

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>

namespace cvs {

RestartJacobian::~RestartJacobian() {
  if (saved) SUNMatDestroy(saved);
}

int evaluate_restart_jacobian(RestartJacobian& kept, sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix jacobian,
                              N_Vector work_1, N_Vector work_2, N_Vector work_3) {
  if (kept.reuse_next && kept.saved_valid) {
    kept.reuse_next = false;
    return SUNMatCopy(kept.saved, jacobian);
  }
  kept.reuse_next = false;
  // work_1: the perturbed state; work_2: its right-hand side; work_3: the error weights.
  const sunindextype size = N_VGetLength(y);
  CVodeGetErrWeights(kept.memory, work_3);
  sunrealtype step = 0.0;
  CVodeGetCurrentStep(kept.memory, &step);
  const sunrealtype unit_roundoff = SUN_UNIT_ROUNDOFF;
  const sunrealtype root_roundoff = std::sqrt(unit_roundoff);
  const sunrealtype f_norm = N_VWrmsNorm(fy, work_3);
  const sunrealtype smallest_increment =
      f_norm != 0.0 ? 1000.0 * std::abs(step) * unit_roundoff * static_cast<sunrealtype>(size) * f_norm : 1.0;
  N_VScale(1.0, y, work_1);
  sunrealtype* perturbed = N_VGetArrayPointer(work_1);
  const sunrealtype* weights = N_VGetArrayPointer(work_3);
  const sunrealtype* base = N_VGetArrayPointer(fy);
  const sunrealtype* shifted = N_VGetArrayPointer(work_2);
  for (sunindextype j = 0; j < size; ++j) {
    const sunrealtype kept_value = perturbed[j];
    const sunrealtype increment = std::max(root_roundoff * std::abs(kept_value), smallest_increment / weights[j]);
    perturbed[j] += increment;
    const int flag = kept.right_hand_side(t, work_1, work_2, kept.user_data);
    ++kept.evaluations;
    perturbed[j] = kept_value;
    if (flag != 0) return flag;
    sunrealtype* column = SUNDenseMatrix_Column(jacobian, j);
    for (sunindextype i = 0; i < size; ++i) column[i] = (shifted[i] - base[i]) / increment;
  }
  if (!kept.saved) kept.saved = SUNMatClone(jacobian);
  kept.saved_valid = SUNMatCopy(jacobian, kept.saved) == 0;
  return 0;
}

} // namespace cvs
