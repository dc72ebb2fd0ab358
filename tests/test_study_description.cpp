// Study descriptions (whipple/study/study_description.hpp): the example, grids, random samples,
// vary, the canonical JSON's round trip, the files, and every refusal naming its field; the
// START:STOP:STEP ranges (whipple/common/value_range.hpp).
#include <gtest/gtest.h>

#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "whipple/common/installation.hpp"
#include "whipple/common/value_range.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/core/load_bicycle.hpp"
#include "whipple/core/parameter_error.hpp"
#include "whipple/study/study_description.hpp"

namespace whipple::study {
namespace {

const std::filesystem::path kStudyData = std::filesystem::path(WHIPPLE_TEST_DATA_DIR) / "study";

StudyDescription parse(const std::string& text) { return parse_study_description(text, "test.json", {}); }

/// The message of the StudyDescriptionError that parsing `text` throws, or "" if none.
std::string refusal(const std::string& text) {
  try {
    parse(text);
  } catch (const StudyDescriptionError& error) {
    return error.what();
  }
  return "";
}

/// The message of the StudyDescriptionError that validate throws, or "" if none.
std::string validation_refusal(const StudyDescription& description) {
  try {
    validate(description, "built");
  } catch (const StudyDescriptionError& error) {
    return error.what();
  }
  return "";
}

std::string describe_values(const std::vector<double>& values) {
  std::string text;
  for (double value : values) text += std::to_string(value) + " ";
  return text;
}

// ---------------------------------------------------------------------------------------
// Ranges

TEST(StudyValueRange, EndsExactlyAtStop) {
  const std::vector<double> values = parse_value_range("0:10:0.1");
  ASSERT_EQ(values.size(), 101u);
  EXPECT_EQ(values.front(), 0.0);
  EXPECT_EQ(values[5], 5 * 0.1);
  EXPECT_EQ(values.back(), 10.0);
}

TEST(StudyValueRange, StepsOfEitherSign) {
  EXPECT_EQ(parse_value_range("1:10:0.5").size(), 19u);
  EXPECT_EQ(parse_value_range("10:1:-3"), (std::vector<double>{10, 7, 4, 1}));
  EXPECT_EQ(parse_value_range("2:2:1"), (std::vector<double>{2}));
  EXPECT_EQ(parse_value_range("0:1:0.4"), (std::vector<double>{0, 0.4, 0.8}))
      << describe_values(parse_value_range("0:1:0.4"));
  EXPECT_EQ(parse_value_range("+1:2:1"), (std::vector<double>{1, 2}));
}

TEST(StudyValueRange, Refusals) {
  const auto reason = [](const std::string& text) -> std::string {
    try {
      parse_value_range(text);
    } catch (const ValueRangeError& error) {
      return error.what();
    }
    return "";
  };
  EXPECT_EQ(reason("1:10"), "'1:10' is not of the form START:STOP:STEP");
  EXPECT_EQ(reason("1:10:1:1"), "'1:10:1:1' is not of the form START:STOP:STEP");
  EXPECT_EQ(reason("1:x:1"), "STOP 'x' is not a finite number");
  EXPECT_EQ(reason(" 1:2:1"), "START ' 1' is not a finite number");
  EXPECT_EQ(reason("1:2:inf"), "STEP 'inf' is not a finite number");
  EXPECT_EQ(reason("1:10:0"), "the step 0 does not lead from 1 to 10");
  EXPECT_EQ(reason("10:1:0.5"), "the step 0.5 does not lead from 10 to 1");
  // The product (stop - start) * step underflows to zero here; the signs still disagree.
  EXPECT_EQ(reason("0:1e-200:-1e-200"), "the step -1e-200 does not lead from 0 to 1e-200");
  EXPECT_EQ(reason("0:1:1e-8"), "'0:1:1e-8' gives more than 10,000,001 values");
  EXPECT_EQ(reason("-1e308:1e308:1e300"), "'-1e308:1e308:1e300' gives more than 10,000,001 values");
  EXPECT_EQ(parse_value_range("0:10:1e-6").size(), kMaxRangeValues);
}

// ---------------------------------------------------------------------------------------
// What descriptions give

TEST(StudyDescription, ExampleParses) {
  const StudyDescription d = parse(example_description());
  ASSERT_EQ(d.bicycles.size(), 1u);
  EXPECT_EQ(d.bicycles.front(), benchmark_bicycle());
  ASSERT_EQ(d.grid.size(), 2u);
  EXPECT_EQ(d.grid[0].quantity, StartQuantity::speed);
  EXPECT_EQ(d.grid[0].values, parse_value_range("1:10:0.5"));
  EXPECT_EQ(d.grid[1].quantity, StartQuantity::lean_rate);
  EXPECT_EQ(d.grid[1].values, parse_value_range("0:3:0.25"));
  EXPECT_EQ(d.run_count(), 19 * 13);
  ASSERT_TRUE(d.boundary.has_value());
  EXPECT_EQ(d.boundary->push, StartQuantity::lean_rate);
  EXPECT_EQ(d.boundary->speeds, parse_value_range("1:10:0.5"));
  EXPECT_EQ(d.boundary_count(), 19);
  EXPECT_FALSE(d.random.has_value());
}

TEST(StudyDescription, ExampleShowsTheDefaults) {
  const StudyDescription d = parse(example_description());
  const StudyDescription defaults;
  EXPECT_EQ(d.start.v, defaults.start.v);
  EXPECT_EQ(d.max_duration, defaults.max_duration);
  EXPECT_EQ(d.output_step, defaults.output_step);
  EXPECT_EQ(d.fall_limit, defaults.fall_limit);
  EXPECT_EQ(d.integrator, defaults.integrator);
  EXPECT_EQ(d.rtol, defaults.rtol);
  EXPECT_EQ(d.atol, defaults.atol);
  EXPECT_EQ(d.max_steps, defaults.max_steps);
  EXPECT_EQ(d.accept_measured_inertia, defaults.accept_measured_inertia);
  EXPECT_EQ(d.rules.safety, defaults.rules.safety);
  EXPECT_EQ(d.rules.weave_tolerance, defaults.rules.weave_tolerance);
  EXPECT_EQ(d.rules.steady_rate, defaults.rules.steady_rate);
  EXPECT_EQ(d.rules.steady_hold, defaults.rules.steady_hold);
  EXPECT_EQ(d.boundary->scan, BoundarySearch{}.scan);
  EXPECT_EQ(d.boundary->max, BoundarySearch{}.max);
  EXPECT_EQ(d.boundary->tolerance, BoundarySearch{}.tolerance);
}

TEST(StudyDescription, EmptyDescriptionIsTheBenchmarkWithoutRuns) {
  const StudyDescription d = parse("{}");
  ASSERT_EQ(d.bicycles.size(), 1u);
  EXPECT_EQ(d.bicycles.front().name, "benchmark");
  EXPECT_EQ(d.run_count(), 0);
  EXPECT_EQ(d.boundary_count(), 0);
  EXPECT_EQ(d.start.v, 4.6);
}

TEST(StudyDescription, GridKeepsItsAxisOrder) {
  const StudyDescription d = parse(R"({
    "bicycle": ["benchmark", "simplified"],
    "start": {"speed": 3, "steer": 0.1, "yaw": 0.5},
    "grid": {"lean_rate": [0, 0.5, 1], "speed": "2:6:2", "lean": -0.2},
    "integrator": "ida", "max_steps": 2e5
  })");
  ASSERT_EQ(d.grid.size(), 3u);
  EXPECT_EQ(d.grid[0].quantity, StartQuantity::lean_rate);
  EXPECT_EQ(d.grid[1].quantity, StartQuantity::speed);
  EXPECT_EQ(d.grid[1].values, (std::vector<double>{2, 4, 6}));
  EXPECT_EQ(d.grid[2].values, (std::vector<double>{-0.2}));
  EXPECT_EQ(d.run_count(), 2 * 3 * 3 * 1);
  EXPECT_EQ(d.bicycles[1].name, "simplified");
  EXPECT_EQ(d.start.v, 3.0);
  EXPECT_EQ(d.start.delta, 0.1);
  EXPECT_EQ(d.start.psi, 0.5);
  EXPECT_EQ(d.start.phi_dot, 0.0);
  EXPECT_EQ(d.integrator, Integrator::ida);
  EXPECT_EQ(d.max_steps, 200000);
}

TEST(StudyDescription, RandomSample) {
  const StudyDescription d = parse(R"({
    "bicycle": ["benchmark", "simplified"],
    "random": {"seed": 18446744073709551615, "count": 1000,
               "ranges": {"speed": [0.5, 10], "lean": [-0.6, 0.6]}}
  })");
  ASSERT_TRUE(d.random.has_value());
  EXPECT_EQ(d.random->seed, std::numeric_limits<unsigned long>::max());
  EXPECT_EQ(d.random->count, 1000);
  ASSERT_EQ(d.random->ranges.size(), 2u);
  EXPECT_EQ(d.random->ranges[0].quantity, StartQuantity::speed);
  EXPECT_EQ(d.random->ranges[1].quantity, StartQuantity::lean);
  EXPECT_EQ(d.random->ranges[1].min, -0.6);
  EXPECT_EQ(d.random->ranges[1].max, 0.6);
  EXPECT_TRUE(d.grid.empty());
  EXPECT_EQ(d.run_count(), 2000);
  EXPECT_EQ(parse(R"({"random": {"count": 3, "ranges": {"yaw": [0, 1]}}})").random->seed, 1u);
}

