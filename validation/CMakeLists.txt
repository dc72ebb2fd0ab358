# whipple::validation: the paper reproduced. The checks of whipple against the paper's
# printed values (data/reference), the figures, and the report files of `whipple validate`.
whipple_add_library(validation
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
  ${CMAKE_CURRENT_BINARY_DIR}/source_commit.cpp
)
target_link_libraries(whipple_validation
  PUBLIC whipple::linear whipple::nonlinear
  PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)

# The commit the report names, fixed at configure time, with " (modified)" when tracked
# files differed from it then. A new commit re-runs the configure step (HEAD and the branch
# it names are configure dependencies), so the report never names a stale commit.
find_package(Git QUIET)
set(WHIPPLE_COMMIT "unknown")
if(GIT_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_result)
  if(git_result EQUAL 0)
    set(WHIPPLE_COMMIT ${commit})
    execute_process(COMMAND ${GIT_EXECUTABLE} status --porcelain --untracked-files=no
                    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE changes ERROR_QUIET)
    if(NOT changes STREQUAL "")
      string(APPEND WHIPPLE_COMMIT " (modified)")
    endif()
    execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --git-path HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                    OUTPUT_VARIABLE head_file OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    execute_process(COMMAND ${GIT_EXECUTABLE} symbolic-ref -q HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                    OUTPUT_VARIABLE branch OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --git-path packed-refs WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                    OUTPUT_VARIABLE packed_file OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    set(watched ${head_file} ${packed_file})
    if(NOT branch STREQUAL "")
      execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --git-path ${branch} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                      OUTPUT_VARIABLE branch_file OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
      list(APPEND watched ${branch_file})
    endif()
    foreach(file IN LISTS watched)
      cmake_path(ABSOLUTE_PATH file BASE_DIRECTORY ${PROJECT_SOURCE_DIR})
      if(EXISTS ${file})
        set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
      endif()
    endforeach()
  endif()
endif()
configure_file(source_commit.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/source_commit.cpp @ONLY)
