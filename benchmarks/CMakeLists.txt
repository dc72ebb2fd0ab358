# whipple_add_benchmark(<name> <libraries...>): one Google Benchmark program from <name>.cpp.
function(whipple_add_benchmark name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} benchmark::benchmark_main whipple_options)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
endfunction()

# Each area adds its benchmark programs below, one line each.
whipple_add_benchmark(bench_linear whipple::linear)
whipple_add_benchmark(bench_simulation whipple::simulation)
whipple_add_benchmark(bench_nonlinear_eom whipple::nonlinear)
whipple_add_benchmark(bench_linearization whipple::nonlinear)
whipple_add_benchmark(bench_study whipple::study)
whipple_add_benchmark(bench_turns whipple::turns)
whipple_add_benchmark(bench_uncertainty whipple::uncertainty)
whipple_add_benchmark(bench_animation whipple::animation)

# Not a Google Benchmark: the count of failed runs and event differences over random starts
# (stress_simulation.cpp), run by hand.
add_executable(stress_simulation stress_simulation.cpp)
target_link_libraries(stress_simulation PRIVATE whipple::simulation whipple_options)
