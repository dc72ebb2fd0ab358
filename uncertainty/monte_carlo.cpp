#include "whipple/uncertainty/monte_carlo.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <complex>
#include <condition_variable>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <thread>

#include "whipple/common/error.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/core/parameter_error.hpp"
#include "whipple/core/parameter_fields.hpp"
#include "whipple/linear/eigen_analysis.hpp"
#include "whipple/linear/linear_model.hpp"

namespace whipple::uncertainty {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Standard normal deviates by Marsaglia's polar method (Knuth, TAOCP vol. 2, 3.4.1 C) from
// 53-bit uniforms of a std::mt19937_64 seeded by (seed, index) through std::seed_seq, all of
// which the C++ standard specifies exactly (std::normal_distribution's algorithm it leaves
// open): the same draws with every standard library, and one stream per sample.
class NormalStream {
 public:
  NormalStream(std::uint64_t seed, long index) {
    const auto word = [](std::uint64_t x, int half) { return static_cast<std::uint32_t>(x >> (32 * half)); };
    const auto i = static_cast<std::uint64_t>(index);
    std::seed_seq sequence{word(seed, 0), word(seed, 1), word(i, 0), word(i, 1)};
    generator_.seed(sequence);
  }

  double next() {
    if (spare_) {
      const double x = *spare_;
      spare_.reset();
      return x;
    }
    double u, v, s;
    do {
      u = 2.0 * uniform() - 1.0;
      v = 2.0 * uniform() - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double factor = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * factor;
    return u * factor;
  }

 private:
  double uniform() { return static_cast<double>(generator_() >> 11) * 0x1.0p-53; }  // [0, 1)

  std::mt19937_64 generator_;
  std::optional<double> spare_;
};

// What the drawn sets gave, sample i at index i (eigenvalues at 4 (i speeds + k) + slot):
// filled by the workers at disjoint indices, so that no result depends on which thread
// computed it.
struct Samples {
  explicit Samples(std::size_t n, std::size_t speeds)
      : outcome(n, Outcome::analysed),
        rejection(n),
        v_d(n, kNaN),
        v_w(n, kNaN),
        v_c(n, kNaN),
        roots(4 * n * speeds),
        modes(4 * n * speeds),
        speeds(speeds) {}

