// RAII owners of the SUNDIALS objects the integrator uses (SUNDIALS 6.4): the context, serial
// N_Vectors, the dense matrix and the IDA memory (the linear solver: ida_lu_solver.hpp). Each owner frees
// its object exactly once; the context is declared first wherever these are members, so it
// is destroyed last (every other object was created with it).
#pragma once

#include <memory>
#include <string>

#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_types.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "whipple/common/error.hpp"

namespace whipple {

/// A SUNDIALS call failed (a setup call returned a negative flag or an allocation returned
/// NULL). The message names the call and IDA's flag name.
class SundialsError : public ComputationError {
 public:
  using ComputationError::ComputationError;
};

/// IDA's name of a return flag, e.g. "IDA_CONV_FAIL".
std::string ida_flag_name(int flag);

/// @throws SundialsError if `flag` < 0 (SUNDIALS' convention for failure), naming the flag.
void check_sundials(int flag, const char* call);

/// Owner of a SUNContext (created with SUNContext_Create(NULL, ...): no MPI communicator).
class SunContext {
 public:
  /// @throws SundialsError if the context cannot be created.
  SunContext();
  ~SunContext();
  SunContext(const SunContext&) = delete;
  SunContext& operator=(const SunContext&) = delete;
  SUNContext get() const { return context_; }

 private:
  SUNContext context_ = nullptr;
};

/// Owner of a serial N_Vector of fixed length.
class SerialVector {
 public:
  /// @throws SundialsError if the vector cannot be allocated.
  SerialVector(sunindextype length, const SunContext& context);
  N_Vector get() const { return vector_.get(); }
  /// Contiguous storage of the entries (serial vectors own one array).
  sunrealtype* data() const { return N_VGetArrayPointer(vector_.get()); }
  sunindextype size() const { return N_VGetLength(vector_.get()); }

 private:
  struct Deleter {
    void operator()(N_Vector v) const { N_VDestroy(v); }
  };
  std::unique_ptr<std::remove_pointer_t<N_Vector>, Deleter> vector_;
};

/// Owner of a square dense SUNMatrix of the vector's size (IDA's iteration matrix).
class DenseMatrix {
 public:
  /// @throws SundialsError if the matrix cannot be created.
  DenseMatrix(const SerialVector& template_vector, const SunContext& context);
  SUNMatrix get() const { return matrix_.get(); }

 private:
  struct MatrixDeleter {
    void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
  };
  std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter> matrix_;
};

/// Owner of an IDA integrator memory block (IDACreate / IDAFree).
class IdaMemory {
 public:
  /// @throws SundialsError if IDACreate fails.
  explicit IdaMemory(const SunContext& context);
  ~IdaMemory();
  IdaMemory(const IdaMemory&) = delete;
  IdaMemory& operator=(const IdaMemory&) = delete;
  void* get() const { return memory_; }

 private:
  void* memory_ = nullptr;
};

}  // namespace whipple
