# whipple::core: bicycle parameters (struct, field table, validation, readers and writers,
# built-in bicycles). Depends on nothing of ours.
add_library(whipple_core
  builtin_bicycles.cpp
  load_bicycle.cpp
  nearest_name.cpp
  number_text.cpp
  parameter_collector.cpp
  parameter_error.cpp
  parameter_file.cpp
  parameters_json.cpp
  parameters_text.cpp
  validate_parameters.cpp
)
add_library(whipple::core ALIAS whipple_core)
target_include_directories(whipple_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(whipple_core
  PUBLIC Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json whipple_options)
target_compile_features(whipple_core PUBLIC cxx_std_20)