TEST(StudyDescription, VaryMakesNamedCopies) {
  const StudyDescription d = parse(R"({"bicycle": "benchmark",
    "vary": {"parameter": "c", "values": "0.04:0.12:0.02"},
    "grid": {"speed": [4, 5]}})");
  ASSERT_EQ(d.bicycles.size(), 5u);
  const std::vector<std::string> names{"benchmark c=0.04", "benchmark c=0.06", "benchmark c=0.08", "benchmark c=0.1",
                                       "benchmark c=0.12"};
  const std::vector<double> trails = parse_value_range("0.04:0.12:0.02");
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(d.bicycles[i].name, names[i]);
    EXPECT_EQ(d.bicycles[i].values.c, trails[i]);
    EXPECT_EQ(d.bicycles[i].values.w, benchmark_bicycle().values.w);
  }
  EXPECT_EQ(d.run_count(), 10);
}

TEST(StudyDescription, VaryRefusesAnInvalidBicycle) {
  const std::string message = refusal(R"({"vary": {"parameter": "w", "values": [1, 0, 2]}})");
  EXPECT_EQ(message.rfind("test.json: vary.values[1]: w: ", 0), 0u) << message;
  EXPECT_NE(message.find(describe(ParameterRule::wheel_base)), std::string::npos) << message;
}

