// Speed of writing an animation page (whipple/animation/animation_page.hpp): the section 8
// run's page, from its trajectory to the file on disk (the run itself is made once, outside
// the loop), and the page's data alone, without reading the template and three.js.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include <unistd.h>

#include "whipple/animation/animation_data.hpp"
#include "whipple/animation/animation_page.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/simulation/simulation.hpp"

namespace {

using namespace whipple;

const SimulationResult& section8_run() {
  static const SimulationResult run = simulate(SimulationOptions{});  // the defaults are section 8's
  return run;
}

void BM_Section8Page(benchmark::State& state) {
  const SimulationResult& run = section8_run();
  const std::filesystem::path page =
      std::filesystem::temp_directory_path() / ("whipple_bench_page_" + std::to_string(::getpid()) + ".html");
  for (auto _ : state) animation::write_animation_page(page, "benchmark", benchmark_bicycle().values, run);
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(page));
  std::filesystem::remove(page);
}
BENCHMARK(BM_Section8Page)->Unit(benchmark::kMillisecond);

void BM_Section8PageData(benchmark::State& state) {
  const SimulationResult& run = section8_run();
  for (auto _ : state)
    benchmark::DoNotOptimize(animation::animation_data("benchmark", benchmark_bicycle().values, run));
}
BENCHMARK(BM_Section8PageData)->Unit(benchmark::kMillisecond);

}  // namespace
