#include "whipple/linear/appendix_a.hpp"

#include <cmath>
#include <string>

#include "whipple/common/number_text.hpp"
#include "whipple/core/parameter_error.hpp"

namespace whipple {
namespace {

// (A 18) S = Iyy / r for one wheel. A zero-radius wheel (the two-mass skate: rR = rF = 0,
// IRyy = IFyy = 0) carries no spin angular momentum, so its S is 0 deliberately rather than
// 0/0. A zero radius with Iyy != 0 would have infinite spin momentum: refused.
double gyrostatic_coefficient(double Iyy, double r, const char* r_name, const char* Iyy_name) {
  if (r != 0.0) return Iyy / r;
  if (Iyy == 0.0) return 0.0;
  throw ParameterError("linear model (A 18)", std::string(r_name) + ", " + Iyy_name,
                       ParameterRule::zero_radius_spin,
                       std::string(Iyy_name) + " = " + format_short(Iyy));
}

}  // namespace

AppendixA appendix_a(const BicycleParameters& p) {
  const double sl = std::sin(p.lambda);
  const double cl = std::cos(p.lambda);
  AppendixA a;
  a.mT = p.mR + p.mB + p.mH + p.mF;                                           // (A 1)
  a.xT = (p.xB * p.mB + p.xH * p.mH + p.w * p.mF) / a.mT;                     // (A 2)
  a.zT = (-p.rR * p.mR + p.zB * p.mB + p.zH * p.mH - p.rF * p.mF) / a.mT;     // (A 3)
  a.ITxx = p.IRxx + p.IBxx + p.IHxx + p.IFxx + p.mR * p.rR * p.rR + p.mB * p.zB * p.zB +
           p.mH * p.zH * p.zH + p.mF * p.rF * p.rF;                           // (A 4)
  a.ITxz = p.IBxz + p.IHxz - p.mB * p.xB * p.zB - p.mH * p.xH * p.zH +
           p.mF * p.w * p.rF;                                                 // (A 5)
  a.IRzz = p.IRxx;                                                            // (A 6)
  a.IFzz = p.IFxx;                                                            // (A 6)
  a.ITzz = a.IRzz + p.IBzz + p.IHzz + a.IFzz + p.mB * p.xB * p.xB + p.mH * p.xH * p.xH +
           p.mF * p.w * p.w;                                                  // (A 7)
  a.mA = p.mH + p.mF;                                                         // (A 8)
  if (a.mA > 0.0) {
    a.xA = (p.xH * p.mH + p.w * p.mF) / a.mA;                                 // (A 9)
    a.zA = (p.zH * p.mH - p.rF * p.mF) / a.mA;                                // (A 9)
  } else {
    // A massless front assembly has no mass centre; every term below that uses (xA, zA) is
    // multiplied by mA, mH or mF = 0, so any point gives the same matrices. Use the front
    // wheel centre (w, -rF) to keep the quantities finite.
    a.xA = p.w;
    a.zA = -p.rF;
  }
  a.IAxx = p.IHxx + p.IFxx + p.mH * (p.zH - a.zA) * (p.zH - a.zA) +
           p.mF * (p.rF + a.zA) * (p.rF + a.zA);                              // (A 10)
  a.IAxz = p.IHxz - p.mH * (p.xH - a.xA) * (p.zH - a.zA) +
           p.mF * (p.w - a.xA) * (p.rF + a.zA);                               // (A 11)
  a.IAzz = p.IHzz + a.IFzz + p.mH * (p.xH - a.xA) * (p.xH - a.xA) +
           p.mF * (p.w - a.xA) * (p.w - a.xA);                                // (A 12)
  a.uA = (a.xA - p.w - p.c) * cl - a.zA * sl;                                 // (A 13)
  a.IAll = a.mA * a.uA * a.uA + a.IAxx * sl * sl + 2.0 * a.IAxz * sl * cl +
           a.IAzz * cl * cl;                                                  // (A 14)
  a.IAlx = -a.mA * a.uA * a.zA + a.IAxx * sl + a.IAxz * cl;                   // (A 15)
  a.IAlz = a.mA * a.uA * a.xA + a.IAxz * sl + a.IAzz * cl;                    // (A 16)
  a.mu = (p.c / p.w) * cl;                                                    // (A 17)
  a.SR = gyrostatic_coefficient(p.IRyy, p.rR, "rR", "IRyy");                  // (A 18)
  a.SF = gyrostatic_coefficient(p.IFyy, p.rF, "rF", "IFyy");                  // (A 18)
  a.ST = a.SR + a.SF;                                                         // (A 18)
  a.SA = a.mA * a.uA + a.mu * a.mT * a.xT;                                    // (A 19)

  // (A 20): M_phidelta uses I_Txz; the I_Txx printed there is a slip of the text
  // (see the README of the paper's text); the values (6.1) follow from I_Txz.
  const double M_pp = a.ITxx;                                                 // (A 20)
  const double M_pd = a.IAlx + a.mu * a.ITxz;                                 // (A 20)
  const double M_dd = a.IAll + 2.0 * a.mu * a.IAlz + a.mu * a.mu * a.ITzz;    // (A 20)
  a.M << M_pp, M_pd,
         M_pd, M_dd;                                                          // (A 21)

  const double K0_pp = a.mT * a.zT;                                           // (A 22)
  const double K0_pd = -a.SA;                                                 // (A 22)
  const double K0_dd = -a.SA * sl;                                            // (A 22)
  a.K0 << K0_pp, K0_pd,
          K0_pd, K0_dd;                                                       // (A 23)

  const double K2_pd = ((a.ST - a.mT * a.zT) / p.w) * cl;                     // (A 24)
  const double K2_dd = ((a.SA + a.SF * sl) / p.w) * cl;                       // (A 24)
  a.K2 << 0.0, K2_pd,
          0.0, K2_dd;                                                         // (A 25)

  const double C1_pd = a.mu * a.ST + a.SF * cl + (a.ITxz / p.w) * cl -
                       a.mu * a.mT * a.zT;                                    // (A 26)
  const double C1_dp = -(a.mu * a.ST + a.SF * cl);                            // (A 26)
  const double C1_dd = (a.IAlz / p.w) * cl + a.mu * (a.SA + (a.ITzz / p.w) * cl);  // (A 26)
  a.C1 << 0.0, C1_pd,
          C1_dp, C1_dd;                                                       // (A 27)
  return a;
}

}  // namespace whipple