TEST(StudyDescription, InlineBicycle) {
  const StudyDescription d = parse(R"({"bicycle": [{"name": "stiff", "parameters": {
      "w": 1.02, "c": {"value": 0.08, "uncertainty": 0.001}, "lam": 0.3141592653589793, "g": 9.81,
      "rR": 0.3, "mR": 2, "IRxx": 0.0603, "IRyy": 0.12,
      "xB": 0.3, "zB": -0.9, "mB": 85, "IBxx": 9.2, "IByy": 11, "IBzz": 2.8, "IBxz": 2.4,
      "xH": 0.9, "zH": -0.7, "mH": 4, "IHxx": 0.05892, "IHyy": 0.06, "IHzz": 0.00708, "IHxz": -0.00756,
      "rF": 0.35, "mF": 3, "IFxx": 0.1405, "IFyy": 0.28}}, "benchmark"]})");
  ASSERT_EQ(d.bicycles.size(), 2u);
  EXPECT_EQ(d.bicycles[0].name, "stiff");
  EXPECT_EQ(d.bicycles[0].uncertainty(&BicycleParameters::c), 0.001);
  EXPECT_FALSE(d.bicycles[0].uncertainty(&BicycleParameters::w).has_value());
}

// ---------------------------------------------------------------------------------------
// The canonical JSON

void expect_round_trip(const StudyDescription& d) {
  const std::string canonical = canonical_json(d);
  const StudyDescription again = parse_study_description(canonical, "canonical", {});
  EXPECT_EQ(canonical_json(again), canonical);
  EXPECT_EQ(again.bicycles, d.bicycles);
  EXPECT_EQ(again.run_count(), d.run_count());
  EXPECT_EQ(again.boundary_count(), d.boundary_count());
}

TEST(StudyDescription, BicycleTheNonlinearModelCannotHoldIsRefused) {
  ParameterSet flat = benchmark_bicycle();  // valid for the linear model: a wheel of zero radius
  flat.name = "flat";
  flat.values.rR = 0.0;
  flat.values.IRyy = 0.0;
  StudyDescription description;
  description.bicycles = {flat};
  description.grid = {{StartQuantity::speed, {4.0}}};
  try {
    validate(description, "test.json");
    ADD_FAILURE() << "a bicycle with a zero-radius wheel was accepted";
  } catch (const StudyDescriptionError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("test.json: bicycle[0]: 'flat' cannot be simulated: ", 0), 0u)
        << error.what();
  }
}

