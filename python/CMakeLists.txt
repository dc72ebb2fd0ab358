# The Python module `whipple` (pybind11, docs/python.md): the libraries with numpy arrays,
# built by this build (importable from this folder of the build tree) and installed into the
# packages of the Python it was built for.
pybind11_add_module(whipple_python NO_EXTRAS  # no LTO: the libraries linked in are not LTO objects
  module.cpp
  arrays.cpp
  python_json.cpp
  python_error.cpp
  html.cpp
  error_bindings.cpp
  bicycle_bindings.cpp
  linear_bindings.cpp
  uncertainty_bindings.cpp
  nonlinear_bindings.cpp
  simulation_bindings.cpp
  study_bindings.cpp
)
set_target_properties(whipple_python PROPERTIES OUTPUT_NAME whipple)
target_include_directories(whipple_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(whipple_python PRIVATE whipple::animation whipple::output whipple::study whipple_options)
install(TARGETS whipple_python LIBRARY DESTINATION ${WHIPPLE_PYTHON_INSTALL_DIR})
