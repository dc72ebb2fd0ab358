cmake_minimum_required(VERSION 3.25)
project(whipple VERSION 0.1.0 DESCRIPTION "The Whipple bicycle model: linear benchmark and nonlinear simulator" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WHIPPLE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WHIPPLE_WERROR "Treat compiler warnings as errors" OFF)
option(WHIPPLE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(WHIPPLE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(WHIPPLE_MPI "Spread studies over MPI ranks (needs an MPI implementation: Open MPI)" ON)
option(WHIPPLE_FUZZERS "Build only the libFuzzer targets of the file readers (fuzz/), with clang" OFF)
option(WHIPPLE_WASM "Build only the WebAssembly module of `whipple explore` (wasm/), with emscripten (emcmake cmake)" OFF)

# Warnings and sanitizers apply to our targets only, through this interface target.
add_library(whipple_options INTERFACE)
target_compile_options(whipple_options INTERFACE -Wall -Wextra $<$<BOOL:${WHIPPLE_WERROR}>:-Werror>
  # __FILE__ and debug information relative to the source and build roots: no path of this
  # machine inside a built file.
  -ffile-prefix-map=${PROJECT_BINARY_DIR}/= -ffile-prefix-map=${PROJECT_SOURCE_DIR}/=)
if(WHIPPLE_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "WHIPPLE_FUZZERS needs clang's libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  target_compile_options(whipple_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(whipple_options INTERFACE -fsanitize=address,undefined)
endif()
if(WHIPPLE_SANITIZE)
  target_compile_options(whipple_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(whipple_options INTERFACE -fsanitize=address,undefined)
endif()

# Unity builds, batches of 16 sources, unless the configure sets CMAKE_UNITY_BUILD or
# CMAKE_UNITY_BUILD_BATCH_SIZE: most sources spend their compile time in the same headers
# (Eigen, nlohmann-json, GoogleTest, pybind11) and their templates, which a batch parses and
# instantiates once. So names local to a source (its anonymous namespace) must differ from
# those of the other sources of its target.
if(NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
endif()
if(NOT DEFINED CMAKE_UNITY_BUILD_BATCH_SIZE)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 16)
endif()

# The WebAssembly build (wasm/, docs/explore.md): a build of its own with em++, of the libraries
# the explicit run needs and nothing that needs SUNDIALS, SQLite or the Ceres solver.
if(WHIPPLE_WASM)
  include(cmake/WhippleWasm.cmake)
  return()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS ida nvecserial sunmatrixdense sunlinsoldense)
find_package(Ceres 2.1 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)
if(WHIPPLE_MPI)
  find_package(MPI COMPONENTS CXX REQUIRED)
endif()

include(GNUInstallDirs)
include(cmake/WhippleLibrary.cmake)

# The Python module (python/), where pybind11 and Python's headers are: for Debian's
# /usr/bin/python3 unless Python3_EXECUTABLE names another. Not with the sanitizers (the
# interpreter would need their run-time libraries preloaded) nor the fuzz targets.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
if(NOT WHIPPLE_SANITIZE AND NOT WHIPPLE_FUZZERS)
  find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
  find_package(pybind11 2.10 CONFIG QUIET)
endif()
if(Python3_FOUND AND pybind11_FOUND)
  set(whipple_python_default ON)
else()
  set(whipple_python_default OFF)
endif()
option(WHIPPLE_PYTHON "Build the Python module (pybind11; default: on where pybind11 and Python are found)"
       ${whipple_python_default})
if(WHIPPLE_PYTHON)
  if(WHIPPLE_SANITIZE OR WHIPPLE_FUZZERS)
    message(FATAL_ERROR "WHIPPLE_PYTHON: not with WHIPPLE_SANITIZE or WHIPPLE_FUZZERS (Python would need their run-time libraries preloaded)")
  endif()
  if(NOT (Python3_FOUND AND pybind11_FOUND))
    message(FATAL_ERROR "WHIPPLE_PYTHON needs Python 3 with its headers and pybind11 (Debian: python3-dev pybind11-dev)")
  endif()
  # The static libraries are linked into the module. Without semantic interposition, which no
  # library of ours needs, position-independent code still inlines and calls directly.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  target_compile_options(whipple_options INTERFACE -fno-semantic-interposition)
  # Where Debian's Python looks under the prefixes /usr and /usr/local (both are on its path);
  # under any other prefix, the folder goes on PYTHONPATH.
  set(WHIPPLE_PYTHON_INSTALL_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages CACHE STRING
      "where cmake --install puts the Python module, relative to the prefix")
endif()

# The installed data (bicycles, the paper's values), plot script and animation page template
# (animation/viewer.html), <prefix>/share/whipple.
# The build tree mirrors it (links to the sources), so that programs find it the same way
# built or installed: ../share/whipple from the folder of the program (whipple/common/installation.hpp).
set(WHIPPLE_SHARE_DESTINATION ${CMAKE_INSTALL_DATADIR}/whipple)
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/whipple)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/data ${PROJECT_BINARY_DIR}/share/whipple/data SYMBOLIC)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/validation/plot_figures.py
     ${PROJECT_BINARY_DIR}/share/whipple/plot_figures.py SYMBOLIC)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/animation/viewer.html ${PROJECT_BINARY_DIR}/share/whipple/viewer.html SYMBOLIC)
