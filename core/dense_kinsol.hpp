// The SUNDIALS objects of one small KINSOL solve with a dense Jacobian, freed together: the
// static air bag's balance (core/airbag_equilibrium) and the seated start (core/seated_equilibrium).
#pragma once

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

namespace cvs {

struct DenseKinsol {
  SUNContext context = nullptr;
  N_Vector unknowns = nullptr, scale = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver linear_solver = nullptr;
  void* memory = nullptr;
  DenseKinsol() = default;
  DenseKinsol(const DenseKinsol&) = delete;
  DenseKinsol& operator=(const DenseKinsol&) = delete;
  ~DenseKinsol() {
    if (memory) KINFree(&memory);
    if (linear_solver) SUNLinSolFree(linear_solver);
    if (matrix) SUNMatDestroy(matrix);
    if (scale) N_VDestroy(scale);
    if (unknowns) N_VDestroy(unknowns);
    if (context) SUNContext_Free(&context);
  }
};

} // namespace cvs