TEST(StudyDescription, CanonicalRoundTrips) {
  expect_round_trip(parse(example_description()));
  expect_round_trip(parse("{}"));
  expect_round_trip(parse(R"({"bicycle": ["benchmark", "simplified"],
    "vary": null, "grid": {"lean": [0, -0.0, 0.1], "steer_rate": "-1:1:0.1"}, "integrator": "ida"})"));
  expect_round_trip(parse(R"({"vary": {"parameter": "lam", "values": [0.1, 0.2, 0.3]},
    "grid": {"speed": "1:10:0.5"}, "boundary": {"push": "steer", "speeds": [2, 4], "max": 0.5}})"));
  expect_round_trip(parse(R"({"random": {"seed": 7, "count": 250,
    "ranges": {"speed": [0.5, 10], "lean_rate": [-2, 2], "lean": [-0.6, 0.6]}}, "rtol": 1e-6})"));
  expect_round_trip(parse(R"({"bicycle": "simplified", "boundary": {"speeds": 3}})"));
  expect_round_trip(read_study_description(kStudyData / "two_bicycles.json"));
}

TEST(StudyDescription, CanonicalWritesEveryField) {
  const std::string canonical = canonical_json(parse(R"({"vary": {"parameter": "c", "values": [0.07]}})"));
  for (const char* key : {"\"bicycles\"", "\"parameters\"", "\"start\"", "\"yaw\"", "\"max_duration\"",
                          "\"output_step\"", "\"fall_limit\"", "\"integrator\"", "\"rtol\"", "\"atol\"",
                          "\"max_steps\"", "\"outcome\"", "\"steady_hold\"", "\"boundary\":null"})
    EXPECT_NE(canonical.find(key), std::string::npos) << key << " in " << canonical;
  // accept_measured_inertia is written only when true.
  for (const char* key : {"\"vary\"", "\"grid\"", "\"random\"", "\"bicycle\":", "\"accept_measured_inertia\""})
    EXPECT_EQ(canonical.find(key), std::string::npos) << key << " in " << canonical;
  EXPECT_NE(canonical.find("\"benchmark c=0.07\""), std::string::npos) << canonical;
}

TEST(StudyDescription, CanonicalKeepsEveryBitOfItsNumbers) {
  StudyDescription d = parse("{}");
  std::vector<double> speeds{0.1 + 0.2, 1.0 / 3.0, std::nextafter(4.6, 5.0),
                             5e-324,    -0.0,      std::numeric_limits<double>::max()};
  d.grid = {GridAxis{StartQuantity::speed, speeds}};
  d.rtol = std::nextafter(1e-8, 1.0);
  d.bicycles.front().values.c = std::nextafter(0.08, 0.0);
  const StudyDescription again = parse_study_description(canonical_json(d), "canonical", {});
  ASSERT_EQ(again.grid.size(), 1u);
  ASSERT_EQ(again.grid[0].values.size(), speeds.size());
  for (std::size_t i = 0; i < speeds.size(); ++i)
    EXPECT_EQ(std::bit_cast<std::uint64_t>(again.grid[0].values[i]), std::bit_cast<std::uint64_t>(speeds[i]));
  EXPECT_EQ(again.rtol, d.rtol);
  EXPECT_EQ(again.bicycles.front().values.c, d.bicycles.front().values.c);
  EXPECT_EQ(canonical_json(again), canonical_json(d));
}

// ---------------------------------------------------------------------------------------
// Measured bicycles whose inertias break the triangle inequality (data/bicycles/README.md)

const std::string kBrowser = (data_directory() / "bicycles" / "BrowserBenchmark.txt").string();

std::string browser_description(const std::string& more) {
  return R"({"bicycle": ")" + kBrowser + R"(", "grid": {"speed": [4, 5]})" + more + "}";
}

TEST(StudyDescription, MeasuredInertiaIsRefusedNamingTheWaiver) {
  try {
    parse(browser_description(""));
    ADD_FAILURE() << "Browser was accepted without the waiver";
  } catch (const ParameterError& error) {
    EXPECT_EQ(error.rule(), ParameterRule::inertia_triangle);
    EXPECT_NE(std::string(error.what()).find("\"accept_measured_inertia\": true"), std::string::npos) << error.what();
  }
  StudyDescription built;  // the same bicycle in a description built in code
  built.bicycles = {load_bicycle(kBrowser, {.accept_measured_inertia = true})};
  const std::string message = validation_refusal(built);
  EXPECT_EQ(message.rfind("built: bicycle[0]: IBxx, IByy, IBzz, IBxz: ", 0), 0u) << message;
  EXPECT_NE(message.find("\"accept_measured_inertia\": true"), std::string::npos) << message;
  built.accept_measured_inertia = true;
  EXPECT_EQ(validation_refusal(built), "");
}

