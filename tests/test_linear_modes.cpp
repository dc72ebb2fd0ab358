// Mode labels and slot order across a fine speed sweep (whipple/linear/eigen_analysis.hpp,
// eigen_sweep): each slot follows one root continuously, through v = 0, the merge at v_d
// and the zero of the capsize root at v_c, and the labels change only at +-v_d.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "reference_data.hpp"
#include "whipple/linear/critical_speeds.hpp"
#include "whipple/linear/eigen_analysis.hpp"

namespace whipple {
namespace {

// -10 to 10 m/s in steps of 1 mm/s: through 0, +-v_d, +-v_w and +-v_c of every test bicycle.
std::vector<double> sweep_speeds() {
  std::vector<double> speeds;
  for (int i = -10000; i <= 10000; ++i) speeds.push_back(1e-3 * i);
  return speeds;
}

// The modes the slots must carry at speed v (EigenAnalysis, Mode): above |v_d| the weave
// pair in slots 0, 1 (v > 0) or 2, 3 (v < 0); below it the two pendulum pairs.
std::array<Mode, 4> expected_modes(double v, double v_d) {
  using enum Mode;
  if (std::abs(v) <= v_d) return {capsize, castering, capsize, castering};
  if (v > 0.0) return {weave, weave, capsize, castering};
  return {capsize, castering, weave, weave};
}

// Slot k's partner in its pair: the two roots that merge, or a conjugate pair.
int partner(int k) { return k ^ 1; }

class linearModes : public ::testing::TestWithParam<ParameterSet> {};

TEST_P(linearModes, SlotsAndLabelsFollowEachRootAcrossASweep) {
  const ParameterSet& bicycle = GetParam();
  const LinearModel model = linear_model(bicycle.values);
  const double g = bicycle.values.g;
  const CriticalSpeeds speeds = critical_speeds(model, g);
  ASSERT_TRUE(speeds.v_d.has_value()) << "every test bicycle has a weave";
  const std::vector<double> v = sweep_speeds();
  const std::vector<EigenAnalysis> sweep = eigen_sweep(model, v, g);
  ASSERT_EQ(sweep.size(), v.size());
  double largest_step = 0.0;
  int failures = 0;
  for (std::size_t i = 0; i < v.size() && failures < 10; ++i) {
    const EigenAnalysis& e = sweep[i];
    const std::string at = bicycle.name + ", v = " + std::to_string(v[i]);
    // The tracked order is the single-speed order (eigen_sweep keeps the tracked one where
    // they disagree: they must not).
    const EigenAnalysis single = eigen_analysis(model, v[i], g);
    const std::array<Mode, 4> modes = expected_modes(v[i], *speeds.v_d);
    for (int k = 0; k < 4; ++k) {
      if (e.pairs[k].value != single.pairs[k].value) ++failures;
      EXPECT_EQ(e.pairs[k].value, single.pairs[k].value) << at << ", slot " << k;
      if (e.pairs[k].mode != modes[k]) ++failures;
      EXPECT_EQ(e.pairs[k].mode, modes[k]) << at << ", slot " << k << ": " << to_string(e.pairs[k].mode);
    }
    // Within each pair: two real roots keep their order (the falling capsize root below
    // the falling castering one, the capsize root above the castering one), or the pair
    // is an exact conjugate pair with Im > 0 first at v >= 0 and Im < 0 first at v < 0.
    for (int first : {0, 2}) {
      const std::complex<double> a = e.pairs[first].value, b = e.pairs[first + 1].value;
      if (a.imag() == 0.0 && b.imag() == 0.0) {
        EXPECT_TRUE(first == 0 ? a.real() <= b.real() : a.real() >= b.real())
            << at << ": slots " << first << ", " << first + 1 << ": " << a << ", " << b;
      } else {
        EXPECT_EQ(b, std::conj(a)) << at;
        EXPECT_TRUE(std::signbit(v[i]) ? a.imag() < 0.0 : a.imag() > 0.0) << at << ": " << a;
      }
    }
    // Continuity: each root moves less far than the distance from its new value to where
    // the roots of the other pair were (a jump between pairs would move it at least that
    // far). Jumps within a pair are excluded by the order rules above.
    if (i == 0) continue;
    const EigenAnalysis& previous = sweep[i - 1];
    for (int k = 0; k < 4; ++k) {
      const double step = std::abs(e.pairs[k].value - previous.pairs[k].value);
      largest_step = std::max(largest_step, step);
      for (int j = 0; j < 4; ++j) {
        if (j == k || j == partner(k)) continue;
        const double other = std::abs(e.pairs[k].value - previous.pairs[j].value);
        if (!(step < other)) ++failures;
        EXPECT_LT(step, other) << at << ": slot " << k << " moved " << step << ", slot " << j << "'s root was " << other
                               << " away";
      }
    }
  }
  std::cout << "modes " << bicycle.name << ": " << v.size()
            << " speeds in [-10, 10] m/s, labels change only at +-v_d = " << *speeds.v_d
            << " m/s, largest step of a root " << largest_step << " 1/s\n";
}

INSTANTIATE_TEST_SUITE_P(, linearModes, ::testing::ValuesIn(test::test_bicycles().loaded), test::bicycle_name);

}  // namespace
}  // namespace whipple
