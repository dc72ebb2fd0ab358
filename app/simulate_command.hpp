// `whipple simulate`: a run of the nonlinear Whipple bicycle integrated by IDA or ERK, with
// the torques given as constants or by a table (simulate_inputs.hpp), its summary on stdout
// (text or JSON), with --csv FILE every output sample in FILE and with --animation FILE.html
// the run as a 3D animation in one self-contained web page (whipple/animation/animation_page.hpp).
#pragma once

#include <optional>
#include <string>

#include "linear_commands.hpp"  // OutputFormat
#include "video_output.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace whipple::app {

struct ChosenCommand;  // app/cli_options.hpp

/// The command's options; the defaults are the paper's section 8 run.
struct SimulateOptions {
  std::string bicycle{"benchmark"};      ///< built-in name or parameter file path
  bool accept_measured_inertia = false;  ///< --accept-measured-inertia (bicycle_loading.hpp)
  double speed = 4.6;                    ///< v = -rR dtheta_R/dt [m/s]
  double lean = 0.0;                     ///< phi(0) [rad]
  double steer = 0.0;                    ///< delta(0) [rad]
  double lean_rate = 0.5;                ///< phi_dot(0) [rad/s]
  double steer_rate = 0.0;               ///< delta_dot(0) [rad/s]
  double yaw = 0.0;                      ///< psi(0) [rad]
  double duration = 5.0;                 ///< [s]
  std::optional<double> rtol;            ///< relative tolerance (library default if unset)
  std::optional<double> atol;            ///< absolute tolerance (library default if unset)
  double output_step = 0.01;             ///< time between samples [s]
  double fall_limit = 1.2;               ///< |phi| that ends the run as "fell" [rad]
  std::optional<long> max_steps;         ///< integrator steps the run may take (library default if unset)
  std::string integrator{"ida"};         ///< "ida" or "erk"
  std::optional<double> lean_torque;     ///< constant T_phi [N m] (zero if unset)
  std::optional<double> steer_torque;    ///< constant T_delta [N m] (zero if unset)
  std::string inputs;                    ///< CSV table of torques against time (input_table.hpp); none if empty

  std::string csv;                          ///< file for the samples; none if empty
  std::string animation;                    ///< file for the animation page (HTML); none if empty
  VideoOptions video;                       ///< --video, --fps, --size (video_output.hpp)
  OutputFormat format{OutputFormat::text};  ///< text or json summary
};

/// Exit status of a run that ended "failed" (the integrator gave up): its summary is still
/// printed and its samples written. "completed" and "fell" are physical outcomes (status 0);
/// refused input is status 2.
inline constexpr int kSimulationFailedStatus = 3;

/// The summary to print, the exit status (0, or kSimulationFailedStatus) and, for a failed
/// run, the line for stderr that says why (empty otherwise), so that a script reading stderr
/// sees the reason too.
struct SimulateResult {
  std::string output;
  int status = 0;
  std::string failure;
};

/// Runs the simulation; writes the CSV, then the animation page, then the video (each whole,
/// through a temporary file and a rename) and returns the summary. A video that cannot be
/// made (an unknown extension, no ffmpeg for MP4) leaves the CSV and the page written and
/// returns the summary with status 2 and the one line saying why. A run that fell or failed still
/// returns its summary and writes the samples up to its end. The CSV is written before the
/// page, so that a page that cannot be written leaves it in place.
/// @throws ParameterError for a bicycle that cannot be loaded; InputTableError for an inputs
///   file that cannot be read or breaks a rule; UsageError (naming the option) for an option
///   the simulation refuses, a torque given both as a constant and by the inputs file, a
///   bicycle the nonlinear model cannot represent or an initial state with no configuration;
///   OutputError if the CSV cannot be written; UsageError naming --animation when the page
///   cannot be made (three.js missing) or written.
SimulateResult simulate_command(const SimulateOptions& options);

/// `whipple simulate` registered on `app`, its options read into a SimulateOptions (their
/// defaults shown in the help); its callback leaves simulate_command's run in `chosen`.
void add_simulate_command(CLI::App& app, ChosenCommand& chosen);

}  // namespace whipple::app