TEST(StudyDescription, MeasuredInertiaWithTheWaiverIsKeptInTheCanonicalJson) {
  const StudyDescription d = parse(browser_description(R"(, "accept_measured_inertia": true)"));
  ASSERT_EQ(d.bicycles.size(), 1u);
  EXPECT_EQ(d.bicycles.front(), load_bicycle(kBrowser, {.accept_measured_inertia = true}));
  EXPECT_TRUE(d.accept_measured_inertia);
  EXPECT_NE(canonical_json(d).find("\"accept_measured_inertia\":true"), std::string::npos);
  expect_round_trip(d);  // the bicycle written inline is let through again
  const std::vector<std::string> warnings = waived_inertia_warnings(d, "the waiver");
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].rfind("BrowserBenchmark: rear frame B (IBxx, IByy, IBzz, IBxz): principal moments ", 0), 0u)
      << warnings[0];
  EXPECT_TRUE(warnings[0].ends_with("; accepted by the waiver")) << warnings[0];
  EXPECT_TRUE(waived_inertia_warnings(parse("{}"), "the waiver").empty());

  const StudyDescription varied = parse(
      browser_description(R"(, "accept_measured_inertia": true, "vary": {"parameter": "c", "values": [0.06, 0.08]})"));
  EXPECT_EQ(varied.bicycles.size(), 2u);
  EXPECT_EQ(waived_inertia_warnings(varied, "the waiver").size(), 2u);
}

// ---------------------------------------------------------------------------------------
// Files

TEST(StudyDescription, FileBicyclesAreRelativeToTheDescription) {
  const StudyDescription d = read_study_description(kStudyData / "two_bicycles.json");
  ASSERT_EQ(d.bicycles.size(), 2u);
  EXPECT_EQ(d.bicycles[1].name, "light");
  EXPECT_EQ(d.bicycles[1].values.mB, 60.0);
  EXPECT_EQ(d.run_count(), 2 * 3 * 3);
  EXPECT_EQ(d.max_duration, 5.0);
  EXPECT_EQ(d.rules.steady_hold, 0.5);
}

TEST(StudyDescription, MissingBicycleFileIsAParameterError) {
  try {
    read_study_description(kStudyData / "missing_bicycle.json");
    ADD_FAILURE() << "no error";
  } catch (const ParameterError& error) {
    EXPECT_NE(std::string(error.what()).find("no_such_bicycle.txt"), std::string::npos) << error.what();
    EXPECT_EQ(error.kind(), ErrorKind::input);
  }
}

TEST(StudyDescription, UnreadableFilesAreRefusedNamingThePath) {
  const std::filesystem::path missing = kStudyData / "no_such_study.json";
  try {
    read_study_description(missing);
    ADD_FAILURE() << "no error";
  } catch (const StudyDescriptionError& error) {
    EXPECT_EQ(std::string(error.what()), missing.string() + ": no such file");
  }
  try {
    read_study_description(kStudyData);
    ADD_FAILURE() << "no error";
  } catch (const StudyDescriptionError& error) {
    EXPECT_EQ(std::string(error.what()).rfind(kStudyData.string() + ": ", 0), 0u) << error.what();
  }
  const std::filesystem::path large =
      std::filesystem::temp_directory_path() / ("whipple_large_study_" + std::to_string(::getpid()) + ".json");
  {
    std::ofstream out(large);
    out << "{}" << std::string((1 << 20) - 1, ' ');
  }
  try {
    read_study_description(large);
    ADD_FAILURE() << "no error";
  } catch (const StudyDescriptionError& error) {
    EXPECT_EQ(std::string(error.what()).rfind(large.string() + ": larger than 1 MiB", 0), 0u) << error.what();
  }
  std::filesystem::remove(large);
}

// ---------------------------------------------------------------------------------------
// Refusals: each names the source and the field, in one line

struct Refusal {
  const char* text;
  const char* field;  ///< "" for the document as a whole
  const char* rule;   ///< a part of the rule's wording
};

class StudyDescriptionRefusal : public ::testing::TestWithParam<Refusal> {};

