#include "nonlinear_checks.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "linear_checks.hpp"
#include "oscillation.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/linear/eigen_analysis.hpp"
#include "whipple/linear/linear_model.hpp"

namespace whipple::validation {
namespace {

// The small-amplitude run: 30 s, its period read after 15 s. The capsize root at 4.6 m/s
// decays faster than the weave (Table 2: Re about -0.7 against -0.35 1/s), so by then its
// share of the lean rate, which shifts the zero crossings, is below 1e-3 of the weave's.
constexpr double kSmallDuration = 30.0;
constexpr double kSmallPeriodFrom = 15.0;
constexpr double kUprightDuration = 1.0;

// Limits, each from the simulator's accuracy (whipple/simulation/simulation_options.hpp):
// rtol 1e-10 keeps the section 8 energy within 1e-9 relative, as documented there;
constexpr double kEnergyLimit = 1e-9;
// the outputs solve theta_B from Phi = 0 and the dependent rates from G u = 0, so the
// residuals are round-off of quantities of order 1 m and 1 m/s; 1e-12 leaves a factor 1e4 for it;
constexpr double kConstraintLimit = 1e-12;
// the mirrored run takes its own steps, each run accurate to about 1e-9 (global error of a
// few rtol over 5 s): the two agree to 1e-8 in lean, steer [rad] and speed [m/s];
constexpr double kMirrorLimit = 1e-8;
// the normal forces come from the multipliers of a consistent state: a linear solve of
// condition about 1e3 at round-off 1e-16, 1e-11 relative with a factor 100 to spare;
constexpr double kForceDigits = 11.0;
// and no tangential force is needed to roll straight and upright [N].
constexpr double kTangentialForceLimit = 1e-8;

SimulationOptions options_from(const PaperSection8& paper, double phi_dot, double duration) {
  SimulationOptions options;  // the benchmark bicycle at the default tolerances
  options.initial = {.phi = paper.phi,
                     .delta = paper.delta,
                     .theta_R = paper.theta_R,
                     .phi_dot = phi_dot,
                     .delta_dot = paper.delta_dot,
                     .v = paper.v};
  options.duration = duration;
  return options;
}

/// 2 pi / Im of the weave root at speed v: the linearized period of the lean oscillation.
double linear_weave_period(double v) {
  const BicycleParameters bicycle = benchmark_bicycle().values;
  const EigenAnalysis analysis = eigen_analysis(linear_model(bicycle), v, bicycle.g);
  return 2.0 * std::numbers::pi / analysis.pairs[0].value.imag();  // slot 0: weave, Im > 0
}

Section section8_section(const PaperSection8& paper, const NonlinearRuns& runs) {
  const SimulationSummary& s = runs.section8.summary;
  const double linear_period = linear_weave_period(paper.v);
  const double final_v = paper.v + paper.speed_up;
  Section section{"Section 8: the energy run (nonlinear, IDA), benchmark",
                  concat({"The paper's values: ", paper.source,
                          ". whipple's: the index-1 DAE of docs/nonlinear-model.md integrated by IDA "
                          "(whipple/simulation/simulation.hpp) from the "
                          "printed initial state; run status: ",
                          to_string(s.status),
                          ". Printed values qualified 'about' or 'approximately' must agree to one unit of their last "
                          "digit, the linearized period 1.622 s to half a unit; 'to 4 digits' is half a unit of the "
                          "fourth digit. The periods are the mean spacing of the lean rate's up-crossings (as read off "
                          "Figure 4); the small-amplitude run lasts 30 s and is read after 15 s, when the capsize mode "
                          "that shifts the crossings has died out."}),
                  {}};
  section.checks.push_back(paper_check("v(0) [m/s]", paper.v, s.initial.v, kPrintedDigitsThreshold));
  section.checks.push_back(paper_check("end of the run [s]", paper.duration, s.t_end, kPrintedDigitsThreshold));
  section.checks.push_back(
      paper_check("v(5 s) = v(0) + 'about 0.022' [m/s]", final_v, s.final.v, printed_threshold(final_v, 0.001)));
  section.checks.push_back(paper_check("speed-up v(5 s) - v(0) [m/s]", paper.speed_up, s.final.v - s.initial.v,
                                       printed_threshold(paper.speed_up, 0.001)));
  section.checks.push_back(paper_check("lean period T_0, phi_dot(0) = 0.5 rad/s [s]", paper.period,
                                       lean_rate_period(runs.section8.trajectory, 0.0),
                                       printed_threshold(paper.period, 0.01)));
  section.checks.push_back(paper_check("linearized period 2 pi / Im lambda_weave(4.6 m/s) [s]", paper.linearized_period,
                                       linear_period, printed_threshold(paper.linearized_period, 0.0005)));
  section.checks.push_back(reference_check(concat({"lean period, phi_dot(0) ten times smaller, against the linearized ",
                                                   format_short(linear_period), " s [s]"}),
                                           linear_period, lean_rate_period(runs.small.trajectory, kSmallPeriodFrom),
                                           printed_threshold(linear_period, 0.0005)));
  section.checks.push_back(
      bound_check("largest relative energy error |E - E(0)| / |E(0)|", s.energy.max_relative_drift, kEnergyLimit));
  section.checks.push_back(
      bound_check("largest holonomic residual |Phi| [m]", s.max_holonomic_residual, kConstraintLimit));
  section.checks.push_back(
      bound_check("largest nonholonomic residual |G u| [m/s]", s.max_nonholonomic_residual, kConstraintLimit));
  // The rows above are the reported samples, which solve theta_B and the dependent rates
  // from the other unknowns (state_from_independent); IDA's own states at its steps hold
  // Phi and G u to its Newton tolerance, a tenth of rtol |y| + atol (docs/nonlinear-model.md;
  // the runs use the default tolerances).
  section.checks.push_back(bound_check("IDA's own states at its steps: largest |Phi| [m]",
                                       s.max_integrator_holonomic_residual, kConstraintLimit));
  section.checks.push_back(bound_check("IDA's own states at its steps: largest |G u| [m/s] (limit rtol v)",
                                       s.max_integrator_nonholonomic_residual, SimulationOptions{}.rtol * s.initial.v));
  const SimulationSummary& small = runs.small.summary;
  section.checks.push_back(
      bound_check("small-amplitude run: largest relative energy error", small.energy.max_relative_drift, kEnergyLimit));
  return section;
}

Section normal_force_section(const NonlinearRuns& runs) {
  const BicycleParameters p = benchmark_bicycle().values;
  // Statics of the upright bicycle: the total mass (A 1) at x_T (A 2) rests on the contacts.
  const double mT = p.mR + p.mB + p.mH + p.mF;
  const double xT = (p.xB * p.mB + p.xH * p.mH + p.w * p.mF) / mT;
  const double N_F = mT * p.g * xT / p.w, N_R = mT * p.g * (p.w - xT) / p.w;
  Section section{"Upright normal forces (nonlinear), benchmark",
                  "Upright straight running at 4.6 m/s: the ground's normal forces on the wheels from the DAE's "
                  "multipliers, against the statics of Table 1 (total mass (A 1) at x_T (A 2)); at t = 0 and at "
                  "the end of a 1 s run. The paper prints no value.",
                  {}};
  double tangential = 0.0;
  for (const TrajectorySample* sample : {&runs.upright.trajectory.front(), &runs.upright.trajectory.back()}) {
    const std::string at = concat({" at t = ", sample == &runs.upright.trajectory.front() ? "0" : "1 s", " [N]"});
    section.checks.push_back(reference_check(concat({"rear normal force N_R = m_T g (w - x_T) / w", at}), N_R,
                                             sample->contact.rear.normal, kForceDigits));
    section.checks.push_back(reference_check(concat({"front normal force N_F = m_T g x_T / w", at}), N_F,
                                             sample->contact.front.normal, kForceDigits));
    for (const WheelContactForce<double>* wheel : {&sample->contact.rear, &sample->contact.front}) {
      tangential = std::max({tangential, std::abs(wheel->longitudinal), std::abs(wheel->lateral)});
    }
  }
  section.checks.push_back(bound_check("largest tangential contact force [N]", tangential, kTangentialForceLimit));
  return section;
}

Section mirror_section(const NonlinearRuns& runs) {
  const Trajectory& a = runs.section8.trajectory;
  const Trajectory& b = runs.mirrored.trajectory;
  double lean = 0.0, steer = 0.0, speed = 0.0, time = 0.0;
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t k = 0; k < n; ++k) {
    lean = std::max(lean, std::abs(a[k].q[kPhi] + b[k].q[kPhi]));
    steer = std::max(steer, std::abs(a[k].q[kDelta] + b[k].q[kDelta]));
    speed = std::max(speed, std::abs(a[k].v - b[k].v));
    time = std::max(time, std::abs(a[k].t - b[k].t));
  }
  Section section{"Mirror symmetry (nonlinear): phi_dot(0) = -0.5 rad/s mirrors the section 8 run",
                  "The bicycle is laterally symmetric (section 4(c)): the run from -phi_dot(0) must give -phi(t), "
                  "-delta(t) and the same v(t). Both runs are integrated independently; each is accurate to about "
                  "1e-9, so they must agree to 1e-8. The paper prints no value.",
                  {}};
  section.checks.push_back(
      reference_check("number of samples", static_cast<double>(a.size()), static_cast<double>(b.size()), kExactDigits));
  section.checks.push_back(bound_check("largest sample time difference [s]", time, kMirrorLimit));
  section.checks.push_back(bound_check("largest |phi(t) + phi_mirrored(t)| [rad]", lean, kMirrorLimit));
  section.checks.push_back(bound_check("largest |delta(t) + delta_mirrored(t)| [rad]", steer, kMirrorLimit));
  section.checks.push_back(bound_check("largest |v(t) - v_mirrored(t)| [m/s]", speed, kMirrorLimit));
  return section;
}

}  // namespace

NonlinearRuns run_nonlinear(const PaperSection8& paper) {
  return {simulate(options_from(paper, paper.phi_dot, paper.duration)),
          simulate(options_from(paper, paper.phi_dot / 10.0, kSmallDuration)),
          simulate(options_from(paper, -paper.phi_dot, paper.duration)),
          simulate(options_from(paper, 0.0, kUprightDuration))};
}

std::vector<Section> nonlinear_sections(const PaperSection8& paper, const NonlinearRuns& runs) {
  return {section8_section(paper, runs), normal_force_section(runs), mirror_section(runs)};
}

}  // namespace whipple::validation
