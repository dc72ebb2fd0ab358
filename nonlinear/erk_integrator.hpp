// An ODE integrator y' = f(t, y) on SUNDIALS ARKODE's ERKStep (explicit embedded Runge-Kutta,
// adaptive steps), stepped one internal step at a time so that the caller can look at each
// accepted step, with RAII ownership of the SUNDIALS objects and callbacks that never let an
// exception cross into C (nonlinear/ida_callback.hpp).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <arkode/arkode_erkstep.h>

#include "nonlinear/ida_callback.hpp"
#include "nonlinear/ida_handles.hpp"

namespace whipple {

/// ARKODE's name of a return flag, e.g. "ARK_TOO_MUCH_WORK".
std::string arkode_flag_name(int flag);

struct ErkSettings {
  double rtol = 1e-10;       ///< relative tolerance (all components)
  std::vector<double> atol;  ///< absolute tolerance per component (size = system size)
  /// The Butcher table (ARKODE_ERKTableID). Fehlberg 13-7-8: order 8, its error estimated
  /// with order 7. Measured on the section 8 run when it was chosen, against
  /// ARKODE_VERNER_8_5_6 (order 6, its estimate of order 5): 365 against 2,515 steps at rtol
  /// 1e-10, with less energy drift.
  int table = ARKODE_FEHLBERG_13_7_8;
  /// Degree of ARKODE's Hermite interpolant for outputs between steps: 4 evaluates the
  /// right-hand side at one inner point of the step (t_{n+1} - h/3) for each output, 5 at two,
  /// for about the same error in the section 8 run's samples (2.6e-9 against 1.9e-9 at rtol
  /// 1e-10; 3 gives 1.3e-7).
  int interpolant_degree = 4;
};

class ErkIntegrator {
 public:
  /// y_dot = f(t, y).
  using RhsFunction = std::function<void(double t, const double* y, double* y_dot)>;
  /// g(t, y): ARKODE locates the times where a component changes sign.
  using RootFunction = std::function<void(double t, const double* y, double* g)>;

  /// @throws SundialsError if a setup call fails, ComputationError if y0 and atol differ in size.
  ErkIntegrator(RhsFunction rhs, double t0, const std::vector<double>& y0, const ErkSettings& settings);

  /// Root functions, `count` components, located by ARKODE (ERKStepRootInit). @throws SundialsError.
  void set_roots(int count, RootFunction roots);

  /// ARKODE never steps past `t_stop` (ERKStepSetStopTime). @throws SundialsError.
  void set_stop_time(double t_stop);

  /// One internal step (ARK_ONE_STEP), cut short by the stop time or a root; y() is then the
  /// solution at t().
  AdvanceOutcome step();

  /// The solution at a time inside the last step, from ARKODE's interpolant (ERKStepGetDky).
  /// @throws SundialsError if t is outside the last step.
  void interpolate(double t, double* y);

  /// Continues from (t(), y) with the step size history kept (ERKStepReset): for the same
  /// solution re-expressed in new unknowns. @throws SundialsError.
  void reset(const double* y);

  double t() const { return t_; }                ///< time of y()
  const double* y() const { return y_.data(); }  ///< solution at t()
  /// Per root component: +1 / -1 if it crossed upward / downward at the last root stop, 0 if not.
  std::vector<int> roots_found() const;
  long steps() const;  ///< internal steps taken so far
  /// ARKODE's message and flag name (or the callback's exception) of the last failure.
  const std::string& failure_message() const { return failure_message_; }

 private:
  static int rhs_callback(sunrealtype t, N_Vector y, N_Vector y_dot, void* self);
  static int root_callback(sunrealtype t, N_Vector y, sunrealtype* g, void* self);
  static void error_callback(int code, const char* module, const char* function, char* message,
                             void* self);

  struct MemoryDeleter { void operator()(void* memory) const { ERKStepFree(&memory); } };

  RhsFunction rhs_;
  RootFunction roots_;
  int root_count_ = 0;
  CallbackErrorSlot callback_error_;
  std::string last_arkode_message_;
  std::string failure_message_;
  double t_;
  // Declaration order matters: the context first, so that it is destroyed last.
  SunContext context_;
  SerialVector y_, atol_, interpolated_;
  std::unique_ptr<void, MemoryDeleter> erk_;
};

}  // namespace whipple
