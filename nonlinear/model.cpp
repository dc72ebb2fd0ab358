#include "whipple/nonlinear/model.hpp"

#include <cmath>
#include <initializer_list>
#include <string>
#include <string_view>

#include "whipple/common/concat.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/core/parameter_fields.hpp"
#include "whipple/nonlinear/model_errors.hpp"

namespace whipple {
namespace {

[[noreturn]] void reject(std::string_view field, double value, std::string_view rule) {
  throw NonlinearModelError(concat({"the nonlinear model needs ", rule, ": ", field, " = ", format_exact(value)}));
}

void check_parameters(const BicycleParameters& p) {
  for (const ParameterField& field : kParameterFields) {
    if (!std::isfinite(p.*field.member)) reject(field.name, p.*field.member, "finite parameters");
  }
  // Knife-edge wheels: the contact point is the rim point lowest in the ground normal, which
  // a wheel of zero radius does not define (section 3(a)).
  if (!(p.rR > 0.0)) reject("rR", p.rR, "wheels of positive radius");
  if (!(p.rF > 0.0)) reject("rF", p.rF, "wheels of positive radius");
  using P = BicycleParameters;
  for (double P::*member : {&P::mR, &P::mB, &P::mH, &P::mF, &P::IRxx, &P::IRyy, &P::IFxx, &P::IFyy, &P::IBxx, &P::IByy,
                            &P::IBzz, &P::IHxx, &P::IHyy, &P::IHzz}) {
    if (p.*member < 0.0) reject(field_of(member).name, p.*member, "non-negative masses and inertias");
  }
  const double mT = p.mR + p.mB + p.mH + p.mF;
  if (!(mT > 0.0)) reject("mR + mB + mH + mF", mT, "a positive total mass");
}

// Inertia tensor with the xz coupling of (3.1); lateral symmetry makes xy = yz = 0.
Eigen::Matrix3d frame_inertia(double Ixx, double Iyy, double Izz, double Ixz) {
  Eigen::Matrix3d I;
  I << Ixx, 0.0, Ixz, 0.0, Iyy, 0.0, Ixz, 0.0, Izz;
  return I;
}

}  // namespace

WhippleModel::WhippleModel(const BicycleParameters& p) : parameters_(p) {
  check_parameters(p);
  ModelGeometry& G = geometry_;
  G.rR = p.rR;
  G.rF = p.rF;
  G.g = p.g;
  G.mT = p.mR + p.mB + p.mH + p.mF;  // (A 1)
  // Wheels: axisymmetric, diag(Ixx, Iyy, Ixx) about the hub (section 3(a), Table 1).
  G.R = {p.mR, frame_inertia(p.IRxx, p.IRyy, p.IRxx, 0.0)};
  G.B = {p.mB, frame_inertia(p.IBxx, p.IByy, p.IBzz, p.IBxz)};
  G.H = {p.mH, frame_inertia(p.IHxx, p.IHyy, p.IHzz, p.IHxz)};
  G.F = {p.mF, frame_inertia(p.IFxx, p.IFyy, p.IFxx, 0.0)};
  // Reference configuration (Figure 1): P at the origin, rear hub (0, 0, -rR), front hub
  // (w, 0, -rF), steer axis through the ground point (w + c, 0, 0) with tilt lambda.
  G.p_RoBo_B = {p.xB, 0.0, p.zB + p.rR};
  G.p_RoS_B = {p.w + p.c, 0.0, p.rR};
  G.p_SHo_H = {p.xH - p.w - p.c, 0.0, p.zH};
  G.p_SFo_H = {-p.c, 0.0, -p.rF};
  G.e_B = {std::sin(p.lambda), 0.0, std::cos(p.lambda)};
  G.e_eT_B = G.e_B * G.e_B.transpose();
  G.e_cross_B << 0.0, -G.e_B.z(), G.e_B.y(), G.e_B.z(), 0.0, -G.e_B.x(), -G.e_B.y(), G.e_B.x(), 0.0;
}

}  // namespace whipple
