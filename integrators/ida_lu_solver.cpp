#include "ida_lu_solver.hpp"

#include <cmath>
#include <utility>

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

namespace whipple {

namespace {

/// P A = L U in place (A column-major, n x n; L unit lower without its diagonal, U upper),
/// p[k] the row swapped with row k. @return 0, or k + 1 for a zero pivot at step k.
/// Inline, so that the call with n = 16 is compiled for that size.
inline sunindextype factor(sunrealtype* a, sunindextype n, sunindextype* p) {
  for (sunindextype k = 0; k < n; ++k) {
    sunrealtype* column_k = a + k * n;
    sunindextype pivot = k;
    for (sunindextype i = k + 1; i < n; ++i)
      if (std::abs(column_k[i]) > std::abs(column_k[pivot])) pivot = i;
    p[k] = pivot;
    if (column_k[pivot] == 0.0) return k + 1;
    if (pivot != k)
      for (sunindextype j = 0; j < n; ++j) std::swap(a[j * n + pivot], a[j * n + k]);
    const sunrealtype reciprocal = 1.0 / column_k[k];
    for (sunindextype i = k + 1; i < n; ++i) column_k[i] *= reciprocal;
    for (sunindextype j = k + 1; j < n; ++j) {
      sunrealtype* column_j = a + j * n;
      const sunrealtype a_kj = column_j[k];
      if (a_kj == 0.0) continue;
      for (sunindextype i = k + 1; i < n; ++i) column_j[i] -= a_kj * column_k[i];
    }
  }
  return 0;
}

/// b := A^-1 b from the factors of factor().
inline void substitute(const sunrealtype* a, sunindextype n, const sunindextype* p, sunrealtype* b) {
  for (sunindextype k = 0; k < n; ++k)
    if (p[k] != k) std::swap(b[k], b[p[k]]);
  for (sunindextype k = 0; k + 1 < n; ++k) {
    const sunrealtype* column_k = a + k * n;
    for (sunindextype i = k + 1; i < n; ++i) b[i] -= column_k[i] * b[k];
  }
  for (sunindextype k = n - 1; k > 0; --k) {
    const sunrealtype* column_k = a + k * n;
    b[k] /= column_k[k];
    for (sunindextype i = 0; i < k; ++i) b[i] -= column_k[i] * b[k];
  }
  b[0] /= a[0];
}

/// The DAE's size (dae_layout.hpp), for which the loops are compiled with constant bounds.
constexpr sunindextype kDaeSize = 16;

}  // namespace

LuLinearSolver::LuLinearSolver(sunindextype size, const SunContext& context)
    : solver_(SUNLinSolNewEmpty(context.get())), pivots_(static_cast<std::size_t>(size)) {
  if (solver_ == nullptr) throw SundialsError("SUNLinSolNewEmpty returned NULL");
  solver_->content = this;
  solver_->ops->gettype = &LuLinearSolver::type;
  solver_->ops->setup = &LuLinearSolver::setup;
  solver_->ops->solve = &LuLinearSolver::solve;
}

LuLinearSolver::~LuLinearSolver() { SUNLinSolFreeEmpty(solver_); }

SUNLinearSolver_Type LuLinearSolver::type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }

// Neither callback can throw. A zero pivot is recoverable, as SUNDIALS' dense solver reports
// it: IDA retries the step with another matrix.
int LuLinearSolver::setup(SUNLinearSolver solver, SUNMatrix A) {
  auto& self = *static_cast<LuLinearSolver*>(solver->content);
  const sunindextype n = SUNDenseMatrix_Rows(A);
  const sunindextype zero_pivot = n == kDaeSize ? factor(SUNDenseMatrix_Data(A), kDaeSize, self.pivots_.data())
                                                : factor(SUNDenseMatrix_Data(A), n, self.pivots_.data());
  return zero_pivot == 0 ? SUNLS_SUCCESS : SUNLS_LUFACT_FAIL;
}

int LuLinearSolver::solve(SUNLinearSolver solver, SUNMatrix A, N_Vector x, N_Vector b, sunrealtype) {
  const auto& self = *static_cast<const LuLinearSolver*>(solver->content);
  const sunindextype n = SUNDenseMatrix_Rows(A);
  sunrealtype* out = N_VGetArrayPointer(x);
  const sunrealtype* in = N_VGetArrayPointer(b);
  for (sunindextype i = 0; i < n; ++i) out[i] = in[i];
  if (n == kDaeSize)
    substitute(SUNDenseMatrix_Data(A), kDaeSize, self.pivots_.data(), out);
  else
    substitute(SUNDenseMatrix_Data(A), n, self.pivots_.data(), out);
  return SUNLS_SUCCESS;
}

}  // namespace whipple
