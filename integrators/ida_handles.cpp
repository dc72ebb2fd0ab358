#include "ida_handles.hpp"

#include <cmath>
#include <cstdlib>

namespace whipple {

std::string ida_flag_name(int flag) {
  // IDAGetReturnFlagName returns a malloc'ed string that the caller frees.
  std::unique_ptr<char, decltype(&std::free)> name(IDAGetReturnFlagName(flag), &std::free);
  return name ? std::string(name.get()) : std::to_string(flag);
}

void check_sundials(int flag, const char* call) {
  if (flag < 0) throw SundialsError(std::string(call) + " failed: " + ida_flag_name(flag));
}

namespace {
template <class Pointer>
Pointer check_allocated(Pointer pointer, const char* call) {
  if (pointer == nullptr) throw SundialsError(std::string(call) + " returned NULL");
  return pointer;
}

/// z = sum_i c_i X_i, IDA's predictor and interpolant sums (N_VLinearCombination in the
/// SUNDIALS user guide, section "Fused and vector array operations"), entry by entry: for
/// the few entries of the bicycle's vectors the serial version's vector-by-vector loops cost
/// several times the arithmetic (docs/performance.md, "Settings chosen by measurement").
/// The sum is taken in the same order, so the result is the same (one and two vectors go to
/// the serial version, which calls N_VScale and N_VLinearSum as SUNDIALS does); z may be one
/// of the X_i, as each entry is read before it is written.
int linear_combination(int nvec, sunrealtype* c, N_Vector* X, N_Vector z) {
  constexpr int kMaxVectors = 32;
  if (nvec < 3 || nvec > kMaxVectors) return N_VLinearCombination_Serial(nvec, c, X, z);
  const sunrealtype* x[kMaxVectors];
  for (int i = 0; i < nvec; ++i) x[i] = NV_DATA_S(X[i]);
  sunrealtype* out = NV_DATA_S(z);
  const sunindextype n = NV_LENGTH_S(z);
  for (sunindextype j = 0; j < n; ++j) {
    sunrealtype sum = c[0] * x[0][j];
    for (int i = 1; i < nvec; ++i) sum += c[i] * x[i][j];
    out[j] = sum;
  }
  return 0;
}

/// sqrt(sum_i (x_i w_i)^2 / n) over the entries with id_i > 0 (all of them without id): IDA's
/// weighted root-mean-square norms of its error and convergence tests (N_VWrmsNorm and
/// N_VWrmsNormMask in the SUNDIALS user guide), entry by entry. Summed in the order of the
/// serial version, with its square root of a sum that is not positive taken as 0, so the
/// norms are the same to the bit, for fewer instructions on the bicycle's 16 entries
/// (docs/nonlinear-model.md, "What a run by IDA costs").
sunrealtype wrms_norm(N_Vector x, N_Vector w, const sunrealtype* id) {
  const sunrealtype* xd = NV_DATA_S(x);
  const sunrealtype* wd = NV_DATA_S(w);
  const sunindextype n = NV_LENGTH_S(x);
  sunrealtype sum = 0.0;
  for (sunindextype j = 0; j < n; ++j) {
    if (id != nullptr && !(id[j] > 0.0)) continue;
    const sunrealtype weighted = xd[j] * wd[j];
    sum += weighted * weighted;
  }
  const sunrealtype mean = sum / static_cast<sunrealtype>(n);
  return mean <= 0.0 ? 0.0 : std::sqrt(mean);
}

sunrealtype wrms_norm_all(N_Vector x, N_Vector w) { return wrms_norm(x, w, nullptr); }

sunrealtype wrms_norm_mask(N_Vector x, N_Vector w, N_Vector id) { return wrms_norm(x, w, NV_DATA_S(id)); }

/// z_j = op(x_j, y_j) for every entry; z may be x or y, as each entry is read before it is written.
template <class Op>
void each_entry(N_Vector x, N_Vector y, N_Vector z, Op op) {
  const sunrealtype* xd = NV_DATA_S(x);  // the serial vector's own fields, not a call each
  const sunrealtype* yd = NV_DATA_S(y);
  sunrealtype* zd = NV_DATA_S(z);
  const sunindextype n = NV_LENGTH_S(z);
  for (sunindextype j = 0; j < n; ++j) zd[j] = op(xd[j], yd[j]);
}

/// z = a x + b y (N_VLinearSum), IDA's most frequent vector operation, entry by entry. Each of
/// the serial version's special cases (a or b one or minus one, a = +-b) takes its operation
/// (x + y, b y - x, a (x + y), ...), so the result is the same to the bit.
void linear_sum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z) {
  using R = sunrealtype;
  if (b == 1.0 && z == y) {  // y += a x
    if (a == 1.0) return each_entry(x, y, z, [](R u, R v) { return v + u; });
    if (a == -1.0) return each_entry(x, y, z, [](R u, R v) { return v - u; });
    return each_entry(x, y, z, [a](R u, R v) { return v + a * u; });
  }
  if (a == 1.0 && z == x) {  // x += b y
    if (b == 1.0) return each_entry(x, y, z, [](R u, R v) { return u + v; });
    if (b == -1.0) return each_entry(x, y, z, [](R u, R v) { return u - v; });
    return each_entry(x, y, z, [b](R u, R v) { return u + b * v; });
  }
  if (a == 1.0 && b == 1.0) return each_entry(x, y, z, [](R u, R v) { return u + v; });
  if (a == 1.0 && b == -1.0) return each_entry(x, y, z, [](R u, R v) { return u - v; });
  if (a == -1.0 && b == 1.0) return each_entry(x, y, z, [](R u, R v) { return v - u; });
  if (a == 1.0) return each_entry(x, y, z, [b](R u, R v) { return b * v + u; });
  if (b == 1.0) return each_entry(x, y, z, [a](R u, R v) { return a * u + v; });
  if (a == -1.0) return each_entry(x, y, z, [b](R u, R v) { return b * v - u; });
  if (b == -1.0) return each_entry(x, y, z, [a](R u, R v) { return a * u - v; });
  if (a == b) return each_entry(x, y, z, [a](R u, R v) { return a * (u + v); });
  if (a == -b) return each_entry(x, y, z, [a](R u, R v) { return a * (u - v); });
  each_entry(x, y, z, [a, b](R u, R v) { return a * u + b * v; });
}

/// z = c x (N_VScale) entry by entry, as the serial version computes it (x itself for c = 1,
/// -x for c = -1).
void scale(sunrealtype c, N_Vector x, N_Vector z) {
  using R = sunrealtype;
  if (z != x && c == 1.0) return each_entry(x, x, z, [](R u, R) { return u; });
  if (z != x && c == -1.0) return each_entry(x, x, z, [](R u, R) { return -u; });
  each_entry(x, x, z, [c](R u, R) { return c * u; });
}

/// z = c (N_VConst), |x| (N_VAbs) and 1 / x (N_VInv) entry by entry: IDA's error weights.
void constant(sunrealtype c, N_Vector z) {
  each_entry(z, z, z, [c](sunrealtype, sunrealtype) { return c; });
}
void absolute(N_Vector x, N_Vector z) {
  each_entry(x, x, z, [](sunrealtype u, sunrealtype) { return std::abs(u); });
}
void inverse(N_Vector x, N_Vector z) {
  each_entry(x, x, z, [](sunrealtype u, sunrealtype) { return 1.0 / u; });
}

/// Z_i = a X_i + b Y_i (N_VLinearSumVectorArray) by linear_sum. The serial version takes its
/// special cases once for the arrays, testing Z == Y for the arrays where linear_sum tests z_i
/// == y_i; where the two differ, both cases take the same operation (y + a x and a x + y), so
/// the result is the same to the bit.
int linear_sum_arrays(int nvec, sunrealtype a, N_Vector* X, sunrealtype b, N_Vector* Y, N_Vector* Z) {
  for (int i = 0; i < nvec; ++i) linear_sum(a, X[i], b, Y[i], Z[i]);
  return 0;
}
}  // namespace

