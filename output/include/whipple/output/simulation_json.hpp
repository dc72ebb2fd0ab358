// A run's results as JSON documents (`whipple simulate --json`, the Python module's
// dictionaries, the explorer page's run(): docs/explore.md), and the pieces the other
// documents share with them.
#pragma once

#include <complex>
#include <string>

#include "whipple/nonlinear/dynamics.hpp"
#include "whipple/output/json_text.hpp"
#include "whipple/simulation/simulation.hpp"

namespace whipple::output {

/// {"re": ..., "im": ...}
Json complex_json(std::complex<double> z);

/// {"rear": {"longitudinal", "lateral", "normal"}, "front": {...}} [N]
Json contact_forces_json(const ContactForces<double>& forces);

/// One sample: t, the coordinates and their rates by name (x_P_dot, ...), v, phi_ddot,
/// delta_ddot, "inputs", "contact_forces", "energy", "residuals".
Json sample_json(const TrajectorySample& sample);

/// The summary of a run of `bicycle`: status, message, integrator, t_end, steps, the initial
/// and final samples, energy, the residuals' maxima, cpu_seconds.
Json simulation_json(const std::string& bicycle, const SimulationSummary& summary);

}  // namespace whipple::output
