#include "nonlinear/erk_integrator.hpp"

#include <algorithm>
#include <cstdlib>
#include <utility>

#include "whipple/common/check.hpp"

namespace whipple {

std::string arkode_flag_name(int flag) {
  // ERKStepGetReturnFlagName returns a malloc'ed string that the caller frees.
  std::unique_ptr<char, decltype(&std::free)> name(ERKStepGetReturnFlagName(flag), &std::free);
  return name ? std::string(name.get()) : std::to_string(flag);
}

namespace {
void check_arkode(int flag, const char* call) { check_sundials(flag, call, &arkode_flag_name); }
}  // namespace

ErkIntegrator::ErkIntegrator(RhsFunction rhs, double t0, const std::vector<double>& y0,
                             const ErkSettings& settings)
    : rhs_(std::move(rhs)),
      t_(t0),
      y_(static_cast<sunindextype>(y0.size()), context_),
      atol_(y_.size(), context_),
      interpolated_(y_.size(), context_) {
  WHIPPLE_THROW_UNLESS(settings.atol.size() == y0.size(),
                       "ErkIntegrator: y0 (" + std::to_string(y0.size()) + " entries) and atol (" +
                           std::to_string(settings.atol.size()) + ") must have the same size");
  std::copy(y0.begin(), y0.end(), y_.data());
  std::copy(settings.atol.begin(), settings.atol.end(), atol_.data());
  erk_.reset(ERKStepCreate(&ErkIntegrator::rhs_callback, t0, y_.get(), context_.get()));
  if (!erk_) throw SundialsError("ERKStepCreate returned NULL");
  void* mem = erk_.get();
  check_arkode(ERKStepSetErrHandlerFn(mem, &ErkIntegrator::error_callback, this), "ERKStepSetErrHandlerFn");
  check_arkode(ERKStepSetUserData(mem, this), "ERKStepSetUserData");
  check_arkode(ERKStepSVtolerances(mem, settings.rtol, atol_.get()), "ERKStepSVtolerances");
  check_arkode(ERKStepSetTableNum(mem, static_cast<ARKODE_ERKTableID>(settings.table)), "ERKStepSetTableNum");
  check_arkode(ERKStepSetInterpolantDegree(mem, settings.interpolant_degree), "ERKStepSetInterpolantDegree");
  // ARKODE's default of 7 error-test failures per step is too few where a large step from
  // loose tolerances meets a sharp change of the motion: measured on a random start at rtol
  // 1e-6, 7 failures end the run and 20 let it shrink the step and go on (112 steps).
  check_arkode(ERKStepSetMaxErrTestFails(mem, 20), "ERKStepSetMaxErrTestFails");
}

void ErkIntegrator::set_roots(int count, RootFunction roots) {
  roots_ = std::move(roots);
  root_count_ = count;
  check_arkode(ERKStepRootInit(erk_.get(), count, &ErkIntegrator::root_callback), "ERKStepRootInit");
  // A root function that starts at zero (e.g. a normal force that is 0) is not an event.
  check_arkode(ERKStepSetNoInactiveRootWarn(erk_.get()), "ERKStepSetNoInactiveRootWarn");
}

void ErkIntegrator::set_stop_time(double t_stop) {
  check_arkode(ERKStepSetStopTime(erk_.get(), t_stop), "ERKStepSetStopTime");
}

AdvanceOutcome ErkIntegrator::step() {
  sunrealtype t_reached = t_;
  // In ARK_ONE_STEP mode the requested time only gives the direction of integration.
  const int flag = ERKStepEvolve(erk_.get(), t_ + 1.0, y_.get(), &t_reached, ARK_ONE_STEP);
  t_ = t_reached;
  return advance_outcome(flag, ARK_ROOT_RETURN, t_, "the right-hand side or root function", callback_error_,
                         &arkode_flag_name, last_arkode_message_, failure_message_);
}

void ErkIntegrator::interpolate(double t, double* y) {
  check_arkode(ERKStepGetDky(erk_.get(), t, 0, interpolated_.get()), "ERKStepGetDky");
  std::copy(interpolated_.data(), interpolated_.data() + interpolated_.size(), y);
}

void ErkIntegrator::reset(const double* y) {
  std::copy(y, y + y_.size(), y_.data());
  check_arkode(ERKStepReset(erk_.get(), t_, y_.get()), "ERKStepReset");
}

std::vector<int> ErkIntegrator::roots_found() const {
  std::vector<int> found(static_cast<std::size_t>(root_count_), 0);
  if (root_count_ > 0) check_arkode(ERKStepGetRootInfo(erk_.get(), found.data()), "ERKStepGetRootInfo");
  return found;
}

long ErkIntegrator::steps() const {
  long count = 0;
  check_arkode(ERKStepGetNumSteps(erk_.get(), &count), "ERKStepGetNumSteps");
  return count;
}

int ErkIntegrator::rhs_callback(sunrealtype t, N_Vector y, N_Vector y_dot, void* self) {
  auto& integrator = *static_cast<ErkIntegrator*>(self);
  return guarded_callback(integrator.callback_error_, [&] {
    integrator.rhs_(t, N_VGetArrayPointer(y), N_VGetArrayPointer(y_dot));
  });
}

int ErkIntegrator::root_callback(sunrealtype t, N_Vector y, sunrealtype* g, void* self) {
  auto& integrator = *static_cast<ErkIntegrator*>(self);
  return guarded_callback(integrator.callback_error_, [&] { integrator.roots_(t, N_VGetArrayPointer(y), g); });
}

void ErkIntegrator::error_callback(int code, const char* module, const char* function,
                                   char* message, void* self) {
  // Keeps ARKODE's message for the caller instead of printing it (warnings, code > 0, too).
  auto& integrator = *static_cast<ErkIntegrator*>(self);
  (void)code;
  try {
    integrator.last_arkode_message_ = std::string(function) + " (" + module + "): " + message;
  } catch (...) {  // bad_alloc: keep the previous message rather than cross into C
  }
}

}  // namespace whipple
