# whipple::output: whipple's results as JSON documents and CSV tables, one definition of
# each, for the `whipple` command's output and the Python module's dictionaries and arrays.
# The WebAssembly build (WHIPPLE_WASM) has the documents of the linear model and of a run only.
set(run_documents json_text.cpp linear_json.cpp simulation_json.cpp)
if(WHIPPLE_WASM)
  whipple_add_library(output ${run_documents})
  target_link_libraries(whipple_output PUBLIC whipple::linear whipple::simulation nlohmann_json::nlohmann_json)
  return()
endif()
whipple_add_library(output
  ${run_documents}
  bode_json.cpp
  modes_json.cpp
  uncertainty_json.cpp
  nonlinear_json.cpp
  stability_map_json.cpp
  turn_families_json.cpp
  trajectory_columns.cpp
)
target_link_libraries(whipple_output PUBLIC whipple::validation whipple::turns whipple::uncertainty nlohmann_json::nlohmann_json)