SunContext::SunContext() { check_sundials(SUNContext_Create(nullptr, &context_), "SUNContext_Create"); }

SunContext::~SunContext() { SUNContext_Free(&context_); }

SerialVector::SerialVector(sunindextype length, const SunContext& context)
    : vector_(check_allocated(N_VNew_Serial(length, context.get()), "N_VNew_Serial")) {
  // The fused operations do a linear combination of k vectors in one pass instead of k - 1
  // N_VLinearSum calls; clones (the integrator's work vectors) inherit the operations.
  check_sundials(N_VEnableFusedOps_Serial(vector_.get(), SUNTRUE), "N_VEnableFusedOps_Serial");
  vector_->ops->nvlinearcombination = &linear_combination;
  vector_->ops->nvlinearsum = &linear_sum;
  vector_->ops->nvscale = &scale;
  vector_->ops->nvconst = &constant;
  vector_->ops->nvabs = &absolute;
  vector_->ops->nvinv = &inverse;
  vector_->ops->nvlinearsumvectorarray = &linear_sum_arrays;
  vector_->ops->nvwrmsnorm = &wrms_norm_all;
  vector_->ops->nvwrmsnormmask = &wrms_norm_mask;
}

DenseMatrix::DenseMatrix(const SerialVector& template_vector, const SunContext& context)
    : matrix_(check_allocated(SUNDenseMatrix(template_vector.size(), template_vector.size(), context.get()),
                              "SUNDenseMatrix")) {}

IdaMemory::IdaMemory(const SunContext& context) : memory_(check_allocated(IDACreate(context.get()), "IDACreate")) {}

IdaMemory::~IdaMemory() { IDAFree(&memory_); }

}  // namespace whipple
