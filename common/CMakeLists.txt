# whipple::common: what every layer shares: the exception base and the always-on check,
# numbers and ranges of them as text, printable text for messages, atomic file writing,
# where the installed data is found, the figures drawn by plot_figures.py, the version and
# the commit built from.
# Depends on nothing of ours.
whipple_add_library(common
  atomic_file.cpp
  build_info.cpp
  check.cpp
  csv.cpp
  figures.cpp
  installation.cpp
  number_text.cpp
  printable_text.cpp
  value_range.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/source_commit.cpp
)
target_link_libraries(whipple_common PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
# The version, fixed at configure time, in a generated public header.
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/whipple/common/version.hpp @ONLY)
target_include_directories(whipple_common PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/whipple/common/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/whipple/common)

# The commit whipple names (the validation report, a study's database), fixed at configure time, with " (modified)" when tracked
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
