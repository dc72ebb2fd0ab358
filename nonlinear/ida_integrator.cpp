#include "nonlinear/ida_integrator.hpp"

#include <algorithm>
#include <utility>

#include "whipple/common/check.hpp"
#include "whipple/common/number_text.hpp"

namespace whipple {

IdaIntegrator::IdaIntegrator(ResidualFunction residual, double t0, const std::vector<double>& y0,
                             const std::vector<double>& yp0, const IdaSettings& settings)
    : residual_(std::move(residual)),
      t_(t0),
      y_(static_cast<sunindextype>(y0.size()), context_),
      yp_(y_.size(), context_),
      y_scratch_(y_.size(), context_),
      id_(y_.size(), context_),
      atol_(y_.size(), context_),
      matrix_(y_, context_),
      linear_solver_(y_.size(), context_),
      ida_(context_) {
  const auto n = static_cast<std::size_t>(y_.size());
  // The copies below write n entries into each vector.
  WHIPPLE_THROW_UNLESS(yp0.size() == n && settings.atol.size() == n,
                       "IdaIntegrator: y0 (" + std::to_string(n) + " entries), yp0 (" +
                           std::to_string(yp0.size()) + ") and atol (" +
                           std::to_string(settings.atol.size()) + ") must have the same size");
  std::copy(y0.begin(), y0.end(), y_.data());
  std::copy(yp0.begin(), yp0.end(), yp_.data());
  std::copy(settings.atol.begin(), settings.atol.end(), atol_.data());

  void* mem = ida_.get();
  check_sundials(IDASetErrHandlerFn(mem, &IdaIntegrator::error_callback, this), "IDASetErrHandlerFn");
  check_sundials(IDAInit(mem, &IdaIntegrator::residual_callback, t0, y_.get(), yp_.get()), "IDAInit");
  check_sundials(IDASetUserData(mem, this), "IDASetUserData");
  check_sundials(IDASVtolerances(mem, settings.rtol, atol_.get()), "IDASVtolerances");
  check_sundials(IDASetLinearSolver(mem, linear_solver_.get(), matrix_.get()), "IDASetLinearSolver");
  check_sundials(IDASetNonlinConvCoef(mem, settings.newton_convergence_coefficient),
                 "IDASetNonlinConvCoef");
}

void IdaIntegrator::set_algebraic(const std::vector<bool>& algebraic) {
  WHIPPLE_THROW_UNLESS(algebraic.size() == static_cast<std::size_t>(id_.size()),
                       "IdaIntegrator::set_algebraic: " + std::to_string(algebraic.size()) +
                           " flags for " + std::to_string(id_.size()) +
                           " components: one flag per component");
  for (std::size_t i = 0; i < algebraic.size(); ++i) id_.data()[i] = algebraic[i] ? 0.0 : 1.0;
  check_sundials(IDASetId(ida_.get(), id_.get()), "IDASetId");
  check_sundials(IDASetSuppressAlg(ida_.get(), SUNTRUE), "IDASetSuppressAlg");
}

void IdaIntegrator::set_jacobian(JacobianFunction jacobian) {
  jacobian_ = std::move(jacobian);
  check_sundials(IDASetJacFn(ida_.get(), &IdaIntegrator::jacobian_callback), "IDASetJacFn");
}

void IdaIntegrator::set_roots(int count, RootFunction roots) {
  roots_ = std::move(roots);
  root_count_ = count;
  check_sundials(IDARootInit(ida_.get(), count, &IdaIntegrator::root_callback), "IDARootInit");
  // A root function that starts at zero (e.g. a normal force that is 0) is not an event.
  check_sundials(IDASetNoInactiveRootWarn(ida_.get()), "IDASetNoInactiveRootWarn");
}

void IdaIntegrator::set_stop_time(double t_stop) {
  check_sundials(IDASetStopTime(ida_.get(), t_stop), "IDASetStopTime");
}

AdvanceOutcome IdaIntegrator::step(double t_toward) {
  sunrealtype t_reached = t_;
  const int flag = IDASolve(ida_.get(), t_toward, &t_reached, y_.get(), yp_.get(), IDA_ONE_STEP);
  t_ = t_reached;
  failure_flag_ = flag < 0 ? flag : 0;
  // A callback's exception first (its slot cleared for the next call), then a root, then a
  // failing flag with its name and IDA's last message.
  if (callback_error_.error) {
    failure_message_ = "the residual or root function threw at t = " + format_exact(t_) + ": " +
                       exception_text(callback_error_.error);
    callback_error_.error = nullptr;
    failure_flag_ = 0;
    return AdvanceOutcome::failed;
  }
  if (flag == IDA_ROOT_RETURN) return AdvanceOutcome::root;
  if (flag < 0) {
    failure_message_ = ida_flag_name(flag) + ": " + last_ida_message_;
    return AdvanceOutcome::failed;
  }
  return AdvanceOutcome::reached;  // a step, or the stop time
}

void IdaIntegrator::interpolate(double t, double* y) const {
  check_sundials(IDAGetDky(ida_.get(), t, 0, y_scratch_.get()), "IDAGetDky");
  std::copy(y_scratch_.data(), y_scratch_.data() + y_scratch_.size(), y);
}

double IdaIntegrator::step_time() const {
  sunrealtype t = t_;
  check_sundials(IDAGetCurrentTime(ida_.get(), &t), "IDAGetCurrentTime");
  return t;
}

void IdaIntegrator::restart(double t, const double* y, const double* yp) {
  steps_before_restart_ = steps();
  t_ = t;
  std::copy(y, y + y_.size(), y_.data());
  std::copy(yp, yp + yp_.size(), yp_.data());
  check_sundials(IDAReInit(ida_.get(), t, y_.get(), yp_.get()), "IDAReInit");
}

std::vector<int> IdaIntegrator::roots_found() const {
  std::vector<int> found(static_cast<std::size_t>(root_count_), 0);
  if (root_count_ > 0) check_sundials(IDAGetRootInfo(ida_.get(), found.data()), "IDAGetRootInfo");
  return found;
}

long IdaIntegrator::steps() const {
  long count = 0;
  check_sundials(IDAGetNumSteps(ida_.get(), &count), "IDAGetNumSteps");
  return steps_before_restart_ + count;
}

int IdaIntegrator::residual_callback(sunrealtype t, N_Vector y, N_Vector yp, N_Vector r, void* self) {
  auto& integrator = *static_cast<IdaIntegrator*>(self);
  return guarded_callback(integrator.callback_error_, [&] {
    integrator.residual_(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), N_VGetArrayPointer(r));
  });
}

