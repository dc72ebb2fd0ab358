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
