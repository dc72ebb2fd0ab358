#include "whipple/study/study_records.hpp"

namespace whipple::study {

namespace {

// What to_string gives for a value outside the enumeration. The enumerations number their
// values 0, 1, 2, ..., so the readers below try each in turn until they meet it: the switches
// are the one place the names are spelled, and -Wswitch names a new enumerator left out.
constexpr const char* kOutside = "unknown";

template <typename Enum>
std::optional<Enum> from_name(const std::string& text) {
  for (int value = 0;; ++value) {
    const char* name = to_string(static_cast<Enum>(value));
    if (name == kOutside) return std::nullopt;
    if (text == name) return static_cast<Enum>(value);
  }
}

}  // namespace

const char* to_string(Outcome outcome) {
  switch (outcome) {
    case Outcome::recovered:
      return "recovered";
    case Outcome::capsizes:
      return "capsizes";
    case Outcome::weave_grows:
      return "weave_grows";
    case Outcome::bounded_weave:
      return "bounded_weave";
    case Outcome::steady_turn:
      return "steady_turn";
    case Outcome::undecided:
      return "undecided";
    case Outcome::fell:
      return "fell";
    case Outcome::lifted:
      return "lifted";
    case Outcome::failed:
      return "failed";
    case Outcome::refused:
      return "refused";
  }
  return kOutside;
}

std::optional<Outcome> outcome_from_string(const std::string& text) { return from_name<Outcome>(text); }

const char* to_string(StartQuantity quantity) {
  switch (quantity) {
    case StartQuantity::speed:
      return "speed";
    case StartQuantity::lean:
      return "lean";
    case StartQuantity::steer:
      return "steer";
    case StartQuantity::lean_rate:
      return "lean_rate";
    case StartQuantity::steer_rate:
      return "steer_rate";
    case StartQuantity::yaw:
      return "yaw";
  }
  return kOutside;
}

std::optional<StartQuantity> start_quantity_from_string(const std::string& text) {
  return from_name<StartQuantity>(text);
}

const char* unit_of(StartQuantity quantity) {
  switch (quantity) {
    case StartQuantity::speed:
      return "m/s";
    case StartQuantity::lean:
    case StartQuantity::steer:
    case StartQuantity::yaw:
      return "rad";
    case StartQuantity::lean_rate:
    case StartQuantity::steer_rate:
      return "rad/s";
  }
  return kOutside;
}

double& value_of(InitialConditions& start, StartQuantity quantity) {
  switch (quantity) {
    case StartQuantity::speed:
      return start.v;
    case StartQuantity::lean:
      return start.phi;
    case StartQuantity::steer:
      return start.delta;
    case StartQuantity::lean_rate:
      return start.phi_dot;
    case StartQuantity::steer_rate:
      return start.delta_dot;
    case StartQuantity::yaw:
      return start.psi;
  }
  return start.v;  // unreachable for a value of the enumeration
}

double value_of(const InitialConditions& start, StartQuantity quantity) {
  // The reference overload only selects the member; nothing is written through it.
  return value_of(const_cast<InitialConditions&>(start), quantity);
}

}  // namespace whipple::study
