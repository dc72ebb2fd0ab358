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

# Warnings and sanitizers apply to our targets only, through this interface target.
add_library(whipple_options INTERFACE)
target_compile_options(whipple_options INTERFACE -Wall -Wextra $<$<BOOL:${WHIPPLE_WERROR}>:-Werror>)
if(WHIPPLE_SANITIZE)
  target_compile_options(whipple_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(whipple_options INTERFACE -fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS ida nvecserial sunmatrixdense sunlinsoldense)
find_package(Ceres 2.1 REQUIRED)
# Debian's Ceres export names the static libceres.a; link the shared one (dependencies.md).
set_target_properties(Ceres::ceres PROPERTIES IMPORTED_LOCATION_RELEASE /usr/lib/x86_64-linux-gnu/libceres.so)

# The data folder the programs read their reference values and bicycles from.
set(WHIPPLE_DATA_DIR "${PROJECT_SOURCE_DIR}/data")

add_subdirectory(core)
add_subdirectory(linear)
add_subdirectory(nonlinear)
add_subdirectory(validation)
add_subdirectory(app)

if(WHIPPLE_BUILD_TESTS)
  find_package(GTest CONFIG REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
if(WHIPPLE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
