# whipple::simulation: runs of the nonlinear Whipple bicycle. simulate() with its options and
# summary, the trajectories and their samples, input tables of applied torques, consistent
# initial conditions and seeded random starts, and the two drivers: IDA on the index-1 DAE
# (dae_residual.hpp) and DOP853 on the ODE in independent coordinates (ode_model.hpp).
# Depends on whipple::nonlinear and whipple::integrators.
whipple_add_library(simulation
  ode_model.cpp
  initial_conditions.cpp
  simulation.cpp
  simulation_options.cpp
  input_table.cpp
  input_interpolation.cpp
  erk_simulation.cpp
  trajectory.cpp
)
target_link_libraries(whipple_simulation PUBLIC whipple::nonlinear PRIVATE whipple::integrators)
# Which integrators a run may use (run_integrators, simulation_run.hpp): both, or in the
# WebAssembly build (WHIPPLE_WASM), which has no SUNDIALS, the explicit one alone.
if(WHIPPLE_WASM)
  target_sources(whipple_simulation PRIVATE explicit_integrator_only.cpp)
else()
  target_sources(whipple_simulation PRIVATE dae_residual.cpp ida_simulation.cpp both_integrators.cpp)
endif()
