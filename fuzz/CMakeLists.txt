# libFuzzer targets of the parameter readers, built with clang in a build of their own
# (WHIPPLE_FUZZERS=ON; fuzz/run.sh builds and runs them): the readers and everything they
# call are compiled with the fuzzer's coverage and with ASan and UBSan.
function(whipple_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE whipple::core whipple_options)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

whipple_add_fuzzer(fuzz_parameters_text)
whipple_add_fuzzer(fuzz_parameters_json)
