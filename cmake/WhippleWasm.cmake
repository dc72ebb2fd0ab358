# The WebAssembly build (WHIPPLE_WASM, docs/explore.md): configured by emscripten's CMake
# wrapper, `emcmake cmake -S . -B build-wasm -DWHIPPLE_WASM=ON`. It compiles the libraries of
# the explicit run only: common, core, linear, nonlinear (without the fit of (5.3), which needs
# the Ceres solver), integrators (DOP853 only) and simulation (without the IDA driver), and the
# animation pages' data and the JSON documents of output/ that do not need validation/, turns/
# or uncertainty/; then the
# module of the explorer page (wasm/) and its tests under node, and the fast label's GoogleTest
# programs that need nothing else (tests/wasm), also under node.
if(NOT EMSCRIPTEN)
  message(FATAL_ERROR "WHIPPLE_WASM needs emscripten's em++: configure with emcmake cmake -DWHIPPLE_WASM=ON")
endif()

# C++ exceptions carry whipple's errors (whipple::Error): emscripten ignores them unless every
# object and the link ask for them.
target_compile_options(whipple_options INTERFACE -fwasm-exceptions)
target_link_options(whipple_options INTERFACE -fwasm-exceptions)

# Header-only dependencies from the host's Debian packages (libeigen3-dev, nlohmann-json3-dev
# and ceres::Jet of libceres-dev), seen through a folder of links: the host's /usr/include
# itself would put its C library ahead of emscripten's.
set(host_include ${PROJECT_BINARY_DIR}/host-include)
file(MAKE_DIRECTORY ${host_include})
foreach(header_folder /usr/include/eigen3/Eigen /usr/include/nlohmann /usr/include/ceres)
  if(NOT EXISTS ${header_folder})
    message(FATAL_ERROR "WHIPPLE_WASM: ${header_folder} is missing (.ci/install-dependencies installs it)")
  endif()
  cmake_path(GET header_folder FILENAME name)
  file(CREATE_LINK ${header_folder} ${host_include}/${name} SYMBOLIC)
endforeach()
foreach(target Eigen3::Eigen nlohmann_json::nlohmann_json Ceres::ceres)
  add_library(${target} INTERFACE IMPORTED)
  set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${host_include})
endforeach()

enable_testing()
include(GNUInstallDirs)
include(cmake/WhippleLibrary.cmake)
foreach(folder common core linear nonlinear integrators simulation animation output wasm tests/wasm)
  add_subdirectory(${folder})
endforeach()
