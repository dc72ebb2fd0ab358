// First-order uncertainties: the exact derivatives (ceres::Jet through Appendix A and the
// implicit-function theorem) against central finite differences of the critical speeds and
// eigenvalues themselves, on every measured bicycle; zero sigmas give zero uncertainty.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <iostream>
#include <string>
#include <vector>

#include "reference_data.hpp"
#include "whipple/common/error.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/core/parameter_fields.hpp"
#include "whipple/linear/critical_speeds.hpp"
#include "whipple/linear/eigen_analysis.hpp"
#include "whipple/linear/linear_model.hpp"
#include "whipple/uncertainty/first_order.hpp"

namespace whipple::uncertainty {
namespace {

// The step of parameter i's central difference: 1e-5 of its size (or of 1e-3 for a zero
// parameter): truncation ~h^2 times the third derivative and rounding ~eps |y| / h (the
// quantities are converged to a few ulps but enter with condition numbers up to ~1e3): a few
// parts in 1e9 of the largest term, as measured (worst 7e-9).
double step(double p) { return 1e-5 * std::max(std::abs(p), 1e-3); }

// Central difference of y(p) in parameter i.
template <class F>
double central_difference(const BicycleParameters& p, std::size_t i, F&& y) {
  BicycleParameters plus = p, minus = p;
  const double h = step(p.*kParameterFields[i].member);
  plus.*kParameterFields[i].member += h;
  minus.*kParameterFields[i].member -= h;
  return (y(plus) - y(minus)) / (2.0 * h);
}

// Compares a gradient with finite differences of y; the tolerance is relative to the largest
// term |dy/dp_i| * max(|p_i|, 1e-3) (what a relative perturbation of each parameter moves y
// by): 1e-6 of it is 140 times the worst measured difference, far below a wrong term.
template <class F>
void expect_gradient(const ParameterSet& set, const ParameterGradient& gradient, F&& y, const std::string& what) {
  double scale = 0.0;
  for (std::size_t i = 0; i < kParameterCount; ++i)
    scale = std::max(scale, std::abs(gradient[i]) * std::max(std::abs(set.values.*kParameterFields[i].member), 1e-3));
  double worst = 0.0;
  for (std::size_t i = 0; i < kParameterCount; ++i) {
    const double reference = central_difference(set.values, i, y);
    if (scale == 0.0) {  // a quantity no parameter moves (Im of a real root): nor may a difference
      EXPECT_EQ(reference, 0.0) << set.name << " " << what << " d/d" << kParameterFields[i].name;
      continue;
    }
    const double size = std::max(std::abs(set.values.*kParameterFields[i].member), 1e-3);
    const double error = std::abs(gradient[i] - reference) * size / scale;
    worst = std::max(worst, error);
    EXPECT_LE(error, 1e-6) << set.name << " " << what << " d/d" << kParameterFields[i].name << ": exact " << gradient[i]
                           << ", finite difference " << reference;
  }
  if (scale == 0.0) {
    std::cout << set.name << " " << what << ": no parameter moves it, nor any finite difference\n";
    return;
  }
  std::cout << set.name << " " << what << ": derivatives agree with finite differences to "
            << -std::log10(std::max(worst, 1e-17)) << " digits (of the largest term)\n";
}

class FirstOrderBicycle : public ::testing::TestWithParam<ParameterSet> {};

TEST_P(FirstOrderBicycle, CriticalSpeedDerivativesMatchFiniteDifferences) {
  const ParameterSet& set = GetParam();
  const CriticalSpeedUncertainty u = critical_speed_uncertainty(set);
  const auto speeds = [](const BicycleParameters& p) { return critical_speeds(linear_model(p), p.g); };
  const CriticalSpeeds nominal = speeds(set.values);
  // Each quantity exists exactly where critical_speeds finds it, with the same value.
  ASSERT_EQ(u.v_d.has_value(), nominal.v_d.has_value());
  ASSERT_EQ(u.v_w.has_value(), nominal.v_w.has_value());
  ASSERT_EQ(u.v_c.has_value(), nominal.v_c.has_value());
  if (u.v_c) {
    EXPECT_EQ(u.v_c->value, *nominal.v_c);
    expect_gradient(
        set, u.v_c->gradient, [&](const BicycleParameters& p) { return *speeds(p).v_c; }, "v_c");
  }
  if (u.v_w) {
    EXPECT_EQ(u.v_w->value, *nominal.v_w);
    expect_gradient(
        set, u.v_w->gradient, [&](const BicycleParameters& p) { return *speeds(p).v_w; }, "v_w");
    expect_gradient(
        set, u.omega_w->gradient, [&](const BicycleParameters& p) { return *speeds(p).omega_w; }, "omega_w");
  }
  if (u.v_d) {
    EXPECT_EQ(u.v_d->value, *nominal.v_d);
    expect_gradient(
        set, u.v_d->gradient, [&](const BicycleParameters& p) { return *speeds(p).v_d; }, "v_d");
    expect_gradient(
        set, u.lambda_d->gradient, [&](const BicycleParameters& p) { return *speeds(p).lambda_d; }, "lambda_d");
  }
}

TEST_P(FirstOrderBicycle, EigenvalueDerivativesMatchFiniteDifferences) {
  const ParameterSet& set = GetParam();
  // Speeds away from the double roots (v_d, and the measured bicycles' low-speed merges),
  // where each root is simple and its slot the same at the perturbed parameters.
  const std::vector<double> speeds{3.0, 7.5};
  const std::vector<EigenUncertaintyAnalysis> sweep = eigen_uncertainty(set, speeds);
  ASSERT_EQ(sweep.size(), speeds.size());
  for (std::size_t s = 0; s < speeds.size(); ++s) {
    for (std::size_t slot = 0; slot < 4; ++slot) {
      const auto root = [&](const BicycleParameters& p) {
        return eigen_sweep(linear_model(p), std::vector<double>{speeds[s]}, p.g)[0].pairs[slot].value;
      };
      const std::string what = "lambda" + std::to_string(slot + 1) + " at " + std::to_string(speeds[s]) + " m/s";
      EXPECT_EQ(sweep[s].pairs[slot].value, root(set.values));
      expect_gradient(
          set, sweep[s].pairs[slot].d_real, [&](const BicycleParameters& p) { return root(p).real(); }, "Re " + what);
      expect_gradient(
          set, sweep[s].pairs[slot].d_imag, [&](const BicycleParameters& p) { return root(p).imag(); }, "Im " + what);
    }
  }
}

// The measured bicycles with sigmas, and the benchmark (whose file gives sigma 0).
std::vector<ParameterSet> bicycles() {
  std::vector<ParameterSet> out;
  for (const char* name : {"FisherBenchmark", "PistaBenchmark", "Balanceassistv1Benchmark", "BrowserBenchmark",
                           "YellowBenchmark", "BenchmarkBenchmark"})
    out.push_back(test::test_bicycle(name));
  return out;
}

INSTANTIATE_TEST_SUITE_P(Measured, FirstOrderBicycle, ::testing::ValuesIn(bicycles()), test::bicycle_name);

TEST(FirstOrder, ZeroOrUnknownSigmasGiveZeroUncertainty) {
  // BenchmarkBenchmark.txt gives every sigma as 0; the built-in benchmark gives none (unknown
  // counts as 0). Either way every propagated sigma is exactly 0.
  for (const ParameterSet& set : {test::test_bicycle("BenchmarkBenchmark"), benchmark_bicycle()}) {
    const CriticalSpeedUncertainty u = critical_speed_uncertainty(set);
    for (const auto* x : {&u.v_d, &u.v_w, &u.v_c, &u.lambda_d, &u.omega_w}) {
      ASSERT_TRUE(x->has_value()) << set.name;
      EXPECT_EQ((*x)->sigma, 0.0) << set.name;
    }
    for (const EigenUncertaintyAnalysis& a : eigen_uncertainty(set, std::vector<double>{1.0, 5.0})) {
      for (const EigenvalueUncertainty& e : a.pairs) {
        EXPECT_EQ(e.sigma_real, 0.0);
        EXPECT_EQ(e.sigma_imag, 0.0);
      }
    }
  }
}

TEST(FirstOrder, StandardUncertaintyIsTheRootSumOfSquares) {
  // sigma_y^2 = sum (g_i sigma_i)^2 (GUM 5.1.2): with sigmas 3 on w and 4 on c and unit
  // derivatives, 5 exactly (3-4-5); other fields contribute nothing without a sigma.
  ParameterSet set = benchmark_bicycle();
  set.set_uncertainty(&BicycleParameters::w, 3.0);
  set.set_uncertainty(&BicycleParameters::c, 4.0);
  ParameterGradient gradient;
  gradient.fill(1.0);
  EXPECT_EQ(standard_uncertainty(gradient, set), 5.0);
}

TEST(FirstOrder, TheDoubleRootAtVdHasNoFirstOrderUncertainty) {
  // At v_d two roots coincide at lambda_d: dP/ds = 0 there and no expansion exists, so their
  // sigmas are infinite; the other two roots are simple and keep finite ones.
  for (const char* name : {"FisherBenchmark", "PistaBenchmark", "BenchmarkBenchmark"}) {
    const ParameterSet& set = test::test_bicycle(name);
    const CriticalSpeeds speeds = critical_speeds(linear_model(set.values), set.values.g);
    const EigenUncertaintyAnalysis a = eigen_uncertainty(set, std::vector<double>{*speeds.v_d})[0];
    int infinite = 0;
    for (const EigenvalueUncertainty& e : a.pairs) {
      // the double root splits by ~sqrt(eps) relative; 1e-6 of |lambda_d| bounds that
      const bool at_double_root = std::abs(e.value - *speeds.lambda_d) <= 1e-6 * std::abs(*speeds.lambda_d);
      EXPECT_EQ(std::isinf(e.sigma_real), at_double_root) << name << " " << e.value;
      infinite += std::isinf(e.sigma_real) ? 1 : 0;
    }
    EXPECT_EQ(infinite, 2) << name;
  }
}

TEST(FirstOrder, ASigmaWhereAppendixABranchesIsRefused) {
  // The two-mass skate has wheels of zero radius, where (A 18) sets S = 0: its values have
  // no derivative by rR, so a sigma on rR is refused by name; without one it propagates 0.
  ParameterSet skate = test::test_bicycle("TmsBenchmark");
  EXPECT_EQ(critical_speed_uncertainty(skate).v_c.has_value(),
            critical_speeds(linear_model(skate.values), skate.values.g).v_c.has_value());
  skate.set_uncertainty(&BicycleParameters::rR, 0.01);
  try {
    critical_speed_uncertainty(skate);
    ADD_FAILURE() << "a sigma on the zero radius rR was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("TmsBenchmark: rR, IRyy: no first-order uncertainty"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(eigen_uncertainty(skate, std::vector<double>{1.0}), InputError);
}

TEST(FirstOrder, EigenvaluesOfARealPairHaveNoImaginaryUncertainty) {
  // At v = 0 the roots are +-sqrt of the eigenvalues of the symmetric-definite pencil
  // (g K0, -M), all real: Im and its derivatives vanish, Re's do not.
  const std::vector<EigenUncertaintyAnalysis> sweep =
      eigen_uncertainty(test::test_bicycle("FisherBenchmark"), std::vector<double>{0.0});
  for (const EigenvalueUncertainty& e : sweep[0].pairs) {
    ASSERT_EQ(e.value.imag(), 0.0) << e.value;
    EXPECT_EQ(e.sigma_imag, 0.0) << e.value;
    EXPECT_GT(e.sigma_real, 0.0) << e.value;
  }
}

}  // namespace
}  // namespace whipple::uncertainty
