// Shared by the simulation tests: the paper's section 8 run read from
// data/reference/benchmark_section8.json, its options, the random starts' runs, and the weave
// frequency measured on a trajectory (the lean period is validation/oscillation.hpp's).
#pragma once

#include <cstddef>

#include "whipple/simulation/simulation.hpp"
#include "whipple/validation/paper_values.hpp"

namespace whipple::test {

/// Section 8 and Figure 4 of the paper, as printed (whipple::validation's reader).
validation::PaperSection8 section8_reference();

/// The section 8 run at the default tolerances (the benchmark bicycle is the default).
SimulationOptions section8_options();

/// A run of 3 s from `start` at (rtol, atol) by `integrator`: the random starts' runs.
SimulationOptions three_second_run(const InitialConditions& start, double rtol, double atol, Integrator integrator);

/// The damped weave frequency Im(lambda) [rad/s] fitted to the lean and steer samples by
/// Prony's method: near upright the motion is a sum of the four modes exp(lambda t), so the
/// samples x_k (every `stride`-th, spacing h) obey x_{k+4} = sum_j a_j x_{k+j} with
/// z^4 - sum_j a_j z^j having the roots exp(lambda h). Zero crossings would mix the slow
/// capsize mode into the period; this separates it.
double prony_weave_frequency(const Trajectory& trajectory, std::size_t stride);

}  // namespace whipple::test
