# The Python package `whipple` (pybind11, docs/python.md): the libraries with numpy arrays,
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
# The package `whipple` (python/whipple: __init__.py takes every name of the extension
# whipple._whipple; __main__.py runs the `whipple` program, whose path _program.py gives),
# importable from this folder of the build tree and installed as a folder of the packages.
set(package ${CMAKE_CURRENT_BINARY_DIR}/whipple)
set_target_properties(whipple_python PROPERTIES OUTPUT_NAME _whipple LIBRARY_OUTPUT_DIRECTORY ${package})
target_include_directories(whipple_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(whipple_python PRIVATE whipple::animation whipple::output whipple::study whipple_options)
set(package_files whipple/__init__.py whipple/__main__.py)
foreach(file IN LISTS package_files)
  configure_file(${file} ${CMAKE_CURRENT_BINARY_DIR}/${file} COPYONLY)
endforeach()
# In the build tree the package's share folder is the build's (share/whipple: the data, the
# viewer), found as an installed wheel's is (whipple/__init__.py); setup.py copies the real one.
file(CREATE_LINK ${PROJECT_BINARY_DIR}/share ${package}/share SYMBOLIC)
set(program_comment "# The `whipple` program that `python3 -m whipple` runs: relative to this folder, or absolute.")
# In the build tree the program of this build; installed, the program installed beside it
# (its path relative to the package's folder, so that the installed files name no build path).
file(GENERATE OUTPUT ${package}/_program.py CONTENT "${program_comment}\nPROGRAM = \"$<TARGET_FILE:whipple>\"\n")
file(RELATIVE_PATH installed_program /prefix/${WHIPPLE_PYTHON_INSTALL_DIR}/whipple /prefix/${CMAKE_INSTALL_BINDIR}/whipple)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/install/_program.py "${program_comment}\nPROGRAM = \"${installed_program}\"\n")
install(TARGETS whipple_python LIBRARY DESTINATION ${WHIPPLE_PYTHON_INSTALL_DIR}/whipple)
install(FILES ${package_files} ${CMAKE_CURRENT_BINARY_DIR}/install/_program.py
        DESTINATION ${WHIPPLE_PYTHON_INSTALL_DIR}/whipple)
