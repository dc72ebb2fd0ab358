// `whipple turn`: the steady turns that match two given quantities among lean, steer, speed
// and steer torque (lean or steer among them). At a given configuration the other two follow
// from a 2 x 2 linear solve (turn_equations.hpp); with one angle given, the other is a root
// of one scalar equation, bracketed on a scan of its whole range and refined by Brent's
// method (linear/brent.hpp) to adjacent doubles, so that every turn in range is listed.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "whipple/common/error.hpp"
#include "whipple/turns/steady_turn.hpp"

namespace whipple {

/// A request that breaks a rule; the message names the quantity and the rule.
class TurnRequestError : public InputError {
 public:
  using InputError::InputError;
};

/// Two of the four given, lean or steer among them.
struct TurnRequest {
  std::optional<double> phi;      ///< lean, |phi| < pi/2 [rad]
  std::optional<double> delta;    ///< steer, in [-pi, pi] [rad]
  std::optional<double> v;        ///< forward speed [m/s]
  std::optional<double> T_delta;  ///< steer torque [N m]

  /// @throws TurnRequestError: not exactly two given, neither lean nor steer, a value not
  ///   finite, |phi| not below pi/2, |delta| above pi.
  void validate() const;
};

/// The samples of the unknown angle's range that bracket its roots: 1 degree apart.
inline constexpr int kSteerScanSamples = 360;
inline constexpr int kLeanScanSamples = 180;

/// What the search found.
struct TurnSearch {
  std::vector<SteadyTurn> turns;  ///< every turn found, by increasing unknown angle
  std::string no_turn_reason;     ///< why there is none, when `turns` is empty
};

/// The turns that match `request`, each linearized by `method`.
/// @throws TurnRequestError as validate(); NoConfigurationError for given angles that put
///   the front wheel off the ground.
TurnSearch find_turns(const WhippleModel& model, const TurnRequest& request,
                      DifferentiationMethod method = DifferentiationMethod::automatic);

}  // namespace whipple
