# The WebAssembly build's own unit tests (WHIPPLE_WASM, docs/explore.md): GoogleTest compiled
# with em++ from Debian's sources (googletest package, /usr/src/googletest), and the fast
# label's tests of tests/ that need only what this build has, in one program, a JavaScript file
# that node runs (label wasm). NODERAWFS gives the program node's file system, so it reads data/
# and tests/data where the native tests read them.
set(WHIPPLE_GOOGLETEST_SOURCE /usr/src/googletest CACHE PATH "GoogleTest's sources, compiled with em++ for the WebAssembly tests")
if(NOT EXISTS ${WHIPPLE_GOOGLETEST_SOURCE}/CMakeLists.txt)
  message(FATAL_ERROR "WHIPPLE_WASM: GoogleTest's sources are missing at ${WHIPPLE_GOOGLETEST_SOURCE} (Debian: googletest)")
endif()
set(gtest_disable_pthreads ON CACHE BOOL "this build has no threads" FORCE)
set(INSTALL_GTEST OFF CACHE BOOL "GoogleTest is built for the tests only" FORCE)
add_subdirectory(${WHIPPLE_GOOGLETEST_SOURCE} ${CMAKE_CURRENT_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
# GoogleTest catches what a test throws only if it is compiled with the exceptions of ours.
foreach(target gtest gtest_main gmock)
  target_compile_options(${target} PRIVATE -fwasm-exceptions)
endforeach()

# The paper's printed values (data/reference) the tests compare with: their readers and the
# digits of agreement of a comparison, which are whipple::validation's, compiled here alone (the
# rest of validation is the native build's).
add_library(whipple_test_paper_values STATIC ${PROJECT_SOURCE_DIR}/validation/paper_values.cpp
                                             ${PROJECT_SOURCE_DIR}/validation/report.cpp)
target_include_directories(whipple_test_paper_values PUBLIC ${PROJECT_SOURCE_DIR}/validation/include)
target_link_libraries(whipple_test_paper_values PUBLIC whipple::linear PRIVATE nlohmann_json::nlohmann_json whipple_options)
add_library(whipple_test_reference STATIC ../reference_data.cpp)
target_link_libraries(whipple_test_reference PUBLIC whipple_test_paper_values GTest::gtest PRIVATE whipple_options)
target_include_directories(whipple_test_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_library(whipple_test_simulation STATIC ../test_simulation_support.cpp)
target_link_libraries(whipple_test_simulation PUBLIC whipple_test_paper_values whipple::simulation PRIVATE whipple_options)
target_include_directories(whipple_test_simulation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)

# data/ as the installed programs find it, share/whipple/data (whipple::data_directory(),
# through WHIPPLE_SHARE_DIR below: under node the running program is node itself).
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/whipple)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/data ${PROJECT_BINARY_DIR}/share/whipple/data SYMBOLIC)

# The fast label's sources that run here: all but those that need what this build lacks.
#   Libraries it does not have (uncertainty, turns, validation, study, which also needs SQLite):
set(whipple_wasm_tests_need_other_libraries
  test_uncertainty_first_order.cpp test_uncertainty_monte_carlo.cpp
  test_turns.cpp test_turn_simulation.cpp test_turn_speed_held.cpp test_turn_stability_map.cpp
  test_validate_report.cpp test_validate_oscillation.cpp
  test_study_description.cpp test_study_database.cpp test_study_map_cells.cpp)
#   The fit of (5.3) (the Ceres solver):
set(whipple_wasm_tests_need_ceres test_linearization_benchmark.cpp test_linearization_state.cpp)
#   IDA (SUNDIALS) in every test, most as the default integrator (the files that also test
#   DOP853 stay, without their tests of IDA: whipple_wasm_tests_need_ida below):
set(whipple_wasm_tests_all_ida
  test_ida_integrator.cpp test_simulation_section8.cpp test_simulation_symmetry.cpp
  test_simulation_linear.cpp test_simulation_convergence.cpp test_simulation_events.cpp)
include(${CMAKE_CURRENT_SOURCE_DIR}/../fast_test_sources.cmake)
set(whipple_wasm_test_sources ${whipple_fast_test_sources})
list(REMOVE_ITEM whipple_wasm_test_sources ${whipple_wasm_tests_need_other_libraries} ${whipple_wasm_tests_need_ceres}
     ${whipple_wasm_tests_all_ida})
list(TRANSFORM whipple_wasm_test_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/../)
add_executable(whipple_wasm_tests_fast ${whipple_wasm_test_sources})
set_target_properties(whipple_wasm_tests_fast PROPERTIES SUFFIX .js UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 12)
target_link_libraries(whipple_wasm_tests_fast PRIVATE whipple::animation whipple::simulation whipple::integrators
                      whipple_test_reference whipple_test_simulation nlohmann_json::nlohmann_json GTest::gtest_main GTest::gmock whipple_options)
# The private headers beside the sources, as the native test programs include them.
target_include_directories(whipple_wasm_tests_fast PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR})
target_compile_definitions(whipple_wasm_tests_fast PRIVATE WHIPPLE_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
# One file with the WebAssembly inlined (node 20's fetch cannot load a .wasm beside it by path),
# node's own file system, the environment of node (node_environment.js).
target_link_options(whipple_wasm_tests_fast PRIVATE -sSINGLE_FILE=1 -sENVIRONMENT=node -sNODERAWFS=1
                    -sALLOW_MEMORY_GROWTH=1 --pre-js ${CMAKE_CURRENT_SOURCE_DIR}/node_environment.js)
set_property(TARGET whipple_wasm_tests_fast APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/node_environment.js)

# The tests of those sources that run IDA (SUNDIALS), left out by name (a negative
# --gtest_filter): runs by the default integrator, a run that DOP853 hands over to IDA, and the
# IDA halves of the tests of both integrators. Run here, each fails with the simulation's
# refusal "this build has the explicit integrator (erk) only" or on the handed-over run.
set(whipple_wasm_tests_need_ida
  SimulationEnd.FallStopsAtTheFallLimitAndKeepsTheTrajectory
  SimulationEnd.AnInputThatThrowsFailsTheRunWithoutCrossingIda
  SimulationEnd.AnInputThatThrowsInAnExplicitRunRepeatedByIdaFailsTheRun
  SimulationEnd.AnInterruptStopsTheRunAtTheSampleItWasAskedAfter
  SimulationEnd.AnInterruptThatNeverAsksToStopChangesNothing
  InputTable.EverySampleOfARunRecordsTheTorquesApplied
  BothIntegrators/SampleContentTest.*/ida
  AnimationScene.DrawnPointsAreTheModelsInTheSection8Run
  AnimationScene.DrawnPointsAreTheModelsInARunThatFalls)
list(JOIN whipple_wasm_tests_need_ida ":" excluded)
add_test(NAME wasm_tests_fast COMMAND ${WHIPPLE_NODE} $<TARGET_FILE:whipple_wasm_tests_fast> --gtest_filter=-${excluded})
set_tests_properties(wasm_tests_fast PROPERTIES LABELS wasm TIMEOUT 300
                     ENVIRONMENT "WHIPPLE_SHARE_DIR=${PROJECT_BINARY_DIR}/share/whipple")
