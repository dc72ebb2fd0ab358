# whipple::output: whipple's results as JSON documents and CSV tables, one definition of
# each, for the `whipple` command's output and the Python module's dictionaries and arrays.
whipple_add_library(output
  json_text.cpp
  linear_json.cpp
  bode_json.cpp
  modes_json.cpp
  uncertainty_json.cpp
  nonlinear_json.cpp
  stability_map_json.cpp
  trajectory_columns.cpp
)
target_link_libraries(whipple_output PUBLIC whipple::validation whipple::turns whipple::uncertainty nlohmann_json::nlohmann_json)