  enum class Outcome : std::uint8_t { analysed, rejected, failed };
  std::vector<Outcome> outcome;
  std::vector<ParameterRule> rejection;  // of a rejected set
  std::vector<double> v_d, v_w, v_c;     // NaN where absent
  std::vector<std::complex<double>> roots;
  std::vector<Mode> modes;
  std::size_t speeds;
};

// A failed analysis: the sample and the message.
struct Failure {
  long index;
  std::string message;
};

// Analyses sample i into `out`; returns the failure message of a set the linear model cannot
// analyse (finite parameters whose products overflow, a solver that does not converge).
std::optional<std::string> analyse(const ParameterSet& set, const MonteCarloOptions& options, long index,
                                   Samples& out) {
  const auto i = static_cast<std::size_t>(index);
  const BicycleParameters p = draw_parameters(set, options.seed, index);
  try {
    validate(p, "Monte Carlo sample", options.validation);
  } catch (const ParameterError& e) {
    out.outcome[i] = Samples::Outcome::rejected;
    out.rejection[i] = e.rule();
    return std::nullopt;
  }
  try {
    const LinearModel model = linear_model(p);
    if (!(model.M.allFinite() && model.C1.allFinite() && model.K0.allFinite() && model.K2.allFinite()))
      throw ComputationError("the linear model of the drawn parameters is not finite (an overflow)");
    const CriticalSpeeds speeds = critical_speeds(model, p.g, options.search);
    out.v_d[i] = speeds.v_d.value_or(kNaN);
    out.v_w[i] = speeds.v_w.value_or(kNaN);
    out.v_c[i] = speeds.v_c.value_or(kNaN);
    std::size_t k = 4 * i * out.speeds;
    for (const EigenAnalysis& analysis : eigen_sweep(model, options.speeds, p.g)) {
      for (const Eigenpair& pair : analysis.pairs) {
        out.roots[k] = pair.value;
        out.modes[k++] = pair.mode;
      }
    }
  } catch (const Error& e) {
    out.outcome[i] = Samples::Outcome::failed;
    return std::string(e.what());
  }
  return std::nullopt;
}

// "Monte Carlo: samples = 1: must be at least 2".
void require(bool condition, const char* field, const std::string& value, const char* rule) {
  if (!condition) throw InputError(std::string("Monte Carlo: ") + field + " = " + value + ": " + rule);
}

// The statistics of one quantity over the analysed sets (absent ones are NaN: ignored).
SampleStatistics statistics_of(const Samples& samples, const std::vector<double>& quantity) {
  std::vector<double> values;
  for (std::size_t i = 0; i < quantity.size(); ++i)
    if (samples.outcome[i] == Samples::Outcome::analysed) values.push_back(quantity[i]);
  return statistics(values);
}

}  // namespace

void MonteCarloOptions::validate() const {
  require(samples >= 2, "samples", std::to_string(samples), "must be at least 2");
  // Bounds the memory (Samples): 29 bytes per set and 80 per set and speed, at most 0.32 GB.
  require(static_cast<double>(samples) * (1.0 + static_cast<double>(speeds.size())) <= 4e6, "samples",
          std::to_string(samples), "times (1 + the number of speeds) must not exceed 4e6");
  require(threads >= 1 && threads <= 1024, "threads", std::to_string(threads), "must lie in [1, 1024]");
  for (double v : speeds) require(std::isfinite(v), "speeds", format_short(v), "must be finite");
}

BicycleParameters draw_parameters(const ParameterSet& set, std::uint64_t seed, long index) {
  NormalStream normal(seed, index);
  BicycleParameters p = set.values;
  for (std::size_t i = 0; i < kParameterCount; ++i) {
    const double sigma = set.uncertainties[i].value_or(0.0);
    if (sigma > 0.0) p.*kParameterFields[i].member += sigma * normal.next();
  }
  return p;
}

SampleStatistics statistics(std::vector<double>& values) {
  std::erase_if(values, [](double x) { return std::isnan(x); });
  SampleStatistics out;
  out.count = static_cast<long>(values.size());
  out.mean = out.standard_deviation = out.low = out.high = kNaN;
  if (values.empty()) return out;
  std::sort(values.begin(), values.end());
  double sum = 0.0;
  for (double x : values) sum += x;
  out.mean = sum / static_cast<double>(values.size());
  if (values.size() >= 2) {
    double squares = 0.0;
    for (double x : values) squares += (x - out.mean) * (x - out.mean);
    out.standard_deviation = std::sqrt(squares / static_cast<double>(values.size() - 1));
  }
  // Type 7: h = (n - 1) p, x_floor(h) + (h - floor(h)) (x_floor(h)+1 - x_floor(h)).
  const auto quantile = [&](double p) {
    const double h = static_cast<double>(values.size() - 1) * p;
    const auto j = static_cast<std::size_t>(std::floor(h));
    if (j + 1 >= values.size()) return values.back();
    return values[j] + (h - static_cast<double>(j)) * (values[j + 1] - values[j]);
  };
  out.low = quantile(0.025);
  out.high = quantile(0.975);
  return out;
}

MonteCarloResult monte_carlo(const ParameterSet& set, const MonteCarloOptions& options) {
  options.validate();
  Samples samples(static_cast<std::size_t>(options.samples), options.speeds.size());
  std::vector<std::optional<Failure>> first_failures(static_cast<std::size_t>(options.threads));
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(options.threads));
  std::atomic<bool> stop{false};
  std::atomic<long> analysed{0};
  std::mutex mutex;
  std::condition_variable finished;
  int running = options.threads;  // guarded by mutex
  {
    std::vector<std::jthread> workers;
    try {
      for (int t = 0; t < options.threads; ++t) {
        workers.emplace_back([&, t] {
          const auto slot = static_cast<std::size_t>(t);
          try {
            // Each worker takes the indices t, t + threads, ...: its first failure is its lowest.
            for (long i = t; i < options.samples && !stop.load(std::memory_order_relaxed); i += options.threads) {
              std::optional<std::string> failure = analyse(set, options, i, samples);
              if (failure && !first_failures[slot]) first_failures[slot] = Failure{i, std::move(*failure)};
              analysed.fetch_add(1, std::memory_order_relaxed);
            }
          } catch (...) {  // e.g. std::bad_alloc: raised again on the calling thread
            errors[slot] = std::current_exception();
          }
          const std::lock_guard lock(mutex);
          --running;
          finished.notify_one();
        });
      }
      if (options.interrupt) {
        std::unique_lock lock(mutex);
        while (!finished.wait_for(lock, std::chrono::milliseconds(50), [&] { return running == 0; })) {
          lock.unlock();
          if (options.interrupt()) stop = true;
          lock.lock();
          if (stop) break;
        }
      }
    } catch (...) {  // a thread the system would not start, or the poll's exception: the
      stop = true;   // workers started stop before it leaves (the jthreads join)
      throw;
    }
  }
  for (const std::exception_ptr& error : errors)
    if (error) std::rethrow_exception(error);
  if (stop)
    throw MonteCarloInterrupted("Monte Carlo interrupted after " + std::to_string(analysed.load()) + " of " +
                                std::to_string(options.samples) + " parameter sets");

  MonteCarloResult out;
  out.samples = options.samples;
  for (std::size_t i = 0; i < samples.outcome.size(); ++i) {
    if (samples.outcome[i] == Samples::Outcome::rejected) {
      ++out.rejected;
      ++out.rejections[std::string(describe(samples.rejection[i]))];
    } else if (samples.outcome[i] == Samples::Outcome::failed) {
      ++out.failed;
    }
  }
  for (const std::optional<Failure>& failure : first_failures)
    if (failure && (out.first_failure.empty() || failure->index < out.first_failure_index)) {
      out.first_failure_index = failure->index;
      out.first_failure = failure->message;
    }
  out.accepted = out.samples - out.rejected - out.failed;
  out.v_d = statistics_of(samples, samples.v_d);
  out.v_w = statistics_of(samples, samples.v_w);
  out.v_c = statistics_of(samples, samples.v_c);
  for (std::size_t speed = 0; speed < options.speeds.size(); ++speed) {
    std::array<EigenvalueStatistics, 4> slots;
    for (std::size_t slot = 0; slot < 4; ++slot) {
      std::vector<double> real, imag;
      for (std::size_t i = 0; i < samples.outcome.size(); ++i) {
        if (samples.outcome[i] != Samples::Outcome::analysed) continue;
        const std::size_t k = 4 * (i * samples.speeds + speed) + slot;
        real.push_back(samples.roots[k].real());
        imag.push_back(samples.roots[k].imag());
        ++slots[slot].modes[static_cast<std::size_t>(samples.modes[k])];
      }
      slots[slot].real = statistics(real);
      slots[slot].imag = statistics(imag);
    }
    out.eigenvalues.push_back(slots);
  }
  return out;
}

}  // namespace whipple::uncertainty
