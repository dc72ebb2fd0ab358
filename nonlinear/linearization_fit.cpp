#include "whipple/nonlinear/linearization_fit.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <ceres/ceres.h>
#include <Eigen/LU>
#include <Eigen/QR>

#include "whipple/common/error.hpp"
#include "whipple/nonlinear/model.hpp"

namespace whipple {
namespace {

/// The second gravity of the fit: any value other than the bicycle's separates K0 from K2;
/// one of the order of the Earth's keeps g K0 and v^2 K2 of comparable size.
constexpr double kGravityOffset = 9.81;  // [N/kg]

using Matrix2Map = Eigen::Map<const Eigen::Matrix<double, 2, 2>>;

/// The twelve residuals of one sample: M - M, C - v C1, K - g K0 - v^2 K2 (column-major).
struct SampleResidual {
  const CanonicalSample* sample;

  template <class T>
  bool operator()(const T* M, const T* C1, const T* K0, const T* K2, T* residual) const {
    const double v = sample->v, g = sample->g;
    for (int k = 0; k < 4; ++k) {
      residual[k] = T(sample->form.M.data()[k]) - M[k];
      residual[4 + k] = T(sample->form.C.data()[k]) - v * C1[k];
      residual[8 + k] = T(sample->form.K.data()[k]) - g * K0[k] - (v * v) * K2[k];
    }
    return true;
  }
};

void require_separable(std::span<const CanonicalSample> samples) {
  const bool moving = std::any_of(samples.begin(), samples.end(), [](const CanonicalSample& s) { return s.v != 0.0; });
  Eigen::MatrixX2d points(static_cast<Eigen::Index>(samples.size()), 2);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    points.row(static_cast<Eigen::Index>(i)) << samples[i].g, samples[i].v * samples[i].v;
  }
  if (!moving || Eigen::ColPivHouseholderQR<Eigen::MatrixX2d>(points).rank() < 2) {
    throw InputError(
        "fit_linear_model: samples (v, g): the fit of (5.3) needs a nonzero speed (for C1) "
        "and two (g, v^2) not proportional (to separate K0 from K2)");
  }
}

}  // namespace

CanonicalForm canonical_form(const LateralStateSpace& state_space) {
  CanonicalForm form;
  form.M = state_space.B.bottomRows<2>().inverse();
  form.K = -form.M * state_space.A.bottomLeftCorner<2, 2>();
  form.C = -form.M * state_space.A.bottomRightCorner<2, 2>();
  return form;
}

FittedLinearModel fit_linear_model(std::span<const CanonicalSample> samples) {
  require_separable(samples);
  FittedLinearModel fit;
  fit.M.setZero();
  fit.C1.setZero();
  fit.K0.setZero();
  fit.K2.setZero();
  ceres::Problem problem;
  for (const CanonicalSample& sample : samples) {
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<SampleResidual, 12, 4, 4, 4, 4>(new SampleResidual{&sample}), nullptr,
        fit.M.data(), fit.C1.data(), fit.K0.data(), fit.K2.data());
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.logging_type = ceres::SILENT;
  // The problem is linear: Levenberg-Marquardt reaches the least-squares solution in a few
  // steps; the tolerances are below round-off so that it stops only when no step improves.
  options.function_tolerance = 1e-30;
  options.gradient_tolerance = 1e-30;
  options.parameter_tolerance = 1e-30;
  options.max_num_iterations = 50;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  // IsSolutionUsable: Ceres ended with CONVERGENCE or NO_CONVERGENCE (the iteration limit)
  // and the parameters hold its best point; FAILURE (e.g. a NaN residual) leaves them
  // meaningless (ceres::Solver::Summary, Ceres 2.1).
  if (!summary.IsSolutionUsable())
    throw ComputationError("fit_linear_model: the least-squares fit of (5.3) failed: " + summary.BriefReport());

  double residual_squared = 0.0, data_squared = 0.0;
  for (const CanonicalSample& sample : samples) {
    double r[12];
    SampleResidual{&sample}(fit.M.data(), fit.C1.data(), fit.K0.data(), fit.K2.data(), r);
    for (const double x : r) residual_squared += x * x;
    data_squared += sample.form.M.squaredNorm() + sample.form.C.squaredNorm() + sample.form.K.squaredNorm();
  }
  fit.relative_residual = std::sqrt(residual_squared / data_squared);
  return fit;
}

NumericalLinearization numerical_linearization(const BicycleParameters& p, std::span<const double> speeds,
                                               DifferentiationMethod method) {
  BicycleParameters p_second = p;
  p_second.g = p.g + kGravityOffset;
  const WhippleModel model(p), model_second(p_second);

  NumericalLinearization result;
  result.speeds.assign(speeds.begin(), speeds.end());
  std::vector<CanonicalSample> samples;
  for (const double v : speeds) {
    // The full Jacobian gives A and B and the coupling; the second gravity needs A, B only.
    const AccelerationJacobian J = acceleration_jacobian(model, upright_straight_running(model, v), method);
    result.state_spaces.push_back(lateral_state_space(J));
    result.max_coupling_to_ignorable = std::max(result.max_coupling_to_ignorable, max_coupling_to_ignorable(J, model));
    samples.push_back({v, p.g, canonical_form(result.state_spaces.back())});
    const LateralStateSpace second = linearize(model_second, upright_straight_running(model_second, v), method);
    samples.push_back({v, p_second.g, canonical_form(second)});
  }
  result.fit = fit_linear_model(samples);
  return result;
}

}  // namespace whipple
