# A project that uses an installed whipple: configure with
#   cmake -S examples -B build-example -DCMAKE_PREFIX_PATH=<whipple's install prefix>
cmake_minimum_required(VERSION 3.25)
project(whipple_example LANGUAGES CXX)

find_package(whipple 0.1 REQUIRED)

add_executable(benchmark_bicycle benchmark_bicycle.cpp)
target_link_libraries(benchmark_bicycle PRIVATE whipple::linear whipple::simulation)