int IdaIntegrator::jacobian_callback(sunrealtype t, sunrealtype cj, N_Vector y, N_Vector yp, N_Vector,
                                     SUNMatrix J, void* self, N_Vector, N_Vector, N_Vector) {
  auto& integrator = *static_cast<IdaIntegrator*>(self);
  return guarded_callback(integrator.callback_error_, [&] {
    // Dense SUNMatrix storage is column-major with leading dimension = rows (= n here).
    integrator.jacobian_(t, cj, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), SUNDenseMatrix_Data(J));
  });
}

int IdaIntegrator::root_callback(sunrealtype t, N_Vector y, N_Vector yp, sunrealtype* g, void* self) {
  auto& integrator = *static_cast<IdaIntegrator*>(self);
  return guarded_callback(integrator.callback_error_, [&] {
    integrator.roots_(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), g);
  });
}

void IdaIntegrator::error_callback(int code, const char* module, const char* function,
                                   char* message, void* self) {
  // Keeps IDA's message for the caller instead of printing it (warnings, code > 0, too).
  auto& integrator = *static_cast<IdaIntegrator*>(self);
  (void)code;
  try {
    integrator.last_ida_message_ = std::string(function) + " (" + module + "): " + message;
  } catch (...) {  // bad_alloc: keep the previous message rather than cross into C
  }
}

}  // namespace whipple
