// The solver of the linear systems of IDA's Newton iteration, J x = b with J = dF/dy + c_j
// dF/dy' in a SUNDIALS dense matrix: a SUNLinearSolver of the direct type (SUNDIALS 6.4 user
// guide, "The SUNLinearSolver API": gettype; setup factors the matrix in place; solve). It
// does the arithmetic of SUNDIALS' own dense solver (SUNLinSol_Dense: Gaussian elimination
// with partial pivoting by columns, the multipliers scaled by the pivot's reciprocal, then the
// forward and back substitutions by columns) in the same order, so its results are the same
// to the bit, on contiguous columns whose loops the compiler unrolls and vectorizes: SUNDIALS'
// version reaches each entry through a pointer per column, several times the work on the
// DAE's 16 unknowns (docs/nonlinear-model.md, "What a run by IDA costs").
#pragma once

#include <vector>

#include <sundials/sundials_linearsolver.h>

#include "ida_handles.hpp"

namespace whipple {

class LuLinearSolver {
 public:
  /// For systems of `size` unknowns. @throws SundialsError if the solver cannot be created.
  LuLinearSolver(sunindextype size, const SunContext& context);
  ~LuLinearSolver();
  LuLinearSolver(const LuLinearSolver&) = delete;
  LuLinearSolver& operator=(const LuLinearSolver&) = delete;
  SUNLinearSolver get() const { return solver_; }

 private:
  static SUNLinearSolver_Type type(SUNLinearSolver);
  static int setup(SUNLinearSolver solver, SUNMatrix A);
  static int solve(SUNLinearSolver solver, SUNMatrix A, N_Vector x, N_Vector b, sunrealtype tol);

  SUNLinearSolver solver_ = nullptr;
  std::vector<sunindextype> pivots_;  ///< the row swapped with row k at step k
};

}  // namespace whipple
