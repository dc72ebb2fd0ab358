# whipple::validation: the paper reproduced. The checks of whipple against the paper's
# printed values (data/reference), the figures, and the report files of `whipple validate`.
add_library(whipple_validation
  atomic_file.cpp
  build_info.cpp
  figures.cpp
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
add_library(whipple::validation ALIAS whipple_validation)
target_link_libraries(whipple_validation
  PUBLIC whipple::linear
  PRIVATE nlohmann_json::nlohmann_json whipple_options)
target_link_libraries(whipple_validation PUBLIC whipple::nonlinear)  # linearization_check

# The commit at configure time, the fallback when git cannot be run at run time.
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} rev-parse HEAD
                OUTPUT_VARIABLE WHIPPLE_CONFIGURE_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE git_result)
if(NOT git_result EQUAL 0)
  set(WHIPPLE_CONFIGURE_COMMIT "")
endif()
target_compile_definitions(whipple_validation
  PUBLIC WHIPPLE_REFERENCE_DIR="${WHIPPLE_DATA_DIR}/reference"
  PRIVATE WHIPPLE_VERSION="${PROJECT_VERSION}"
          WHIPPLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
          WHIPPLE_CONFIGURE_COMMIT="${WHIPPLE_CONFIGURE_COMMIT}"
          WHIPPLE_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_figures.py")
