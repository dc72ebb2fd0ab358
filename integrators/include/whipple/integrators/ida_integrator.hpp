// A DAE integrator F(t, y, y') = 0 on SUNDIALS IDA (variable-order BDF, dense direct linear
// solver), with RAII ownership of every SUNDIALS object and C++ callbacks that never let an
// exception cross into C (see whipple/integrators/callback.hpp). SUNDIALS stays behind this
// header: its objects live in ida_integrator.cpp.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "whipple/integrators/callback.hpp"

namespace whipple {

/// Tolerances and Newton settings of one IDA run.
struct IdaSettings {
  double rtol = 1e-10;       ///< relative tolerance (all components)
  std::vector<double> atol;  ///< absolute tolerance per component (size = system size)
  /// IDASetNonlinConvCoef: the Newton iteration stops when its estimated error is below this
  /// fraction of the tolerances. IDA's default 0.33 leaves the algebraic unknowns, which the
  /// error test does not see, at a third of their tolerance; 0.1 holds the section 8 run's
  /// own constraints several times tighter for about 1 % more steps (docs/performance.md,
  /// "Settings chosen by measurement").
  double newton_convergence_coefficient = 0.1;
};

class IdaIntegrator {
 public:
  /// r = F(t, y, y'); throw RecoverableCallbackError to ask for a smaller step.
  using ResidualFunction = std::function<void(double t, const double* y, const double* yp, double* r)>;
  /// J = dF/dy + cj dF/dy' at (t, y, y'), written column-major (n x n).
  using JacobianFunction = std::function<void(double t, double cj, const double* y, const double* yp, double* J)>;
  /// g(t, y, y'): IDA locates the times where a component changes sign.
  using RootFunction = std::function<void(double t, const double* y, const double* yp, double* g)>;

  /// Sets up IDA at a consistent (t0, y0, yp0); every component enters the local error test
  /// until set_algebraic() says otherwise. @throws SundialsError if a setup call fails,
  /// ComputationError if the sizes of y0, yp0 and atol differ (the caller's layout is wrong).
  IdaIntegrator(ResidualFunction residual, double t0, const std::vector<double>& y0, const std::vector<double>& yp0,
                const IdaSettings& settings);
  ~IdaIntegrator();
  IdaIntegrator(const IdaIntegrator&) = delete;
  IdaIntegrator& operator=(const IdaIntegrator&) = delete;

  /// Marks the components with `algebraic[i]` true as algebraic (IDASetId 0) and leaves them
  /// out of the local error test (IDASetSuppressAlg); may be called again between calls to
  /// step() as the split changes. @throws SundialsError, ComputationError (size).
  void set_algebraic(const std::vector<bool>& algebraic);

  /// Replaces IDA's difference-quotient Jacobian by `jacobian` (IDASetJacFn).
  /// @throws SundialsError.
  void set_jacobian(JacobianFunction jacobian);

  /// Root functions, `count` components, located exactly by IDA (IDARootInit).
  /// @throws SundialsError.
  void set_roots(int count, RootFunction roots);

  /// IDA never steps past `t_stop` (IDASetStopTime): for the end of a run, past which the
  /// residual need not be defined. @throws SundialsError.
  void set_stop_time(double t_stop);

  /// Takes one internal step towards `t_toward` (IDA_ONE_STEP; `t_toward` sets the direction
  /// and the first step's size, IDA's heuristic of 0.001 |t_toward - t|): y(), yp() are then
  /// IDA's solution at the step's end, or its interpolant at a root inside the step. After a
  /// failure, t(), y() and yp() are those of the last accepted step (IDASolve returns them).
  AdvanceOutcome step(double t_toward);

  /// y(t) from IDA's interpolating polynomial of the last step (IDAGetDky, k = 0), for t in
  /// that step; at its end t_n the history's first column, the solution Newton converged to.
  /// @throws SundialsError if t is outside the last step.
  void interpolate(double t, double* y) const;

  /// IDA's time t_n of the last internal step (IDAGetCurrentTime); t() is that of a root
  /// inside the step when step() returned one.
  double step_time() const;

  /// Starts IDA afresh at a consistent (t, y, yp) (IDAReInit): order one, a new first step,
  /// the root functions, stop time and algebraic components kept. steps() goes on counting.
  /// @throws SundialsError.
  void restart(double t, const double* y, const double* yp);

  double t() const { return t_; }           ///< time of y() and yp()
  const double* y() const { return y_; }    ///< solution at t()
  const double* yp() const { return yp_; }  ///< its derivative at t()
  /// Per root component: +1 / -1 if it crossed upward / downward at the last root stop, 0 if not.
  std::vector<int> roots_found() const;
  long steps() const;  ///< internal steps taken so far, restarts included
  /// Whether the last failure was one step's repeated Newton or error-test failures
  /// (IDA_CONV_FAIL, IDA_ERR_FAIL), which a fresh start in another residual may avoid.
  bool failed_to_converge() const;
  /// IDA's message and flag name (or the callback's exception) of the last failure.
  const std::string& failure_message() const { return failure_message_; }

 private:
  struct Sundials;  // the SUNDIALS objects and the C callbacks into this integrator

  ResidualFunction residual_;
  JacobianFunction jacobian_;
  RootFunction roots_;
  int root_count_ = 0;
  CallbackErrorSlot callback_error_;
  std::string last_ida_message_;
  std::string failure_message_;
  int failure_flag_ = 0;
  long steps_before_restart_ = 0;
  double t_;
  std::unique_ptr<Sundials> sundials_;
  double* y_;  // the storage of sundials_' y and yp vectors
  double* yp_;
};

}  // namespace whipple
