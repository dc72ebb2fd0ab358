include(GoogleTest)

# whipple_add_test(<name> <label> <libraries...>): one GoogleTest program from <name>.cpp;
# every test in it is visible to ctest with the label: fast (the libraries, well under a
# second each), cli (runs the `whipple` program) or slow (seconds each: the whole
# validation, hundreds of random starts). Tests find data/ as the programs do (whipple::data_directory)
# and may include the private headers beside the sources.
function(whipple_add_test name label)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main GTest::gmock whipple_options)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label})
endfunction()

# Each area adds its test programs below, one line each.
whipple_add_test(test_parameters_validation fast whipple::core)
whipple_add_test(test_parameters_text fast whipple::core)
whipple_add_test(test_parameters_json fast whipple::core)
whipple_add_test(test_parameters_load fast whipple::core)
whipple_add_test(test_parameters_damaged fast whipple::core)
target_compile_definitions(test_parameters_damaged PRIVATE WHIPPLE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
whipple_add_test(test_parameters_measured_inertia fast whipple::core)
whipple_add_test(test_cli cli whipple::linear nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli PRIVATE WHIPPLE_EXECUTABLE="$<TARGET_FILE:whipple>")
add_dependencies(test_cli whipple)
whipple_add_test(test_nonlinear_eom_linear fast whipple::nonlinear whipple::linear)
whipple_add_test(test_nonlinear_pitch fast whipple::nonlinear)
whipple_add_test(test_nonlinear_eom fast whipple::nonlinear whipple::linear)
whipple_add_test(test_nonlinear_ode_model fast whipple::nonlinear)
whipple_add_test(test_erk_integrator fast whipple::nonlinear)
whipple_add_test(test_cli_eom cli whipple::nonlinear nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli_eom PRIVATE WHIPPLE_EXECUTABLE="$<TARGET_FILE:whipple>")
add_dependencies(test_cli_eom whipple)
# The linear model's tests: the paper's printed values from data/reference, read by
# whipple::validation (reference_data).
add_library(whipple_test_reference STATIC reference_data.cpp)
target_link_libraries(whipple_test_reference PUBLIC whipple::validation PRIVATE whipple_options)
target_include_directories(whipple_test_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The simulation tests' shared section 8 options and Prony fit, compiled once.
add_library(whipple_test_simulation STATIC test_simulation_support.cpp)
target_link_libraries(whipple_test_simulation PUBLIC whipple::validation PRIVATE whipple_options)
target_include_directories(whipple_test_simulation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
whipple_add_test(test_linear_matrices fast whipple::linear whipple_test_reference)
whipple_add_test(test_linear_eigenvalues fast whipple::linear whipple_test_reference)
whipple_add_test(test_linear_critical_speeds fast whipple::linear whipple_test_reference)
# The parameters' uncertainties propagated: first order against finite differences, Monte
# Carlo against first order.
whipple_add_test(test_uncertainty_first_order fast whipple::uncertainty whipple_test_reference)
whipple_add_test(test_uncertainty_monte_carlo fast whipple::uncertainty whipple_test_reference)
whipple_add_test(test_cli_uncertainty cli whipple::uncertainty nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli_uncertainty PRIVATE WHIPPLE_EXECUTABLE="$<TARGET_FILE:whipple>")
add_dependencies(test_cli_uncertainty whipple)
whipple_add_test(test_simulation_section8 fast whipple::validation nlohmann_json::nlohmann_json whipple_test_simulation)
whipple_add_test(test_linear_modes fast whipple::linear whipple_test_reference)
whipple_add_test(test_linear_state_space fast whipple::linear whipple_test_reference)
whipple_add_test(test_turns fast whipple::turns whipple_test_reference)
whipple_add_test(test_turn_simulation fast whipple::turns)
# whipple validate: the report model, and the command run whole (every check must pass).
whipple_add_test(test_validate_report fast whipple::validation nlohmann_json::nlohmann_json)
whipple_add_test(test_validate_oscillation fast whipple::validation)
whipple_add_test(test_validate slow whipple::common nlohmann_json::nlohmann_json)
target_compile_definitions(test_validate PRIVATE WHIPPLE_EXECUTABLE="$<TARGET_FILE:whipple>")
add_dependencies(test_validate whipple)
whipple_add_test(test_linear_bicycles fast whipple::linear whipple_test_reference)
whipple_add_test(test_simulation_symmetry fast whipple::validation nlohmann_json::nlohmann_json whipple_test_simulation)
# The numerical linearization of the nonlinear model against Appendix A.
whipple_add_test(test_linearization_benchmark fast whipple::validation whipple_test_reference)
whipple_add_test(test_linearization_bicycles slow whipple::validation whipple_test_reference)
whipple_add_test(test_linearization_cli cli whipple::validation nlohmann_json::nlohmann_json)
target_compile_definitions(test_linearization_cli PRIVATE WHIPPLE_EXECUTABLE="$<TARGET_FILE:whipple>")
add_dependencies(test_linearization_cli whipple)
whipple_add_test(test_linearization_state fast whipple::nonlinear whipple::linear)
whipple_add_test(test_simulation_linear fast whipple::validation nlohmann_json::nlohmann_json whipple_test_simulation)
whipple_add_test(test_simulation_input fast whipple::validation nlohmann_json::nlohmann_json whipple_test_simulation)
whipple_add_test(test_simulation_cli cli whipple::nonlinear nlohmann_json::nlohmann_json)
target_compile_definitions(test_simulation_cli PRIVATE WHIPPLE_EXECUTABLE="$<TARGET_FILE:whipple>")
add_dependencies(test_simulation_cli whipple)
whipple_add_test(test_simulation_input_table fast whipple::nonlinear)
whipple_add_test(test_simulation_torques_cli cli whipple::nonlinear nlohmann_json::nlohmann_json)
target_compile_definitions(test_simulation_torques_cli PRIVATE WHIPPLE_EXECUTABLE="$<TARGET_FILE:whipple>")
add_dependencies(test_simulation_torques_cli whipple)
whipple_add_test(test_cli_measured_inertia cli whipple::nonlinear nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli_measured_inertia PRIVATE WHIPPLE_EXECUTABLE="$<TARGET_FILE:whipple>")
add_dependencies(test_cli_measured_inertia whipple)
whipple_add_test(test_simulation_robustness slow whipple::nonlinear)
whipple_add_test(test_simulation_erk slow whipple::validation nlohmann_json::nlohmann_json whipple_test_simulation)
whipple_add_test(test_simulation_convergence fast whipple::validation nlohmann_json::nlohmann_json whipple_test_simulation)
# Steady turns: the `turn` and `turns` commands against the library.
whipple_add_test(test_turn_cli cli whipple::turns nlohmann_json::nlohmann_json)
target_compile_definitions(test_turn_cli PRIVATE WHIPPLE_EXECUTABLE="$<TARGET_FILE:whipple>")
add_dependencies(test_turn_cli whipple)

# Studies: the description, the outcome rules and the boundary, the database, the runner.
whipple_add_test(test_study_description fast whipple::study)
target_compile_definitions(test_study_description PRIVATE WHIPPLE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
whipple_add_test(test_study_database fast whipple::study SQLite::SQLite3)
whipple_add_test(test_study_outcomes fast whipple::study)
whipple_add_test(test_study_runner slow whipple::study)
whipple_add_test(test_study_cli cli whipple::study nlohmann_json::nlohmann_json)
target_compile_definitions(test_study_cli PRIVATE WHIPPLE_EXECUTABLE="$<TARGET_FILE:whipple>"
                           $<$<BOOL:${WHIPPLE_MPI}>:WHIPPLE_MPIEXEC="${MPIEXEC_EXECUTABLE}">)
add_dependencies(test_study_cli whipple)

# The installed package (tests/install_test.sh). Not under the sanitizers: the installed
# libraries carry no sanitizer link flags for the example to link with.
if(NOT WHIPPLE_SANITIZE)
  add_test(NAME InstalledPackage
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                   ${CMAKE_GENERATOR} ${CMAKE_CXX_COMPILER}
                   $<$<BOOL:${WHIPPLE_PYTHON}>:${Python3_EXECUTABLE}> $<$<BOOL:${WHIPPLE_PYTHON}>:${WHIPPLE_PYTHON_INSTALL_DIR}>)
  set_tests_properties(InstalledPackage PROPERTIES LABELS slow TIMEOUT 1200)
endif()

# The Python module's tests (pytest, python/tests), one ctest entry per file, against the
# module of this build and the `whipple` program (the same input to both).
if(WHIPPLE_PYTHON)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest, numpy" RESULT_VARIABLE no_pytest OUTPUT_QUIET ERROR_QUIET)
  if(no_pytest)
    message(WARNING "${Python3_EXECUTABLE} lacks pytest or numpy (Debian: python3-pytest python3-numpy): "
                    "the Python module's tests are not registered")
  else()
    foreach(file test_bicycle test_linear test_uncertainty test_nonlinear test_simulate test_study)
      add_test(NAME python_${file}
               COMMAND ${Python3_EXECUTABLE} -m pytest -p no:cacheprovider -q ${PROJECT_SOURCE_DIR}/python/tests/${file}.py)
      set_tests_properties(python_${file} PROPERTIES LABELS python TIMEOUT 300
        ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:whipple_python>;WHIPPLE_EXECUTABLE=$<TARGET_FILE:whipple>")
    endforeach()
  endif()
endif()
