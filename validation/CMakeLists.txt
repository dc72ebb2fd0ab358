# whipple::validation: the paper reproduced. The checks of whipple against the paper's
# printed values (data/reference), the figures, and the report files of `whipple validate`.
whipple_add_library(validation
  linear_checks.cpp
  linear_figures.cpp
  linear_response.cpp
  linearization_check.cpp
  linearization_checks.cpp
  nonlinear_checks.cpp
  nonlinear_figures.cpp
  oscillation.cpp
  paper_values.cpp
  report.cpp
  report_cells.cpp
  report_json.cpp
  report_markdown.cpp
  validate.cpp
)
target_link_libraries(whipple_validation
  PUBLIC whipple::linear whipple::simulation
  PRIVATE whipple::animation $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
