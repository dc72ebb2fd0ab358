# whipple_add_library(<folder> <sources...>): the library of one folder, target
# whipple_<folder> (alias and exported name whipple::<folder>). Its public headers are
# <folder>/include/whipple/<folder>/*.hpp, included as "whipple/<folder>/<name>.hpp" and
# installed; headers beside the sources are private to the folder (its sources include them by
# name alone; tests may use them).
function(whipple_add_library folder)
  set(target whipple_${folder})
  add_library(${target} ${ARGN})
  add_library(whipple::${folder} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${folder})
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:whipple_options>)
  install(TARGETS ${target} EXPORT whipple_targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
