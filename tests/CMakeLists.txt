include(GoogleTest)

# whipple_add_test(<name> <libraries...>): one GoogleTest program from <name>.cpp; every
# test in it is visible to ctest. Tests find data/ through WHIPPLE_DATA_DIR.
function(whipple_add_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main GTest::gmock whipple_options)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE WHIPPLE_DATA_DIR="${WHIPPLE_DATA_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# Each area adds its test programs below, one line each.
whipple_add_test(test_parameters_validation whipple::core)
whipple_add_test(test_parameters_text whipple::core)
whipple_add_test(test_parameters_json whipple::core)
whipple_add_test(test_parameters_load whipple::core)
whipple_add_test(test_cli whipple::linear nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli PRIVATE WHIPPLE_EXECUTABLE="$<TARGET_FILE:whipple>")
add_dependencies(test_cli whipple)
whipple_add_test(test_nonlinear_eom_linear whipple::nonlinear whipple::linear)
whipple_add_test(test_nonlinear_pitch whipple::nonlinear)
whipple_add_test(test_nonlinear_eom whipple::nonlinear whipple::linear)
# The linear model's tests: the paper's printed values from data/reference (reference_data).
add_library(whipple_test_reference STATIC reference_data.cpp)
target_link_libraries(whipple_test_reference PUBLIC whipple::linear PRIVATE nlohmann_json::nlohmann_json whipple_options)
target_compile_definitions(whipple_test_reference PRIVATE WHIPPLE_DATA_DIR="${WHIPPLE_DATA_DIR}")
target_include_directories(whipple_test_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
whipple_add_test(test_linear_matrices whipple::linear whipple_test_reference)
whipple_add_test(test_linear_eigenvalues whipple::linear whipple_test_reference)
whipple_add_test(test_linear_critical_speeds whipple::linear whipple_test_reference)
whipple_add_test(test_simulation_section8 whipple::nonlinear whipple::linear nlohmann_json::nlohmann_json)
whipple_add_test(test_linear_modes whipple::linear whipple_test_reference)
whipple_add_test(test_linear_state_space whipple::linear whipple_test_reference)
# whipple validate: the report model, and the command run whole (every check must pass).
whipple_add_test(test_validate_report whipple::validation nlohmann_json::nlohmann_json)
whipple_add_test(test_validate nlohmann_json::nlohmann_json)
target_compile_definitions(test_validate PRIVATE WHIPPLE_EXECUTABLE="$<TARGET_FILE:whipple>")
add_dependencies(test_validate whipple)
whipple_add_test(test_linear_bicycles whipple::linear whipple_test_reference)
whipple_add_test(test_simulation_symmetry whipple::nonlinear nlohmann_json::nlohmann_json)
# Issue 4: the numerical linearization of the nonlinear model against Appendix A.
whipple_add_test(test_linearization_benchmark whipple::validation whipple_test_reference)
whipple_add_test(test_linearization_bicycles whipple::validation whipple_test_reference)
