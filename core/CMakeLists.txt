# whipple::core: bicycle parameters (struct, field table, validation, readers and writers,
# built-in bicycles). Depends on whipple::common.
whipple_add_library(core
  builtin_bicycles.cpp
  inertia_violations.cpp
  load_bicycle.cpp
  nearest_name.cpp
  parameter_collector.cpp
  parameter_error.cpp
  parameter_file.cpp
  parameters_json.cpp
  parameters_text.cpp
  principal_moments.cpp
  validate_parameters.cpp
)
target_link_libraries(whipple_core
  PUBLIC whipple::common Eigen3::Eigen
  PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
