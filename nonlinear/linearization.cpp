#include "whipple/nonlinear/linearization.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <ceres/jet.h>

namespace whipple {
namespace {

template <class T>
using VariableVector = Eigen::Matrix<T, kLinearizationVariableCount, 1>;

VariableVector<double> variables_of(const OperatingPoint& point) {
  VariableVector<double> z;
  z << point.coordinates, point.speeds, point.inputs.T_phi, point.inputs.T_delta;
  return z;
}

/// (phi'', delta'', theta_R'') at the variables z (T_thetaR held at the point's value).
template <class T>
Eigen::Matrix<T, 3, 1> accelerations(const WhippleModel& model, const VariableVector<T>& z, double T_thetaR) {
  const EomCoordinates<T> coordinates = z.template head<7>();
  const EomSpeeds<T> speeds = z.template segment<3>(kLinPhiDot);
  const GeneralizedInputs<T> tau{z[kLinTPhi], z[kLinTDelta], T(T_thetaR)};
  const EquationsOfMotion<T> eom = equations_of_motion(model, coordinates, speeds, tau);
  return {eom.u_dot[kPhi], eom.u_dot[kDelta], eom.u_dot[kThetaR]};
}

/// Forward mode: one evaluation with a Jet seeded in the N chosen variables.
template <int N>
Eigen::Matrix<double, 3, N> jacobian_ad(const WhippleModel& model, const OperatingPoint& point,
                                        const std::array<int, N>& variables) {
  using Jet = ceres::Jet<double, N>;
  const VariableVector<double> z0 = variables_of(point);
  VariableVector<Jet> z = z0.template cast<Jet>();
  for (int k = 0; k < N; ++k) z[variables[k]].v[k] = 1.0;
  const Eigen::Matrix<Jet, 3, 1> a = accelerations(model, z, point.inputs.T_thetaR);
  Eigen::Matrix<double, 3, N> J;
  for (int i = 0; i < 3; ++i) J.row(i) = a[i].v.transpose();
  return J;
}

/// The scale on which the accelerations vary with variable j: 1 rad for the angles
/// (trigonometric dependence), the wheel base for x_P and y_P, 1 rad/s or the rate itself for
/// the speeds, and m_T w^2 / s^2 for the torques (the torque that gives the bicycle's mass at
/// a wheel base's lever arm an angular acceleration of 1 rad/s^2).
double variable_scale(const WhippleModel& model, const VariableVector<double>& z, int j) {
  const BicycleParameters& p = model.parameters();
  switch (j) {
    case kLinXP:
    case kLinYP:
      return std::max(p.w, std::abs(z[j]));
    case kLinTPhi:
    case kLinTDelta:
      return std::max(model.geometry().mT * p.w * p.w, std::abs(z[j]));
    default:
      return std::max(1.0, std::abs(z[j]));
  }
}

/// Central differences D(h) = (F(z + h e_j) - F(z - h e_j)) / 2h, whose error is
/// c2 h^2 + c4 h^4 + ... (even powers only), with one Richardson step
/// (4 D(h/2) - D(h)) / 3, which cancels c2 h^2. What remains is the truncation c4 h^4 ~ (h/s)^4
/// and the round-off of F, eps |F| / h ~ eps (s/h): both are relative to the scale s on which
/// F varies, and their sum is smallest at h = eps^(1/5) s (about 7e-4 s), where each is about
/// eps^(4/5), 3e-13. (F is exactly quadratic in the speeds and linear in the torques, so
/// there the truncation error is zero and only the round-off term is left.)
template <int N>
Eigen::Matrix<double, 3, N> jacobian_fd(const WhippleModel& model, const OperatingPoint& point,
                                        const std::array<int, N>& variables) {
  static const double kRelativeStep = std::pow(std::numeric_limits<double>::epsilon(), 0.2);
  const VariableVector<double> z0 = variables_of(point);
  const double T_thetaR = point.inputs.T_thetaR;
  Eigen::Matrix<double, 3, N> J;
  for (int k = 0; k < N; ++k) {
    const int j = variables[k];
    const double h = kRelativeStep * variable_scale(model, z0, j);
    const auto central = [&](double step) {
      VariableVector<double> plus = z0, minus = z0;
      plus[j] += step;
      minus[j] -= step;
      // The step actually taken (z0 + step is rounded), so the quotient has no step error.
      return Eigen::Vector3d((accelerations(model, plus, T_thetaR) - accelerations(model, minus, T_thetaR)) /
                             (plus[j] - minus[j]));
    };
    J.col(k) = (4.0 * central(0.5 * h) - central(h)) / 3.0;
  }
  return J;
}

template <int N>
Eigen::Matrix<double, 3, N> jacobian(const WhippleModel& model, const OperatingPoint& point,
                                     const std::array<int, N>& variables, DifferentiationMethod method) {
  return method == DifferentiationMethod::automatic ? jacobian_ad<N>(model, point, variables)
                                                    : jacobian_fd<N>(model, point, variables);
}

constexpr std::array<int, 6> kLateralVariables = {kLinPhi, kLinDelta, kLinPhiDot, kLinDeltaDot, kLinTPhi, kLinTDelta};

/// A and B from the lateral accelerations' derivatives with respect to kLateralVariables.
LateralStateSpace state_space_from(const Eigen::Matrix<double, 2, 6>& lateral) {
  LateralStateSpace s;
  s.A << Eigen::Matrix2d::Zero(), Eigen::Matrix2d::Identity(), lateral.leftCols<4>();
  s.B << Eigen::Matrix2d::Zero(), lateral.rightCols<2>();
  return s;
}

}  // namespace

OperatingPoint upright_straight_running(const WhippleModel& model, double v) {
  OperatingPoint point;
  point.speeds[kEomThetaRDot] = -v / model.parameters().rR;
  return point;
}

AccelerationJacobian acceleration_jacobian(const WhippleModel& model, const OperatingPoint& point,
                                           DifferentiationMethod method) {
  std::array<int, kLinearizationVariableCount> all{};
  for (int j = 0; j < kLinearizationVariableCount; ++j) all[j] = j;
  return jacobian<kLinearizationVariableCount>(model, point, all, method);
}

LateralStateSpace linearize(const WhippleModel& model, const OperatingPoint& point, DifferentiationMethod method) {
  return state_space_from(jacobian<6>(model, point, kLateralVariables, method).topRows<2>());
}

Eigen::Matrix<double, 3, 6> steady_motion_jacobian(const WhippleModel& model, const OperatingPoint& point,
                                                   DifferentiationMethod method) {
  return jacobian<6>(model, point, kSteadyMotionVariables, method);
}

LateralStateSpace lateral_state_space(const AccelerationJacobian& jacobian) {
  Eigen::Matrix<double, 2, 6> lateral;
  for (int k = 0; k < 6; ++k) lateral.col(k) = jacobian.col(kLateralVariables[k]).topRows<2>();
  return state_space_from(lateral);
}

double max_coupling_to_ignorable(const AccelerationJacobian& jacobian, const WhippleModel& model) {
  const LateralStateSpace s = lateral_state_space(jacobian);
  const double A_scale = s.A.bottomRows<2>().cwiseAbs().maxCoeff();
  const double B_scale = s.B.bottomRows<2>().cwiseAbs().maxCoeff();
  const double w = model.parameters().w;
  const auto normalized = [&](int row, int column) {
    const double entry = std::abs(jacobian(row, column));
    if (column == kLinTPhi || column == kLinTDelta) return entry / B_scale;
    return (column == kLinXP || column == kLinYP ? entry * w : entry) / A_scale;
  };
  double coupling = 0.0;
  for (const int column : {kLinXP, kLinYP, kLinPsi, kLinThetaR, kLinThetaF, kLinThetaRDot}) {
    coupling = std::max({coupling, normalized(kLinPhiDDot, column), normalized(kLinDeltaDDot, column)});
  }
  for (int column = 0; column < kLinearizationVariableCount; ++column) {
    coupling = std::max(coupling, normalized(kLinThetaRDDot, column));
  }
  return coupling;
}

}  // namespace whipple
