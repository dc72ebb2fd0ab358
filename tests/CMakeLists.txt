include(GoogleTest)

# The GoogleTest programs, one per label: fast (the libraries, well under a second each), cli
# (runs the `whipple` program) and slow (seconds each: the whole validation, hundreds of random
# starts). Every test of a program is visible to ctest with the program's label. Tests find
# data/ as the programs do (whipple::data_directory) and may include the private headers beside
# the sources.
#
# The programs are unity builds as every target is (CMakeLists.txt), in batches of 12 sources
# (the fast program's 44 in four batches): GoogleTest's headers and templates are common
# to all of them, and a batch compiles them once (docs/performance.md, "Build times").
function(whipple_add_test_program name label)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "SOURCES;LIBRARIES")
  add_executable(${name} ${arg_SOURCES})
  set_target_properties(${name} PROPERTIES UNITY_BUILD_BATCH_SIZE 12)
  target_link_libraries(${name} PRIVATE ${arg_LIBRARIES} GTest::gtest_main GTest::gmock whipple_options)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
  # NO_PRETTY_VALUES: a test's name is GoogleTest's own, never the printout of its parameter
  # (for a struct, bytes that hold addresses, which differ from build to build).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES LABELS ${label})
endfunction()

# The paper's printed values from data/reference, read by whipple::validation (reference_data),
# and the simulation tests' shared section 8 options and Prony fit, each compiled once.
add_library(whipple_test_reference STATIC reference_data.cpp)
target_link_libraries(whipple_test_reference PUBLIC whipple::validation PRIVATE whipple_options)
target_include_directories(whipple_test_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_library(whipple_test_simulation STATIC test_simulation_support.cpp)
target_link_libraries(whipple_test_simulation PUBLIC whipple::validation PRIVATE whipple_options)
target_include_directories(whipple_test_simulation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

include(${CMAKE_CURRENT_SOURCE_DIR}/fast_test_sources.cmake)
whipple_add_test_program(whipple_tests_fast fast
  SOURCES ${whipple_fast_test_sources}
  LIBRARIES whipple::validation whipple::uncertainty whipple::turns whipple::study whipple::integrators
            whipple::animation SQLite::SQLite3
            nlohmann_json::nlohmann_json whipple_test_reference whipple_test_simulation)
target_compile_definitions(whipple_tests_fast PRIVATE WHIPPLE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# The `whipple` program run as a user runs it, against the libraries.
whipple_add_test_program(whipple_tests_cli cli
  SOURCES test_cli.cpp test_cli_eom.cpp test_cli_uncertainty.cpp test_cli_measured_inertia.cpp test_cli_bode.cpp
          test_cli_modes.cpp test_cli_eigen_compare.cpp test_cli_bicycle_names.cpp
          test_linearization_cli.cpp test_simulation_cli.cpp test_simulation_torques_cli.cpp
          test_turn_cli.cpp test_study_cli.cpp test_animation_cli.cpp
          test_turn_animation_cli.cpp test_study_show_cli.cpp
          test_draw_cli.cpp test_video_cli.cpp test_explore_cli.cpp
  LIBRARIES whipple::validation whipple::uncertainty whipple::turns whipple::study
            nlohmann_json::nlohmann_json SQLite::SQLite3)
# The Python that draws the figures and videos (`draw`, `simulate --video`): the configured one.
if(DEFINED Python3_EXECUTABLE)
  target_compile_definitions(whipple_tests_cli PRIVATE WHIPPLE_TEST_PYTHON="${Python3_EXECUTABLE}")
else()
  target_compile_definitions(whipple_tests_cli PRIVATE WHIPPLE_TEST_PYTHON="python3")
endif()
target_compile_definitions(whipple_tests_cli PRIVATE WHIPPLE_EXECUTABLE="$<TARGET_FILE:whipple>"
                           $<$<BOOL:${WHIPPLE_MPI}>:WHIPPLE_MPIEXEC="${MPIEXEC_EXECUTABLE}">)
add_dependencies(whipple_tests_cli whipple)

# `whipple validate` run whole (every check must pass), the linearization of every bicycle, the
# random starts of both integrators, the study runner.
whipple_add_test_program(whipple_tests_slow slow
  SOURCES test_validate.cpp test_linearization_bicycles.cpp test_simulation_robustness.cpp
          test_simulation_erk.cpp test_simulation_crosswise.cpp test_study_runner.cpp test_study_outcomes.cpp
          test_study_fate.cpp
  LIBRARIES whipple::validation whipple::study nlohmann_json::nlohmann_json whipple_test_reference
            whipple_test_simulation)
target_compile_definitions(whipple_tests_slow PRIVATE WHIPPLE_EXECUTABLE="$<TARGET_FILE:whipple>")
add_dependencies(whipple_tests_slow whipple)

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
    foreach(file test_bicycle test_linear test_response test_uncertainty test_nonlinear test_simulate test_study test_animation test_jupyter test_main test_wheel test_docs)
      add_test(NAME python_${file}
               COMMAND ${Python3_EXECUTABLE} -m pytest -p no:cacheprovider -q ${PROJECT_SOURCE_DIR}/python/tests/${file}.py)
      set_tests_properties(python_${file} PROPERTIES LABELS python TIMEOUT 300
        ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:whipple_python>/..;WHIPPLE_EXECUTABLE=$<TARGET_FILE:whipple>;WHIPPLE_BUILD_DIR=${CMAKE_BINARY_DIR}")
    endforeach()
  endif()
endif()

# The animation page in headless Chromium (pytest and selenium, tests/browser), label browser:
# Debian's chromium, chromium-driver and python3-selenium (.ci/install-dependencies). Where they
# are missing the tests fail rather than skip (docs/animation.md, "Tests").
if(DEFINED Python3_EXECUTABLE)
  set(whipple_browser_python ${Python3_EXECUTABLE})
else()
  set(whipple_browser_python python3)
endif()
# The pages of `simulate --animation` and of `draw` (the bicycle at rest).
foreach(page animation_page draw_page)
  add_test(NAME browser_${page}
           COMMAND ${whipple_browser_python} -m pytest -p no:cacheprovider -q
                   ${CMAKE_CURRENT_SOURCE_DIR}/browser/test_${page}.py)
  set_tests_properties(browser_${page} PROPERTIES LABELS browser TIMEOUT 600
                       ENVIRONMENT "WHIPPLE_EXECUTABLE=$<TARGET_FILE:whipple>")
endforeach()
