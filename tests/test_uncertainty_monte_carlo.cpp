// Monte Carlo propagation: against the first-order propagation on a bicycle with small sigmas
// (agreement within the Monte Carlo error), the same numbers for any number of threads, the
// rejected sets counted by rule, the draws and the statistics, the interrupt.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference_data.hpp"
#include "whipple/common/error.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/core/parameter_fields.hpp"
#include "whipple/uncertainty/first_order.hpp"
#include "whipple/uncertainty/monte_carlo.hpp"

namespace whipple::uncertainty {
namespace {

// Fisher with its sigmas divided by 100: small enough that the critical speeds and
// eigenvalues are linear in the parameters over the draws (second-order terms ~1e-3 of
// sigma, far below the Monte Carlo error), and that no draw breaks the triangle inequality
// of the front frame's moments, which Fisher meets by only about a quarter of its own sigma
// (with sigmas / 10 about 0.4 % of the draws break it).
ParameterSet small_sigma_fisher() {
  ParameterSet set = test::test_bicycle("FisherBenchmark");
  for (auto& sigma : set.uncertainties)
    if (sigma) *sigma *= 0.01;
  return set;
}

// A Monte Carlo estimate of a linear quantity with standard deviation sigma from n draws has
// standard errors sigma / sqrt(n) (mean) and sigma / sqrt(2 (n - 1)) (standard deviation);
// 4 of them bound the estimate but once in ~16000 (the draws are seeded: a seed that passes
// passes for ever).
void expect_agreement(const SampleStatistics& mc, double value, double sigma, const std::string& what) {
  const double n = static_cast<double>(mc.count);
  EXPECT_NEAR(mc.mean, value, 4.0 * sigma / std::sqrt(n)) << what;
  EXPECT_NEAR(mc.standard_deviation, sigma, 4.0 * sigma / std::sqrt(2.0 * (n - 1.0))) << what;
  // The 95 % interval of a Gaussian: mean -+ 1.96 sigma; a 2.5 % quantile's standard error
  // is sqrt(p (1 - p) / n) / density = 2.67 sigma / sqrt(n) (the density there: 0.0584 / sigma).
  EXPECT_NEAR(mc.low, value - 1.959964 * sigma, 4.0 * 2.67 * sigma / std::sqrt(n)) << what;
  EXPECT_NEAR(mc.high, value + 1.959964 * sigma, 4.0 * 2.67 * sigma / std::sqrt(n)) << what;
  std::cout << what << ": first order " << value << " +/- " << sigma << ", Monte Carlo " << mc.mean << " +/- "
            << mc.standard_deviation << " (" << mc.count << " sets)\n";
}

TEST(MonteCarlo, AgreesWithFirstOrderForSmallSigmas) {
  const ParameterSet set = small_sigma_fisher();
  MonteCarloOptions options;
  options.samples = 4000;
  options.seed = 2007;
  options.threads = 2;
  options.speeds = {5.0};
  const MonteCarloResult mc = monte_carlo(set, options);
  EXPECT_EQ(mc.rejected, 0);
  ASSERT_EQ(mc.accepted, options.samples);
  const CriticalSpeedUncertainty first = critical_speed_uncertainty(set);
  ASSERT_TRUE(first.v_d && first.v_w && first.v_c);
  expect_agreement(mc.v_d, first.v_d->value, first.v_d->sigma, "v_d");
  expect_agreement(mc.v_w, first.v_w->value, first.v_w->sigma, "v_w");
  expect_agreement(mc.v_c, first.v_c->value, first.v_c->sigma, "v_c");
  const EigenUncertaintyAnalysis eigen = eigen_uncertainty(set, options.speeds)[0];
  for (std::size_t slot = 0; slot < 4; ++slot) {
    const EigenvalueUncertainty& e = eigen.pairs[slot];
    const std::string name = "lambda" + std::to_string(slot + 1) + " at 5 m/s";
    expect_agreement(mc.eigenvalues[0][slot].real, e.value.real(), e.sigma_real, "Re " + name);
    if (e.sigma_imag > 0.0) expect_agreement(mc.eigenvalues[0][slot].imag, e.value.imag(), e.sigma_imag, "Im " + name);
    EXPECT_EQ(mc.eigenvalues[0][slot].modes[static_cast<std::size_t>(e.mode)], mc.accepted) << name;
  }
}

bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

void expect_same(const SampleStatistics& a, const SampleStatistics& b, const std::string& what) {
  EXPECT_EQ(a.count, b.count) << what;
  EXPECT_TRUE(same(a.mean, b.mean) && same(a.standard_deviation, b.standard_deviation) && same(a.low, b.low) &&
              same(a.high, b.high))
      << what;
}

TEST(MonteCarlo, SameSeedSameNumbersForAnyNumberOfThreads) {
  MonteCarloOptions options;
  options.samples = 300;
  options.seed = 42;
  options.speeds = {0.5, 2.0, 5.0};
  std::vector<MonteCarloResult> results;
  for (int threads : {1, 2, 3}) {
    options.threads = threads;
    results.push_back(monte_carlo(test::test_bicycle("PistaBenchmark"), options));
  }
  for (std::size_t r = 1; r < results.size(); ++r) {
    const MonteCarloResult &a = results[0], &b = results[r];
    EXPECT_EQ(a.accepted, b.accepted);
    EXPECT_EQ(a.rejections, b.rejections);
    expect_same(a.v_d, b.v_d, "v_d");
    expect_same(a.v_w, b.v_w, "v_w");
    expect_same(a.v_c, b.v_c, "v_c");
    for (std::size_t s = 0; s < options.speeds.size(); ++s)
      for (std::size_t slot = 0; slot < 4; ++slot) {
        expect_same(a.eigenvalues[s][slot].real, b.eigenvalues[s][slot].real, "Re");
        expect_same(a.eigenvalues[s][slot].imag, b.eigenvalues[s][slot].imag, "Im");
        EXPECT_EQ(a.eigenvalues[s][slot].modes, b.eigenvalues[s][slot].modes);
      }
  }
  options.seed = 43;  // another seed draws other sets
  EXPECT_FALSE(same(monte_carlo(test::test_bicycle("PistaBenchmark"), options).v_w.mean, results[0].v_w.mean));
}

TEST(MonteCarlo, AnInterruptStopsTheDrawsAndOneThatNeverAsksChangesNothing) {
  MonteCarloOptions options;
  options.samples = 200;
  options.threads = 2;
  const MonteCarloResult plain = monte_carlo(test::test_bicycle("PistaBenchmark"), options);
  options.interrupt = [] { return false; };
  const MonteCarloResult asked = monte_carlo(test::test_bicycle("PistaBenchmark"), options);
  EXPECT_EQ(asked.accepted, plain.accepted);
  expect_same(asked.v_w, plain.v_w, "v_w");

  // Four million sets would take minutes: the first answer true ends the run within a set.
  options.samples = 4000000;
  options.interrupt = [] { return true; };
  try {
    monte_carlo(test::test_bicycle("PistaBenchmark"), options);
    ADD_FAILURE() << "not interrupted";
  } catch (const MonteCarloInterrupted& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind("Monte Carlo interrupted after ", 0), 0u) << message;
    EXPECT_TRUE(message.ends_with(" of 4000000 parameter sets")) << message;
  }
  options.interrupt = []() -> bool { throw std::runtime_error("from the poll"); };
  EXPECT_THROW(monte_carlo(test::test_bicycle("PistaBenchmark"), options), std::runtime_error);
}

// Monte Carlo on two threads of the benchmark with a sigma on one field alone.
MonteCarloResult benchmark_with_sigma(double BicycleParameters::*member, double sigma, long samples,
                                      std::vector<double> speeds = {}) {
  ParameterSet set = benchmark_bicycle();
  set.set_uncertainty(member, sigma);
  MonteCarloOptions options;
  options.samples = samples;
  options.threads = 2;
  options.speeds = std::move(speeds);
  return monte_carlo(set, options);
}

TEST(MonteCarlo, ImpossibleSetsAreRejectedAndCountedByRule) {
  // mR = 2 kg with sigma 4 kg: a draw is negative with probability Phi(-0.5) = 0.30854; of
  // 2000 draws the count is binomial, within 4 of its standard deviations (~82) of 617.
  const MonteCarloResult mc = benchmark_with_sigma(&BicycleParameters::mR, 4.0, 2000);
  const double expected = 0.30854 * 2000, spread = std::sqrt(2000 * 0.30854 * (1 - 0.30854));
  EXPECT_NEAR(static_cast<double>(mc.rejected), expected, 4.0 * spread);
  EXPECT_EQ(mc.failed, 0);
  EXPECT_EQ(mc.accepted + mc.rejected, mc.samples);
  ASSERT_EQ(mc.rejections.size(), 1u);
  EXPECT_EQ(mc.rejections.begin()->first, std::string(describe(ParameterRule::negative_mass)));
  EXPECT_EQ(mc.v_w.count, mc.accepted);  // every accepted benchmark variant has a weave speed
}

TEST(MonteCarlo, SetsThatCannotBeAnalysedAreCountedNotFatal) {
  // mB = 85 kg with sigma 1e200 kg: half the draws are negative (rejected), the rest finite
  // but so large that (6.5)'s products overflow: each such set counted as failed, with the
  // first one's message, and the run completes.
  const MonteCarloResult mc = benchmark_with_sigma(&BicycleParameters::mB, 1e200, 40, {3.0});
  EXPECT_GT(mc.rejected, 0);
  EXPECT_GT(mc.failed, 0);
  EXPECT_EQ(mc.accepted + mc.rejected + mc.failed, mc.samples);
  EXPECT_FALSE(mc.first_failure.empty());
  EXPECT_EQ(mc.v_w.count, mc.accepted);
}

TEST(MonteCarlo, DrawsAreGaussianAroundTheNominalValues) {
  // 20000 draws of Fisher's w (sigma 0.002 m): mean and standard deviation within 4 standard
  // errors; fields without a sigma are never moved.
  ParameterSet set = test::test_bicycle("FisherBenchmark");
  set.set_uncertainty(&BicycleParameters::c, std::nullopt);
  const double w = set.values.w, sigma = *set.uncertainty(&BicycleParameters::w);
  std::vector<double> draws;
  for (long i = 0; i < 20000; ++i) {
    const BicycleParameters p = draw_parameters(set, 7, i);
    EXPECT_EQ(p.c, set.values.c);
    draws.push_back(p.w);
  }
  const SampleStatistics s = statistics(draws);
  EXPECT_NEAR(s.mean, w, 4.0 * sigma / std::sqrt(20000.0));
  EXPECT_NEAR(s.standard_deviation, sigma, 4.0 * sigma / std::sqrt(2.0 * 19999.0));
  // One stream per (seed, index): the same draw again, another for the next index.
  EXPECT_EQ(draw_parameters(set, 7, 5), draw_parameters(set, 7, 5));
  EXPECT_NE(draw_parameters(set, 7, 5).w, draw_parameters(set, 7, 6).w);
  EXPECT_NE(draw_parameters(set, 7, 5).w, draw_parameters(set, 8, 5).w);
}

TEST(MonteCarlo, StatisticsAreNumpysForASmallSample) {
  // numpy.mean, numpy.std(ddof=1), numpy.quantile(x, [0.025, 0.975]) of 10, 9, ..., 1:
  // 5.5, sqrt(55 / 6), 1.225, 9.775 (type 7: h = 9 p, 1 + h - floor(h) ...).
  std::vector<double> x;
  for (int k = 10; k >= 1; --k) x.push_back(k);
  const SampleStatistics s = statistics(x);
  EXPECT_EQ(s.count, 10);
  EXPECT_DOUBLE_EQ(s.mean, 5.5);
  EXPECT_DOUBLE_EQ(s.standard_deviation, std::sqrt(55.0 / 6.0));
  EXPECT_DOUBLE_EQ(s.low, 1.225);
  EXPECT_DOUBLE_EQ(s.high, 9.775);
  std::vector<double> none;
  EXPECT_TRUE(std::isnan(statistics(none).mean));
}

TEST(MonteCarlo, OptionsOutOfRangeAreRefusedByName) {
  const auto message = [](const MonteCarloOptions& options) {
    try {
      options.validate();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  MonteCarloOptions options;
  options.samples = 1;
  EXPECT_EQ(message(options), "Monte Carlo: samples = 1: must be at least 2");
  options = {};
  options.threads = 0;
  EXPECT_EQ(message(options), "Monte Carlo: threads = 0: must lie in [1, 1024]");
  options = {};
  options.speeds = {1.0, std::nan("")};
  EXPECT_EQ(message(options), "Monte Carlo: speeds = nan: must be finite");
  options = {};
  options.samples = 400000;
  options.speeds.assign(10, 1.0);
  EXPECT_EQ(message(options), "Monte Carlo: samples = 400000: times (1 + the number of speeds) must not exceed 4e6");
}

}  // namespace
}  // namespace whipple::uncertainty
