// Speed of the steady-turn solves (whipple/turns) for the benchmark bicycle. The aims: one
// `whipple turn` solve with its eigenvalues under 1 ms; the hands-free families at the
// README's resolution (FamilyOptions' defaults) under 1 s; the stability map of the turns
// through upright on a 50 x 50 grid with its boundaries traced under 1 s.
#include <benchmark/benchmark.h>

#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/turns/stability_map.hpp"
#include "whipple/turns/turn_families.hpp"
#include "whipple/turns/turn_search.hpp"

namespace whipple {
namespace {

const WhippleModel& benchmark_model() {
  static const WhippleModel model(benchmark_bicycle().values);
  return model;
}

// Lean and steer given: one 2 x 2 solve and one linearization.
void BM_TurnAtLeanAndSteer(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(find_turns(benchmark_model(), TurnRequest{0.2, 0.05, std::nullopt, std::nullopt}));
}
BENCHMARK(BM_TurnAtLeanAndSteer)->Unit(benchmark::kMicrosecond);

// Lean given, hands-free: the scan of the steer's whole range (6 turns, each linearized).
void BM_HandsFreeTurnsAtLean(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(find_turns(benchmark_model(), TurnRequest{0.1, std::nullopt, std::nullopt, 0.0}));
}
BENCHMARK(BM_HandsFreeTurnsAtLean)->Unit(benchmark::kMicrosecond);

// Lean and speed given: the scan with the torque (4 turns).
void BM_TurnsAtLeanAndSpeed(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(find_turns(benchmark_model(), TurnRequest{0.1, std::nullopt, 5.0, std::nullopt}));
}
BENCHMARK(BM_TurnsAtLeanAndSpeed)->Unit(benchmark::kMicrosecond);

// The hands-free families over the whole range, every point with its eigenvalues.
void BM_HandsFreeFamilies(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(trace_turn_families(benchmark_model(), FamilyOptions{}));
}
BENCHMARK(BM_HandsFreeFamilies)->Unit(benchmark::kMillisecond);

// The stability map on 50 speeds (1 to 10 m/s) by 50 leans (0 to 0.6 rad), with its
// boundaries, meeting points and largest stable lean; argument 0: the steer torque held,
// 1: the speed held.
void BM_StabilityMap50x50(benchmark::State& state) {
  StabilityMapOptions options;
  options.held = state.range(0) == 0 ? HeldQuantity::steer_torque : HeldQuantity::speed;
  options.speed = {1.0, 10.0, 9.0 / 49.0};
  options.lean = {0.0, 0.6, 0.6 / 49.0};
  for (auto _ : state) benchmark::DoNotOptimize(stability_map(benchmark_model(), options));
}
BENCHMARK(BM_StabilityMap50x50)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace whipple
