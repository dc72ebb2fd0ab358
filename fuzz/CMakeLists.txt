# libFuzzer targets of the files whipple reads (parameter files, the reference values, input
# tables), built with clang in a build of their own (WHIPPLE_FUZZERS=ON; fuzz/run.sh builds
# and runs them): the readers and everything they call are compiled with the fuzzer's
# coverage and with ASan and UBSan.
function(whipple_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE whipple::core whipple_options)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

whipple_add_fuzzer(fuzz_parameters_text)
whipple_add_fuzzer(fuzz_parameters_json)

# The reference values' readers, compiled here from their one source file: the rest of
# whipple::validation (the linear and nonlinear models) is not part of this build.
whipple_add_fuzzer(fuzz_reference_json)
target_sources(fuzz_reference_json PRIVATE ${PROJECT_SOURCE_DIR}/validation/paper_values.cpp)
target_include_directories(fuzz_reference_json PRIVATE ${PROJECT_SOURCE_DIR}/validation/include)
target_link_libraries(fuzz_reference_json PRIVATE nlohmann_json::nlohmann_json)

# The input tables' reader, compiled here from its two source files: the rest of
# whipple::simulation (the runs, the model and its integrators) is not part of this build.
whipple_add_fuzzer(fuzz_input_table)
target_sources(fuzz_input_table PRIVATE ${PROJECT_SOURCE_DIR}/simulation/input_table.cpp
                                        ${PROJECT_SOURCE_DIR}/simulation/input_interpolation.cpp)
target_include_directories(fuzz_input_table PRIVATE ${PROJECT_SOURCE_DIR}/simulation/include
                                                    ${PROJECT_SOURCE_DIR}/nonlinear/include)
