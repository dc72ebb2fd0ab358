# whipple::common: what every layer shares: the exception base and the always-on check,
# numbers as text, printable text for messages, atomic file writing, where the installed data
# is found, the version.
# Depends on nothing of ours.
whipple_add_library(common
  atomic_file.cpp
  check.cpp
  installation.cpp
  number_text.cpp
  printable_text.cpp
)
# The version, fixed at configure time, in a generated public header.
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/whipple/common/version.hpp @ONLY)
target_include_directories(whipple_common PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/whipple/common/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/whipple/common)