TEST_P(StudyDescriptionRefusal, NamesTheField) {
  const Refusal& r = GetParam();
  const std::string message = refusal(r.text);
  ASSERT_FALSE(message.empty()) << "accepted: " << r.text;
  const std::string where = std::string(r.field).empty() ? "test.json: " : std::string("test.json: ") + r.field + ": ";
  EXPECT_EQ(message.rfind(where, 0), 0u) << message;
  EXPECT_NE(message.find(r.rule), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(
    studyDescription, StudyDescriptionRefusal,
    ::testing::Values(
        Refusal{R"({"grd": {}})", "grd",
                "unknown key; expected one of: bicycle, bicycles, accept_measured_inertia, vary"},
        Refusal{R"({"accept_measured_inertia": 1})", "accept_measured_inertia", "must be true or false, not number"},
        Refusal{R"({"outcome": {"safty": 1}})", "outcome.safty",
                "expected one of: safety, weave_tolerance, steady_rate, steady_hold"},
        Refusal{R"({"grid": {"sped": 1}})", "grid.sped",
                "expected one of: speed, lean, steer, lean_rate, steer_rate, yaw"},
        Refusal{R"({"start": {"v": 1}})", "start.v", "unknown key"},
        Refusal{R"({"boundary": {"speeds": 1, "push": "lean_rate", "steps": 3}})", "boundary.steps", "unknown key"},
        Refusal{R"({"max_duration": "10"})", "max_duration", "must be a number, not string"},
        Refusal{R"({"grid": {"speed": [1, 2, "3"]}})", "grid.speed[2]", "must be a number, not string"},
        Refusal{R"({"grid": {"speed": {"from": 1}}})", "grid.speed", "must be a number, an array of numbers or"},
        Refusal{R"({"grid": [1, 2]})", "grid", "must be an object, not array"},
        Refusal{R"({"bicycle": 3})", "bicycle", "must be a bicycle name"},
        Refusal{R"({"random": {"count": "many", "ranges": {"speed": [1, 2]}}})", "random.count", "must be a number"},
        Refusal{R"({"random": {"count": 10, "ranges": {"speed": [1, 2, 3]}}})", "random.ranges.speed",
                "must be an array [min, max]"},
        Refusal{R"({"grid": {"speed": "1:10"}})", "grid.speed", "'1:10' is not of the form START:STOP:STEP"},
        Refusal{R"({"grid": {"speed": "1:x:1"}})", "grid.speed", "STOP 'x' is not a finite number"},
        Refusal{R"({"grid": {"speed": "1:10:0"}})", "grid.speed", "the step 0 does not lead from 1 to 10"},
        Refusal{R"({"boundary": {"speeds": "10:1:0.5"}})", "boundary.speeds", "the step 0.5 does not lead"},
        Refusal{R"({"vary": {"parameter": "c", "values": "0:1:1e-8"}})", "vary.values", "more than 10,000,001 values"},
        Refusal{R"({"grid": {"lean": [0, 1.3]}})", "grid.lean[1]", "|lean| must be below fall_limit = 1.2"},
        Refusal{R"({"fall_limit": 0.5, "grid": {"lean": "-0.6:0.6:0.1"}})", "grid.lean[0]", "below fall_limit = 0.5"},
        Refusal{R"({"random": {"count": 5, "ranges": {"lean": [-1.3, 0]}}})", "random.ranges.lean[0]",
                "below fall_limit"},
        Refusal{R"({"start": {"lean": 1.3}})", "start.lean", "fall limit"},
        Refusal{R"({"grid": {"speed": 1}, "random": {"count": 5, "ranges": {"speed": [1, 2]}}})", "random",
                "a grid or a random sample, not both"},
        Refusal{R"({"bicycle": ["benchmark", "simplified", "benchmark"]})", "bicycle[2].name",
                "'benchmark' is already the name of bicycle[0]"},
        Refusal{R"({"outcome": {"steady_hold": 0}})", "outcome.steady_hold", "must be positive"},
        Refusal{R"({"outcome": {"steady_rate": -0.01}})", "outcome.steady_rate", "must be positive"},
        Refusal{R"({"outcome": {"safety": 0.5}})", "outcome.safety", "must be at least 1, not 0.5"},
        Refusal{R"({"outcome": {"weave_tolerance": 0.5}})", "outcome.weave_tolerance", "must be in (0, 0.1], not 0.5"},
        Refusal{R"({"boundary": {"speeds": 5, "scan": 0}})", "boundary.scan", "must be 1 to 10,000, not 0"},
        // A description of the fixed-duration rules is refused, saying why.
        Refusal{R"({"duration": 5})", "duration",
                "fixed-duration outcome rules, which are gone: a run now goes on until its outcome is decided, up to "
                "max_duration"},
        Refusal{R"({"outcome": {"hold": 1}})", "outcome.hold", "fixed-duration outcome rules, which are gone"},
        Refusal{R"({"outcome": {"lean": 0.01}})", "outcome.lean", "fixed-duration outcome rules, which are gone"},
        Refusal{R"({"rtol": 1})", "rtol", "must lie in [1e-14, 0.1]"},
        Refusal{R"({"atol": 0})", "atol", "must be positive"},
        Refusal{R"({"max_duration": -1})", "max_duration", "must be positive"},
        Refusal{R"({"max_duration": 1e6, "output_step": 0.01})", "output_step", "more than 1e7 samples"},
        Refusal{R"({"fall_limit": 2})", "fall_limit", "must lie in (0, pi/2)"},
        Refusal{R"({"max_steps": 0})", "max_steps", "must be at least 1"},
        Refusal{R"({"max_steps": 1.5})", "max_steps", "must be a whole number, not 1.5"},
        Refusal{R"({"max_steps": 1e30})", "max_steps", "must lie in ["},
        Refusal{R"({"integrator": "rk4"})", "integrator", "'rk4' is not 'erk' or 'ida'"},
        Refusal{R"({"boundary": {"speeds": 5, "max": 1, "tolerance": 1}})", "boundary.tolerance",
                "must be in [1e-12 max, max) with max = 1"},
        Refusal{R"({"boundary": {"speeds": 5, "max": 4, "tolerance": 1e-20}})", "boundary.tolerance",
                "must be in [1e-12 max"},
        Refusal{R"({"boundary": {"speeds": 5, "max": 0}})", "boundary.max", "must be positive"},
        Refusal{R"({"boundary": {"push": "lean", "speeds": 5, "max": 1.5}})", "boundary.max", "below fall_limit"},
        Refusal{R"({"boundary": {"push": "speed", "speeds": 5}})", "boundary.push",
                "'speed' is not one of lean, steer, lean_rate, steer_rate"},
        Refusal{R"({"boundary": {"push": "kick", "speeds": 5}})", "boundary.push", "'kick' is not one of"},
        Refusal{R"({"boundary": {"push": "lean"}})", "boundary.speeds", "missing"},
        Refusal{R"({"boundary": {"speeds": []}})", "boundary.speeds", "has no values"},
        Refusal{R"({"random": {"count": 0, "ranges": {"speed": [1, 2]}}})", "random.count", "must be at least 1"},
        Refusal{R"({"random": {"ranges": {"speed": [1, 2]}}})", "random.count", "missing"},
        Refusal{R"({"random": {"count": 3, "ranges": {}}})", "random.ranges", "has no quantities"},
        Refusal{R"({"random": {"seed": -1, "count": 3, "ranges": {"speed": [1, 2]}}})", "random.seed",
                "must not be negative"},
        Refusal{R"({"random": {"count": 3, "ranges": {"speed": [2, 1]}}})", "random.ranges.speed",
                "min must not exceed max"},
        Refusal{R"({"random": {"count": 3, "ranges": {"speed": [-1e308, 1e308]}}})", "random.ranges.speed",
                "wider than"},
        Refusal{R"({"grid": {}})", "grid", "has no axes"},
        Refusal{R"({"grid": {"speed": []}})", "grid.speed", "has no values"},
        Refusal{R"({"grid": {"speed": "0:1:1e-6", "lean_rate": "0:1:0.01"}})", "grid", "more than 100,000,000 runs"},
        Refusal{R"({"bicycle": []})", "bicycle", "needs at least one bicycle"},
        Refusal{R"({"bicycle": "benchmrk"})", "bicycle",
                "'benchmrk' is not a bicycle: expected 'benchmark', 'simplified', a measured bicycle"},
        Refusal{R"({"bicycle": ["benchmark", {"parameters": {}}]})", "bicycle[1].name",
                "an inline bicycle needs a name"},
        Refusal{R"({"bicycle": "benchmark", "bicycles": ["simplified"]})", "bicycles", "not both"},
        Refusal{R"({"bicycle": ["benchmark", "simplified"], "vary": {"parameter": "c", "values": 1}})", "vary",
                "varies one bicycle; the description has 2"},
        Refusal{R"({"vary": {"parameter": "trail", "values": 1}})", "vary.parameter",
                "'trail' is not a parameter; expected one of: w, c, lam"},
        Refusal{R"({"vary": {"parameter": "c", "values": [0.1, 0.2, 0.1]}})", "vary.values[2]",
                "repeats the value 0.1"},
        Refusal{R"({"vary": {"parameter": "c", "values": []}})", "vary.values", "has no values"},
        Refusal{R"({"vary": {"parameter": "c", "values": "0:1:1e-5"}})", "vary.values", "more than 10,000 bicycles"},
        Refusal{R"({"grid": {"speed": 1, "speed": 2}})", "grid.speed", "repeated key"},
        Refusal{R"({"max_duration": 5, "start": {}, "max_duration": 6})", "max_duration", "repeated key"},
        Refusal{R"({"grid": {"speed": [1, 1e999]}})", "grid.speed[1]", "number outside the range of a double"},
        Refusal{R"({"bicycle": [{"name": "a", "parameters": {"w": 1e999}}]})", "bicycle[0].parameters.w",
                "outside the range"},
        Refusal{R"({"max_duration": })", "", "not valid JSON: [json.exception.parse_error"},
        Refusal{"{\"max_duration\": 10", "", "not valid JSON: "}, Refusal{"", "", "not valid JSON: "},
        Refusal{R"([1, 2])", "", "the description must be a JSON object, not array"}));

TEST(StudyDescription, InlineBicycleErrorsNameTheDescription) {
  try {
    parse(R"({"bicycle": [{"name": "a", "parameters": {"w": 1}}]})");
    ADD_FAILURE() << "no error";
  } catch (const ParameterError& error) {
    EXPECT_EQ(error.source(), "test.json: bicycle[0]");
    EXPECT_EQ(error.rule(), ParameterRule::missing_field);
  }
}

// ---------------------------------------------------------------------------------------
// validate() of descriptions built in code

TEST(StudyDescription, ValidateNamesTheFieldOfBuiltDescriptions) {
  StudyDescription d;
  EXPECT_EQ(validation_refusal(d), "built: bicycle: needs at least one bicycle");
  d.bicycles = {benchmark_bicycle()};
  EXPECT_EQ(validation_refusal(d), "");
  d.grid = {GridAxis{StartQuantity::speed, {1, 2, std::nan("")}}};
  EXPECT_EQ(validation_refusal(d), "built: grid.speed[2]: not a finite number");
  d.grid = {GridAxis{StartQuantity::speed, {1}}, GridAxis{StartQuantity::speed, {2}}};
  EXPECT_EQ(validation_refusal(d), "built: grid.speed: repeats a quantity");
  d.grid.clear();
  d.start.phi_dot = std::numeric_limits<double>::infinity();
  EXPECT_EQ(validation_refusal(d), "built: start.lean_rate: not a finite number");
  d.start.phi_dot = 0;
  d.bicycles.front().name = "two\nlines";
  EXPECT_EQ(validation_refusal(d), "built: bicycle[0].name: must be UTF-8 text without control characters");
  d.bicycles.front().name = "";
  EXPECT_EQ(validation_refusal(d), "built: bicycle[0].name: must not be empty");
  d.bicycles.front() = benchmark_bicycle();
  d.bicycles.front().values.w = -1;
  EXPECT_EQ(validation_refusal(d).rfind("built: bicycle[0]: w: ", 0), 0u) << validation_refusal(d);
  d.bicycles.front() = benchmark_bicycle();
  d.boundary = BoundarySearch{.push = StartQuantity::yaw, .speeds = {1}};
  EXPECT_EQ(validation_refusal(d), "built: boundary.push: must be one of lean, steer, lean_rate, steer_rate, not yaw");
  d.boundary->push = StartQuantity::steer;
  EXPECT_EQ(validation_refusal(d), "");
}

TEST(StudyDescription, RunCountsDoNotOverflow) {
  StudyDescription d;
  d.bicycles = {benchmark_bicycle(), simplified_benchmark_bicycle()};
  const std::vector<double> values(1000, 1.0);
  for (int i = 0; i < 7; ++i) d.grid.push_back({StartQuantity::speed, values});
  EXPECT_EQ(d.run_count(), std::numeric_limits<long>::max());
  d.grid.clear();
  for (StartQuantity q : {StartQuantity::speed, StartQuantity::lean_rate, StartQuantity::steer_rate}) {
    std::vector<double> axis(1000);
    for (std::size_t i = 0; i < axis.size(); ++i) axis[i] = 0.001 * static_cast<double>(i);
    d.grid.push_back({q, axis});
  }
  EXPECT_EQ(d.run_count(), 2'000'000'000L);
  EXPECT_EQ(validation_refusal(d), "built: grid: gives more than 100,000,000 runs (bicycles times starts)");
  d.grid.clear();
  d.random =
      RandomSample{.seed = 1, .count = std::numeric_limits<long>::max(), .ranges = {{StartQuantity::speed, 1, 2}}};
  EXPECT_EQ(d.run_count(), std::numeric_limits<long>::max());
  EXPECT_EQ(validation_refusal(d).rfind("built: random.count: ", 0), 0u);
  d.random->count = -5;
  EXPECT_EQ(d.run_count(), 0);
  d.random.reset();
  d.boundary = BoundarySearch{.speeds = {1, 2, 3}};
  EXPECT_EQ(d.boundary_count(), 6);
}

}  // namespace
}  // namespace whipple::study
