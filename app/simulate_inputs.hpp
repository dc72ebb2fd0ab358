// The applied torques of `whipple simulate`: the constants of --lean-torque and --steer-torque
// and the columns of an --inputs table (whipple/simulation/input_table.hpp), each torque from
// one of them at the most.
#pragma once

#include <string>

#include "simulate_command.hpp"
#include "whipple/simulation/simulation_options.hpp"

namespace whipple::app {

struct SimulateInputs {
  InputFunction T_phi;     ///< lean torque, empty (zero) if not given
  InputFunction T_delta;   ///< steer torque, empty (zero) if not given
  InputFunction T_thetaR;  ///< rear drive torque (from a table only), empty (zero) if not given
  std::string summary;     ///< the text summary's line saying what is applied; empty without inputs
};

/// The inputs the options give; reads the inputs file, if any.
/// @throws InputTableError for an inputs file that cannot be read or breaks a rule;
///   UsageError naming both options for a torque given as a constant and by the file.
SimulateInputs simulate_inputs(const SimulateOptions& options);

}  // namespace whipple::app
