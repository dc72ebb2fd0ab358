// For any bicycle: the numerical linearization of the nonlinear model agrees with
// Appendix A for random perturbations of the benchmark and for every measured bicycle that
// loads, and a single wrong sign in one of the two models is detected.
#include <gtest/gtest.h>

#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "linearization_expect.hpp"
#include "reference_data.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/core/parameter_error.hpp"
#include "whipple/core/parameter_fields.hpp"
#include "whipple/core/validate_parameters.hpp"
#include "whipple/nonlinear/model_errors.hpp"
#include "whipple/validation/linearization_check.hpp"

namespace whipple {
namespace {

constexpr int kRandomBicycles = 24;    // at least 20 are required
constexpr double kPerturbation = 0.3;  // each parameter within +-30 % of the benchmark's
constexpr unsigned kSeed = 20071955;   // fixed: the same bicycles on every run

/// v = 0, 1, ..., 10 m/s, the speeds of Table 2.
std::vector<double> speeds() {
  std::vector<double> v;
  for (int i = 0; i <= 10; ++i) v.push_back(i);
  return v;
}

/// The benchmark with each of its 25 design parameters (not g) scaled by a factor in
/// [0.7, 1.3], drawn again until the set passes validate (inertias physically possible).
std::vector<ParameterSet> random_bicycles() {
  std::mt19937_64 random(kSeed);
  std::uniform_real_distribution<double> factor(1.0 - kPerturbation, 1.0 + kPerturbation);
  const BicycleParameters benchmark = benchmark_bicycle().values;
  std::vector<ParameterSet> bicycles;
  while (static_cast<int>(bicycles.size()) < kRandomBicycles) {
    BicycleParameters p = benchmark;
    for (const ParameterField& field : kParameterFields) {
      if (field.member != &BicycleParameters::g) p.*field.member *= factor(random);
    }
    const std::string name = "random" + std::to_string(bicycles.size());
    try {
      validate(p, name);
    } catch (const ParameterError&) {
      continue;  // an impossible inertia: draw again
    }
    bicycles.push_back({name, p, {}});
  }
  return bicycles;
}

bool has_wheels(const BicycleParameters& p) { return p.rR > 0.0 && p.rF > 0.0; }

/// The random bicycles, then every bicycle of data/bicycles that loads and has wheels (the
/// two-mass skate's zero radii are refused by the nonlinear model: see the test below).
std::vector<ParameterSet> checked_bicycles() {
  std::vector<ParameterSet> bicycles = random_bicycles();
  for (const ParameterSet& bicycle : test::test_bicycles().loaded) {
    if (has_wheels(bicycle.values)) bicycles.push_back(bicycle);
  }
  return bicycles;
}

void expect_agreement(const ParameterSet& bicycle, DifferentiationMethod method) {
  test::expect_agreement(bicycle.name, validation::check_linearization(bicycle.values, speeds(), method), method);
}

class LinearizationOfBicycle : public ::testing::TestWithParam<ParameterSet> {};

TEST_P(LinearizationOfBicycle, AutomaticDifferentiationAgreesToTwelveDigits) {
  expect_agreement(GetParam(), DifferentiationMethod::automatic);
}

TEST_P(LinearizationOfBicycle, FiniteDifferencesAgreeToEightDigits) {
  expect_agreement(GetParam(), DifferentiationMethod::finite_differences);
}

INSTANTIATE_TEST_SUITE_P(Bicycles, LinearizationOfBicycle, ::testing::ValuesIn(checked_bicycles()), test::bicycle_name);

TEST(LinearizationOfBicycle, ABicycleWithoutWheelsIsRefusedByTheNonlinearModel) {
  int refused = 0;
  for (const ParameterSet& bicycle : test::test_bicycles().loaded) {
    if (has_wheels(bicycle.values)) continue;
    EXPECT_THROW(numerical_linearization(bicycle.values, speeds(), DifferentiationMethod::automatic),
                 NonlinearModelError)
        << bicycle.name;
    ++refused;
  }
  EXPECT_EQ(refused, 1);  // TmsBenchmark, the two-mass skate
}

TEST(LinearizationOfBicycle, RandomBicyclesAreDistinctAndValid) {
  const std::vector<ParameterSet> bicycles = random_bicycles();
  ASSERT_GE(bicycles.size(), 20u);
  for (std::size_t i = 1; i < bicycles.size(); ++i) EXPECT_FALSE(bicycles[i].values == bicycles[0].values);
}

/// Test-only mutations: one parameter's sign flipped in the parameters fed to the nonlinear
/// model only, as a wrong sign in one model's code would do. Each must cost the agreement
/// far more than the thresholds allow, by either method. (Only parameters whose negative is
/// still a valid bicycle: masses, radii and inertias cannot be negated.)
struct Mutation {
  std::string name;
  double BicycleParameters::*member;
};

class LinearizationMutation : public ::testing::TestWithParam<Mutation> {};

TEST_P(LinearizationMutation, IsDetected) {
  const BicycleParameters original = benchmark_bicycle().values;
  BicycleParameters mutated = original;
  mutated.*GetParam().member = -(original.*GetParam().member);
  const LinearModel analytic = linear_model(original);
  for (const DifferentiationMethod method :
       {DifferentiationMethod::automatic, DifferentiationMethod::finite_differences}) {
    const NumericalLinearization numerical = numerical_linearization(mutated, speeds(), method);
    const validation::LinearizationDigits found = validation::compare_with_analytic(numerical, analytic, original.g);
    EXPECT_LT(found.min(), test::required_digits(method)) << GetParam().name << " negated went unnoticed";
    std::cout << "[ mutation ] " << GetParam().name << " negated"
              << " (" << test::method_name(method) << "): least digits " << found.min() << "\n";
  }
}

INSTANTIATE_TEST_SUITE_P(
    SignFlips, LinearizationMutation,
    ::testing::Values(Mutation{"IBxz", &BicycleParameters::IBxz}, Mutation{"IHxz", &BicycleParameters::IHxz},
                      Mutation{"c", &BicycleParameters::c}, Mutation{"lambda", &BicycleParameters::lambda},
                      Mutation{"xB", &BicycleParameters::xB}, Mutation{"xH", &BicycleParameters::xH}),
    [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace whipple
