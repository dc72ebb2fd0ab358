// An ODE integrator y' = f(t, y) by DOP853 (integrators/dop853_tableau.hpp): explicit
// Runge-Kutta of order 8 with adaptive steps (the error estimate and step-size control of
// Hairer, Norsett, Wanner, Solving Ordinary Differential Equations I, Section II.10), the
// method's dense output of order 7 between steps, and the times where root functions change
// sign located on that dense output. Stepped one accepted step at a time, so that the caller
// can look at each.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "whipple/integrators/callback.hpp"

namespace whipple {

struct ErkSettings {
  /// Relative tolerance (all components): a step is accepted when its error estimate, weighed
  /// component by component by atol_i + rtol max(|y_i|) at the step's two ends, has a norm
  /// of 1 or less.
  double rtol = 1e-10;
  std::vector<double> atol;  ///< absolute tolerance per component (size = system size)
};

class ErkIntegrator {
 public:
  /// y_dot = f(t, y). Throwing RecoverableCallbackError refuses the state (one the model
  /// cannot evaluate, reached by a too-long step): the step is tried again three times shorter.
  using RhsFunction = std::function<void(double t, const double* y, double* y_dot)>;
  /// g(t, y): the integrator stops where a component changes sign.
  using RootFunction = std::function<void(double t, const double* y, double* g)>;

  /// @throws ComputationError if y0 and atol differ in size.
  ErkIntegrator(RhsFunction rhs, double t0, const std::vector<double>& y0, const ErkSettings& settings);

  /// Root functions, `count` components, checked at the end of every step, and inside a step
  /// where their values and slopes at its ends say that one may change sign and back within
  /// it (dip_inside_step). A component that is exactly 0 where a step starts is read just
  /// after the start for that step's check; one that is not finite fails the step.
  void set_roots(int count, RootFunction roots);

  /// Steps end at `t_stop` at the latest (the step that reaches it ends exactly there).
  void set_stop_time(double t_stop);

  /// One step, cut short where a root function changes sign (then y() is the dense output's
  /// solution there, within 100 roundoffs of t of the root). A right-hand side that throws
  /// anything but RecoverableCallbackError, a root function that throws, an error estimate that is not finite, a step
  /// size that falls below the resolution of t or a step asked for at the stop time fails the step (failure_message()
  /// says why); t() and y() are then the last accepted step's end, and a step that failed before it was accepted leaves
  /// nothing to interpolate.
  AdvanceOutcome step();

  /// The solution at t inside the last step, from the dense output (its three extra stages
  /// are evaluated once per step, on the first call). @throws ComputationError if t is outside
  /// the last step or the state was reset since.
  void interpolate(double t, double* y);

  /// Continues from (t(), y) with the step size kept: for the same solution re-expressed in
  /// new unknowns. The last step can no longer be interpolated.
  void reset(const double* y);

  double t() const { return t_; }                ///< time of y()
  const double* y() const { return y_.data(); }  ///< solution at t()
  /// Per root component: +1 / -1 if it crossed upward / downward at the last root stop, 0 if not.
  const std::vector<int>& roots_found() const { return roots_found_; }
  long steps() const { return steps_; }  ///< steps accepted so far
  /// What ended the last failed step.
  const std::string& failure_message() const { return failure_message_; }

 private:
  double* stage(int i) { return k_.data() + static_cast<std::size_t>(i) * n_; }
  double initial_step();
  /// Tries steps from t_ until one passes the error test; false if the step size underflows.
  bool advance();
  /// The error estimate's norm of the step of size h just computed (Hairer's combination of
  /// the order-5 and order-3 estimates).
  double error_norm(double h) const;
  /// sum_{j < count} weights_j k_j, component m.
  double stage_sum(const double* weights, int count, std::size_t m) const;
  /// The stage state y_old + h sum_{j<i} a_ij k_j into out.
  void stage_state(int i, double h, const double* y_old, double* out) const;
  void build_dense_output();
  /// Looks for a sign change of the root functions over the last step; if found, moves t_ and
  /// y_ to it and returns true.
  bool stop_at_root();
  /// Whether a component whose ends have one sign may change sign and back inside the last
  /// step of size h, as the curvature of the last three ends says (always on the first step).
  bool may_dip(double h) const;
  /// The root functions' slopes at (t, y) with y' = f and values g there, into slope.
  void root_slopes(double t, const double* y, const double* f, const std::vector<double>& g,
                   std::vector<double>& slope);
  /// Looks inside the last step for a sign change that goes out and back between its ends (a
  /// normal force dipping below zero for less than a step): the dense output is evaluated
  /// where the cubic Hermite interpolant of a component's values and slopes at the ends comes
  /// near zero. If one changes sign there, the bracket's end moves there (t_hi, g_hi) and
  /// returns true.
  bool dip_inside_step(double& t_hi, std::vector<double>& g_hi);
  /// The root functions at (t, y) into g. @throws ComputationError if one is not finite.
  void evaluate_roots(double t, const double* y, std::vector<double>& g);

  RhsFunction rhs_;
  RootFunction roots_;
  int root_count_ = 0;
  std::size_t n_;
  double rtol_;
  std::vector<double> atol_;
  bool has_stop_ = false;
  double t_stop_ = 0;

  double t_;
  std::vector<double> y_, f_;  // the solution at t_ and its slope (valid when f_current_)
  bool f_current_ = false;
  double h_ = 0;  // the next step's size (0: not chosen yet)
  long steps_ = 0;

  // The last accepted step: [t_old_, t_old_ + h_last_], from y_old_ to y_end_, its stages.
  bool has_step_ = false;
  double t_old_ = 0, h_last_ = 0;
  std::vector<double> y_old_, y_end_, k_, work_;
  bool dense_built_ = false;
  std::vector<double> dense_;  // the seven vectors of the dense output's polynomial

  bool roots_started_ = false;  // g_old_ holds the root functions at t_
  // g_old_: at t_; g_lo_, g_hi_: a step's bracket; g_mid_: a point inside it (kept sized).
  std::vector<double> g_old_, g_lo_, g_hi_, g_mid_;
  // The root functions at the start of the step before (has_previous_), for their curvature;
  // their slopes at the last step's ends and where a dip is looked for (kept sized).
  bool has_previous_ = false;
  double t_previous_ = 0;
  std::vector<double> g_previous_, slope_old_, slope_new_, dip_times_;
  std::vector<int> roots_found_;
  std::string failure_message_;
};

}  // namespace whipple