# The explorer page (`whipple explore`, docs/explore.md): its template, and the WebAssembly
# module the WHIPPLE_WASM build makes (a link that dangles until that build has run).
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/animation/explorer.html ${PROJECT_BINARY_DIR}/share/whipple/explorer.html SYMBOLIC)
set(WHIPPLE_EXPLORER_MODULE ${PROJECT_SOURCE_DIR}/build-wasm/wasm/whipple_explorer.js CACHE FILEPATH
    "the WebAssembly module of the explorer page, from the WHIPPLE_WASM build (docs/explore.md)")
file(CREATE_LINK ${WHIPPLE_EXPLORER_MODULE} ${PROJECT_BINARY_DIR}/share/whipple/whipple_explorer.js SYMBOLIC)
# The side view of `whipple draw` and the videos of `simulate --video`, which plot_figures.py imports.
foreach(script side_view.py run_video.py)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/animation/${script} ${PROJECT_BINARY_DIR}/share/whipple/${script} SYMBOLIC)
endforeach()
install(DIRECTORY data/ DESTINATION ${WHIPPLE_SHARE_DESTINATION}/data)
install(PROGRAMS validation/plot_figures.py DESTINATION ${WHIPPLE_SHARE_DESTINATION})
install(FILES ${WHIPPLE_EXPLORER_MODULE} DESTINATION ${WHIPPLE_SHARE_DESTINATION} OPTIONAL)
install(FILES animation/viewer.html animation/explorer.html animation/side_view.py animation/run_video.py DESTINATION ${WHIPPLE_SHARE_DESTINATION})

add_subdirectory(common)
add_subdirectory(core)
if(WHIPPLE_FUZZERS)  # the readers and their fuzz targets only
  add_subdirectory(fuzz)
  return()
endif()
add_subdirectory(linear)
add_subdirectory(uncertainty)
add_subdirectory(nonlinear)
add_subdirectory(integrators)
add_subdirectory(simulation)
add_subdirectory(animation)
add_subdirectory(validation)
add_subdirectory(study)
add_subdirectory(turns)
add_subdirectory(output)
add_subdirectory(app)
if(WHIPPLE_PYTHON)
  add_subdirectory(python)
endif()

# The CMake package: find_package(whipple) gives whipple::common, ::core, ::linear,
# ::uncertainty, ::nonlinear, ::integrators, ::simulation, ::animation, ::validation, ::study,
# ::turns and ::output, with their dependencies found by find_dependency.
include(CMakePackageConfigHelpers)
set(WHIPPLE_CMAKE_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/whipple)
install(EXPORT whipple_targets NAMESPACE whipple:: FILE whipple-targets.cmake DESTINATION ${WHIPPLE_CMAKE_DESTINATION})
configure_package_config_file(cmake/whipple-config.cmake.in ${PROJECT_BINARY_DIR}/whipple-config.cmake
                              INSTALL_DESTINATION ${WHIPPLE_CMAKE_DESTINATION})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/whipple-config-version.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/whipple-config.cmake ${PROJECT_BINARY_DIR}/whipple-config-version.cmake
        DESTINATION ${WHIPPLE_CMAKE_DESTINATION})
install(FILES LICENSE README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

if(WHIPPLE_BUILD_TESTS)
  find_package(GTest CONFIG REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
if(WHIPPLE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
