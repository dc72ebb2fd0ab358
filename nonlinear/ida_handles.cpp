#include "nonlinear/ida_handles.hpp"

#include <cstdlib>

namespace whipple {

std::string ida_flag_name(int flag) {
  // IDAGetReturnFlagName returns a malloc'ed string that the caller frees.
  std::unique_ptr<char, decltype(&std::free)> name(IDAGetReturnFlagName(flag), &std::free);
  return name ? std::string(name.get()) : std::to_string(flag);
}

void check_sundials(int flag, const char* call, std::string (*flag_name)(int)) {
  if (flag < 0) throw SundialsError(std::string(call) + " failed: " + flag_name(flag));
}

namespace {
template <class Pointer>
Pointer check_allocated(Pointer pointer, const char* call) {
  if (pointer == nullptr) throw SundialsError(std::string(call) + " returned NULL");
  return pointer;
}
}  // namespace

SunContext::SunContext() { check_sundials(SUNContext_Create(nullptr, &context_), "SUNContext_Create"); }

SunContext::~SunContext() { SUNContext_Free(&context_); }

SerialVector::SerialVector(sunindextype length, const SunContext& context)
    : vector_(check_allocated(N_VNew_Serial(length, context.get()), "N_VNew_Serial")) {
  // The fused operations do a linear combination of k vectors in one pass instead of k - 1
  // N_VLinearSum calls (the integrators' stage sums and interpolants); clones inherit them.
  check_sundials(N_VEnableFusedOps_Serial(vector_.get(), SUNTRUE), "N_VEnableFusedOps_Serial");
}

DenseLinearSystem::DenseLinearSystem(const SerialVector& template_vector, const SunContext& context)
    : matrix_(check_allocated(
          SUNDenseMatrix(template_vector.size(), template_vector.size(), context.get()),
          "SUNDenseMatrix")),
      solver_(check_allocated(SUNLinSol_Dense(template_vector.get(), matrix_.get(), context.get()),
                              "SUNLinSol_Dense")) {}

IdaMemory::IdaMemory(const SunContext& context)
    : memory_(check_allocated(IDACreate(context.get()), "IDACreate")) {}

IdaMemory::~IdaMemory() { IDAFree(&memory_); }

}  // namespace whipple
