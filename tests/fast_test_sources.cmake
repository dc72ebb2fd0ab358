# The sources of the fast label's program (whipple_tests_fast), shared by the native build
# (tests/CMakeLists.txt) and the WebAssembly build (tests/wasm/CMakeLists.txt), which leaves out
# those that need what it lacks.
set(whipple_fast_test_sources
  # Numbers as text (std::to_chars natively; in the WebAssembly build, the printf fallback).
  test_number_text.cpp
  # Parameters: the rules, the text and JSON readers, damaged files, measured inertia.
  test_parameters_validation.cpp test_parameters_text.cpp test_parameters_json.cpp
  test_parameters_load.cpp test_parameters_damaged.cpp test_parameters_measured_inertia.cpp
  # The linear model against the paper's printed values.
  test_linear_matrices.cpp test_linear_eigenvalues.cpp test_linear_critical_speeds.cpp
  test_linear_modes.cpp test_linear_state_space.cpp test_linear_bicycles.cpp test_linear_transfer_function.cpp
  test_linear_mode_shape.cpp
  # The parameters' uncertainties propagated: first order against finite differences, Monte
  # Carlo against first order.
  test_uncertainty_first_order.cpp test_uncertainty_monte_carlo.cpp
  # The nonlinear model, its integrators and its numerical linearization.
  test_nonlinear_eom_linear.cpp test_nonlinear_pitch.cpp test_nonlinear_eom.cpp
  test_nonlinear_ode_model.cpp test_erk_integrator.cpp test_ida_integrator.cpp test_linearization_benchmark.cpp
  test_linearization_state.cpp
  # Simulations: section 8, the mirror image, the linear limit, input, convergence, events.
  test_simulation_section8.cpp test_simulation_symmetry.cpp test_simulation_linear.cpp
  test_simulation_input.cpp test_simulation_input_table.cpp test_simulation_convergence.cpp
  test_simulation_events.cpp test_simulation_sample_content.cpp
  # Steady turns; the report model of `whipple validate`; studies.
  test_turns.cpp test_turn_simulation.cpp test_turn_speed_held.cpp test_turn_stability_map.cpp test_validate_report.cpp test_validate_oscillation.cpp
  test_study_description.cpp test_study_database.cpp test_study_map_cells.cpp
  # The animation page's drawn bodies against the model's kinematics.
  test_animation_scene.cpp test_rest_drawing.cpp)
