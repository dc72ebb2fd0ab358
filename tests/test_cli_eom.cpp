// `whipple eom`: the equations of motion at one state as other formulations' authors compare
// against, every number the library's to the last bit (17 significant digits round-trip a
// double, so equality is the right test), and its bad input: exit status 2, one line.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "whipple/common/installation.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/core/load_bicycle.hpp"
#include "whipple/nonlinear/coordinates.hpp"
#include "whipple/nonlinear/eom.hpp"

namespace {

using whipple::test::CommandRun;
using whipple::test::CommandTest;

const std::string kSkate = whipple::data_directory().string() + "/bicycles/TmsBenchmark.txt";

std::vector<std::string> keys_of(const nlohmann::ordered_json& json) {
  std::vector<std::string> keys;
  for (const auto& [key, value] : json.items()) keys.push_back(key);
  return keys;
}

void expect_forces(const nlohmann::ordered_json& json, const whipple::WheelContactForce<double>& F) {
  EXPECT_EQ(keys_of(json), (std::vector<std::string>{"longitudinal", "lateral", "normal"}));
  EXPECT_EQ(json["longitudinal"].get<double>(), F.longitudinal);
  EXPECT_EQ(json["lateral"].get<double>(), F.lateral);
  EXPECT_EQ(json["normal"].get<double>(), F.normal);
}

TEST_F(CommandTest, EomJsonCarriesEveryDigitOfTheLibrary) {
  const whipple::EomCoordinates<double> coordinates{0.5, -0.25, 0.3, 0.2, -0.3, 1.0, 2.0};
  const whipple::EomSpeeds<double> speeds{0.5, -0.4, -13.0};
  for (const std::string bicycle : {"benchmark", "simplified"}) {
    const CommandRun run = whipple("eom --json --bicycle " + bicycle +
                                   " --coordinates 0.5,-0.25,0.3,0.2,-0.3,1.0,2.0 --speeds 0.5,-0.4,-13");
    ASSERT_EQ(run.status, 0) << run.err;
    const auto json = nlohmann::ordered_json::parse(run.out);  // keeps the printed key order
    const whipple::WhippleModel model(whipple::load_bicycle(bicycle).values);
    const whipple::EquationsOfMotion<double> eom = whipple::equations_of_motion(model, coordinates, speeds);
    EXPECT_EQ(keys_of(json), (std::vector<std::string>{"theta_B", "rates", "accelerations", "contact_forces"}));
    const std::vector<std::string> coordinate_names(whipple::kCoordinateNames.begin(), whipple::kCoordinateNames.end());
    EXPECT_EQ(keys_of(json["rates"]), coordinate_names);
    EXPECT_EQ(keys_of(json["accelerations"]), coordinate_names);
    EXPECT_EQ(json["theta_B"].get<double>(), eom.theta_B);
    ASSERT_EQ(json["rates"].size(), 8u);
    ASSERT_EQ(json["accelerations"].size(), 8u);
    for (int i = 0; i < whipple::kCoordinateCount; ++i) {
      const std::string name(whipple::kCoordinateNames[i]);
      EXPECT_EQ(json["rates"][name].get<double>(), eom.u[i]) << name;
      EXPECT_EQ(json["accelerations"][name].get<double>(), eom.u_dot[i]) << name;
    }
    ASSERT_EQ(json["contact_forces"].size(), 2u);
    expect_forces(json["contact_forces"]["rear"], eom.contact_forces.rear);
    expect_forces(json["contact_forces"]["front"], eom.contact_forces.front);
  }
}

TEST_F(CommandTest, EomTextShowsThePitchAndTheForces) {
  const CommandRun run = whipple("eom --coordinates 0,0,0,0,0,0,0 --speeds 0,0,-15");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("theta_B = 0 rad"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("normal"), std::string::npos) << run.out;
}

TEST_F(CommandTest, EomHasHelp) {
  const CommandRun run = whipple("eom --help");
  EXPECT_EQ(run.status, 0);
  for (const std::string option : {"--bicycle", "--coordinates", "--speeds", "--json"}) {
    EXPECT_NE(run.out.find(option), std::string::npos) << option << ": " << run.out;
  }
}

TEST_F(CommandTest, EomBadInputExitsWithStatus2AndOneLine) {
  const std::string speeds = " --speeds 0,0,-15";
  const std::string upright = " --coordinates 0,0,0,0,0,0,0";
  expect_bad_input("eom" + speeds);                                // no coordinates
  expect_bad_input("eom" + upright);                               // no speeds
  expect_bad_input("eom --coordinates 0,0,0,0,0,0" + speeds);      // 6 values
  expect_bad_input("eom --coordinates 0,0,0,0,0,0,0,0" + speeds);  // 8 values
  expect_bad_input("eom --coordinates 0,0,0,0,0,0,0, " + speeds);  // empty 8th
  expect_bad_input("eom" + upright + " --speeds 0,0");             // 2 speeds
  expect_bad_input("eom --coordinates 0,0,0,nan,0,0,0" + speeds);  // non-finite
  expect_bad_input("eom" + upright + " --speeds 0,inf,-15");
  expect_bad_input("eom --coordinates 0,0,0,lean,0,0,0" + speeds);  // not a number
  expect_bad_input("eom --bicycle no-such-bicycle" + upright + speeds);
}

TEST_F(CommandTest, EomNamesWhatMakesTheStateImpossible) {
  const std::string speeds = " --speeds 0,0,-15";
  struct Case {
    std::string arguments;
    std::vector<std::string> named;  ///< what the one line must name
  };
  const std::vector<Case> cases = {
      {"eom --coordinates 0,0,0,lean,0,0,0" + speeds, {"--coordinates phi", "lean"}},
      {"eom --coordinates 0,0,0,0,0,0" + speeds, {"--coordinates", "expected 7", "got 6"}},
      {"eom --coordinates 0,0,0,1.6,0,0,0" + speeds, {"--coordinates", "lean phi", "flat"}},
      {"eom --coordinates 0,0,0,1.3,1.8,0,0" + speeds, {"--coordinates", "steer delta", "cannot touch"}},
      {"eom --bicycle " + kSkate + " --coordinates 0,0,0,0,0,0,0" + speeds,
       {"TmsBenchmark", "rR = 0", "positive radius"}},
  };
  for (const Case& c : cases) {
    expect_bad_input(c.arguments);
    const CommandRun run = whipple(c.arguments);
    for (const std::string& text : c.named) {
      EXPECT_NE(run.err.find(text), std::string::npos) << c.arguments << "\n" << run.err;
    }
  }
}

TEST_F(CommandTest, EomAcceptsNegativeValues) {
  const CommandRun run = whipple("eom --json --coordinates -1,-2,-0.5,-0.1,-0.2,-3,-4 --speeds -0.1,-0.2,-10");
  EXPECT_EQ(run.status, 0) << run.err;
}

}  // namespace
