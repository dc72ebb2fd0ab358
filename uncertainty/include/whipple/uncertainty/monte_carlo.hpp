// Monte Carlo propagation of the parameters' standard uncertainties: Gaussian parameter sets
// drawn around the nominal values (independent, each with its file's sigma; fields without
// one stay nominal), the physically impossible ones rejected by the rules of
// validate_parameters.hpp and counted, and the critical speeds and eigenvalues of the rest
// summarized by mean, standard deviation and the 2.5 and 97.5 % quantiles (JCGM 101:2008,
// the GUM's supplement 1, 7.7 for the coverage interval). Sample i draws from its own stream
// seeded by (seed, i), so the result does not depend on the number of threads.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "whipple/common/error.hpp"
#include "whipple/core/parameter_set.hpp"
#include "whipple/core/validate_parameters.hpp"
#include "whipple/linear/critical_speeds.hpp"
#include "whipple/linear/mode.hpp"

namespace whipple::uncertainty {

/// Monte Carlo options; validate() names the offending field.
struct MonteCarloOptions {
  long samples{10000};           ///< parameter sets drawn, >= 2 (rejected ones included);
                                 ///< samples (1 + speeds) <= 4e6
  std::uint64_t seed{1};         ///< seed of the draws
  int threads{1};                ///< worker threads, >= 1; the result is the same for any number
  std::vector<double> speeds;    ///< speeds [m/s] for the eigenvalues (may be empty), finite
  ValidationOptions validation;  ///< the rules a drawn set must pass (as the nominal set did)
  CriticalSpeedSearch search;    ///< as critical_speeds
  /// Asked by the calling thread while the workers draw, about every 50 ms (empty: never);
  /// true stops the draws after the sets in hand (Python's Ctrl-C).
  std::function<bool()> interrupt;

  /// @throws InputError naming "samples", "threads" or "speeds" and the rule broken.
  void validate() const;
};

/// A quantity's sample statistics over the accepted sets in which it exists.
struct SampleStatistics {
  long count{};                 ///< accepted sets in which the quantity exists
  double mean{};                ///< NaN when count = 0
  double standard_deviation{};  ///< sample standard deviation (n - 1); NaN when count < 2
  double low{};                 ///< 2.5 % quantile (linear interpolation between order statistics)
  double high{};                ///< 97.5 % quantile
};

/// Statistics of one eigenvalue slot (the tracked slot order of eigen_sweep) at one speed.
struct EigenvalueStatistics {
  SampleStatistics real, imag;  ///< of Re(lambda) and Im(lambda) [1/s]
  std::array<long, 3> modes{};  ///< how many accepted sets named it weave, capsize, castering
};

struct MonteCarloResult {
  long samples{};              ///< drawn
  long accepted{};             ///< physically possible and analysed; samples = accepted + rejected + failed
  long rejected{};             ///< refused by validate()
  long failed{};               ///< passed validate() but could not be analysed (e.g. products that overflow)
  std::string first_failure;   ///< the message of the lowest-numbered failed set, if any
  long first_failure_index{};  ///< its sample number
  /// The rules the rejected sets broke (the rule's sentence, as in messages) with counts.
  std::map<std::string, long> rejections;
  SampleStatistics v_d, v_w, v_c;                                ///< [m/s]
  std::vector<std::array<EigenvalueStatistics, 4>> eigenvalues;  ///< one per options.speeds
};

/// options.interrupt stopped a Monte Carlo run before all its sets were drawn: there is no
/// result. The message says how many sets were analysed.
class MonteCarloInterrupted : public ComputationError {
 public:
  using ComputationError::ComputationError;
};

/// Draws options.samples parameter sets around `set` and analyses each.
/// @throws InputError from options.validate(); MonteCarloInterrupted; what options.interrupt
///   throws (after the workers have stopped)
MonteCarloResult monte_carlo(const ParameterSet& set, const MonteCarloOptions& options);

/// The parameter set sample `index` of `seed` draws around `set` (not validated).
BicycleParameters draw_parameters(const ParameterSet& set, std::uint64_t seed, long index);

/// Statistics of `values` without their NaN entries (sorted in place); quantiles of type 7 of
/// Hyndman and Fan (1996), numpy's default.
SampleStatistics statistics(std::vector<double>& values);

}  // namespace whipple::uncertainty
