#include "whipple/integrators/ida_integrator.hpp"

#include <algorithm>
#include <utility>

#include "ida_handles.hpp"
#include "ida_lu_solver.hpp"
#include "whipple/common/check.hpp"
#include "whipple/common/number_text.hpp"

namespace whipple {

struct IdaIntegrator::Sundials {
  explicit Sundials(sunindextype n)
      : y(n, context),
        yp(n, context),
        y_scratch(n, context),
        id(n, context),
        atol(n, context),
        matrix(y, context),
        linear_solver(n, context),
        ida(context) {}

  static int residual(sunrealtype t, N_Vector y, N_Vector yp, N_Vector r, void* self);
  static int jacobian(sunrealtype t, sunrealtype cj, N_Vector y, N_Vector yp, N_Vector r, SUNMatrix J, void* self,
                      N_Vector, N_Vector, N_Vector);
  static int root(sunrealtype t, N_Vector y, N_Vector yp, sunrealtype* g, void* self);
  static void error(int code, const char* module, const char* function, char* message, void* self);

  // Declaration order matters: the context first, so that it is destroyed last.
  SunContext context;
  SerialVector y, yp, y_scratch, id, atol;  // y_scratch: interpolate()'s IDAGetDky
  DenseMatrix matrix;
  LuLinearSolver linear_solver;  // destroyed before the matrix it factors
  IdaMemory ida;
};

IdaIntegrator::IdaIntegrator(ResidualFunction residual, double t0, const std::vector<double>& y0,
                             const std::vector<double>& yp0, const IdaSettings& settings)
    : residual_(std::move(residual)),
      t_(t0),
      sundials_(std::make_unique<Sundials>(static_cast<sunindextype>(y0.size()))),
      y_(sundials_->y.data()),
      yp_(sundials_->yp.data()) {
  Sundials& s = *sundials_;
  const auto n = y0.size();
  // The copies below write n entries into each vector.
  WHIPPLE_THROW_UNLESS(yp0.size() == n && settings.atol.size() == n,
                       "IdaIntegrator: y0 (" + std::to_string(n) + " entries), yp0 (" + std::to_string(yp0.size()) +
                           ") and atol (" + std::to_string(settings.atol.size()) + ") must have the same size");
  std::copy(y0.begin(), y0.end(), y_);
  std::copy(yp0.begin(), yp0.end(), yp_);
  std::copy(settings.atol.begin(), settings.atol.end(), s.atol.data());

  void* mem = s.ida.get();
  check_sundials(IDASetErrHandlerFn(mem, &Sundials::error, this), "IDASetErrHandlerFn");
  check_sundials(IDAInit(mem, &Sundials::residual, t0, s.y.get(), s.yp.get()), "IDAInit");
  check_sundials(IDASetUserData(mem, this), "IDASetUserData");
  check_sundials(IDASVtolerances(mem, settings.rtol, s.atol.get()), "IDASVtolerances");
  check_sundials(IDASetLinearSolver(mem, s.linear_solver.get(), s.matrix.get()), "IDASetLinearSolver");
  check_sundials(IDASetNonlinConvCoef(mem, settings.newton_convergence_coefficient), "IDASetNonlinConvCoef");
}

IdaIntegrator::~IdaIntegrator() = default;

void IdaIntegrator::set_algebraic(const std::vector<bool>& algebraic) {
  WHIPPLE_THROW_UNLESS(algebraic.size() == static_cast<std::size_t>(sundials_->id.size()),
                       "IdaIntegrator::set_algebraic: " + std::to_string(algebraic.size()) + " flags for " +
                           std::to_string(sundials_->id.size()) + " components: one flag per component");
  for (std::size_t i = 0; i < algebraic.size(); ++i) sundials_->id.data()[i] = algebraic[i] ? 0.0 : 1.0;
  check_sundials(IDASetId(sundials_->ida.get(), sundials_->id.get()), "IDASetId");
  check_sundials(IDASetSuppressAlg(sundials_->ida.get(), SUNTRUE), "IDASetSuppressAlg");
}

void IdaIntegrator::set_jacobian(JacobianFunction jacobian) {
  jacobian_ = std::move(jacobian);
  check_sundials(IDASetJacFn(sundials_->ida.get(), &Sundials::jacobian), "IDASetJacFn");
}

void IdaIntegrator::set_roots(int count, RootFunction roots) {
  roots_ = std::move(roots);
  root_count_ = count;
  check_sundials(IDARootInit(sundials_->ida.get(), count, &Sundials::root), "IDARootInit");
  // A root function that starts at zero (e.g. a normal force that is 0) is not an event.
  check_sundials(IDASetNoInactiveRootWarn(sundials_->ida.get()), "IDASetNoInactiveRootWarn");
}

void IdaIntegrator::set_stop_time(double t_stop) {
  check_sundials(IDASetStopTime(sundials_->ida.get(), t_stop), "IDASetStopTime");
}

AdvanceOutcome IdaIntegrator::step(double t_toward) {
  sunrealtype t_reached = t_;
  const int flag =
      IDASolve(sundials_->ida.get(), t_toward, &t_reached, sundials_->y.get(), sundials_->yp.get(), IDA_ONE_STEP);
  t_ = t_reached;
  failure_flag_ = flag < 0 ? flag : 0;
  // A callback's exception first (its slot cleared for the next call), then a root, then a
  // failing flag with its name and IDA's last message.
  if (callback_error_.error) {
    failure_message_ =
        "the residual or root function threw at t = " + format_exact(t_) + ": " + exception_text(callback_error_.error);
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
  check_sundials(IDAGetDky(sundials_->ida.get(), t, 0, sundials_->y_scratch.get()), "IDAGetDky");
  const SerialVector& scratch = sundials_->y_scratch;
  std::copy(scratch.data(), scratch.data() + scratch.size(), y);
}

double IdaIntegrator::step_time() const {
  sunrealtype t = t_;
  check_sundials(IDAGetCurrentTime(sundials_->ida.get(), &t), "IDAGetCurrentTime");
  return t;
}

void IdaIntegrator::restart(double t, const double* y, const double* yp) {
  steps_before_restart_ = steps();
  t_ = t;
  const auto n = sundials_->y.size();
  std::copy(y, y + n, y_);
  std::copy(yp, yp + n, yp_);
  check_sundials(IDAReInit(sundials_->ida.get(), t, sundials_->y.get(), sundials_->yp.get()), "IDAReInit");
}

std::vector<int> IdaIntegrator::roots_found() const {
  std::vector<int> found(static_cast<std::size_t>(root_count_), 0);
  if (root_count_ > 0) check_sundials(IDAGetRootInfo(sundials_->ida.get(), found.data()), "IDAGetRootInfo");
  return found;
}

bool IdaIntegrator::failed_to_converge() const {
  return failure_flag_ == IDA_CONV_FAIL || failure_flag_ == IDA_ERR_FAIL;
}

long IdaIntegrator::steps() const {
  long count = 0;
  check_sundials(IDAGetNumSteps(sundials_->ida.get(), &count), "IDAGetNumSteps");
  return steps_before_restart_ + count;
}

int IdaIntegrator::Sundials::residual(sunrealtype t, N_Vector y, N_Vector yp, N_Vector r, void* self) {
  auto& integrator = *static_cast<IdaIntegrator*>(self);
  return guarded_callback(integrator.callback_error_, [&] {
    integrator.residual_(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), N_VGetArrayPointer(r));
  });
}

int IdaIntegrator::Sundials::jacobian(sunrealtype t, sunrealtype cj, N_Vector y, N_Vector yp, N_Vector, SUNMatrix J,
                                      void* self, N_Vector, N_Vector, N_Vector) {
  auto& integrator = *static_cast<IdaIntegrator*>(self);
  return guarded_callback(integrator.callback_error_, [&] {
    // Dense SUNMatrix storage is column-major with leading dimension = rows (= n here).
    integrator.jacobian_(t, cj, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), SUNDenseMatrix_Data(J));
  });
}

int IdaIntegrator::Sundials::root(sunrealtype t, N_Vector y, N_Vector yp, sunrealtype* g, void* self) {
  auto& integrator = *static_cast<IdaIntegrator*>(self);
  return guarded_callback(integrator.callback_error_,
                          [&] { integrator.roots_(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), g); });
}

void IdaIntegrator::Sundials::error(int code, const char* module, const char* function, char* message, void* self) {
  // Keeps IDA's message for the caller instead of printing it (warnings, code > 0, too).
  auto& integrator = *static_cast<IdaIntegrator*>(self);
  (void)code;
  try {
    integrator.last_ida_message_ = std::string(function) + " (" + module + "): " + message;
  } catch (...) {  // bad_alloc: keep the previous message rather than cross into C
  }
}

}  // namespace whipple
