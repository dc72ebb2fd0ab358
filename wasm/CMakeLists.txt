# The WebAssembly module of the explorer page (WHIPPLE_WASM only; docs/explore.md): the
# functions of explorer_module.cpp, one JavaScript file with the WebAssembly inlined
# (SINGLE_FILE), a factory WhippleExplorerModule() that runs in the browser and under node.
add_executable(whipple_explorer explorer_module.cpp)
target_link_libraries(whipple_explorer PRIVATE whipple::output whipple::animation whipple_options)
set_target_properties(whipple_explorer PROPERTIES SUFFIX .js)
target_link_options(whipple_explorer PRIVATE --bind -sSINGLE_FILE=1 -sMODULARIZE=1
                    -sEXPORT_NAME=WhippleExplorerModule -sALLOW_MEMORY_GROWTH=1 -sENVIRONMENT=web,node)

# Its tests under node (wasm/tests, node's own test runner), label wasm: against the paper's
# printed values and the native program WHIPPLE_NATIVE_EXECUTABLE (by default that of the
# README's build in build/), built first.
find_program(WHIPPLE_NODE node REQUIRED NO_CMAKE_FIND_ROOT_PATH)
set(WHIPPLE_NATIVE_EXECUTABLE ${PROJECT_SOURCE_DIR}/build/app/whipple CACHE FILEPATH
    "the native whipple program the WebAssembly module is compared with")
add_test(NAME wasm_module COMMAND ${WHIPPLE_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_module.js)
set_tests_properties(wasm_module PROPERTIES LABELS wasm TIMEOUT 300
  ENVIRONMENT "WHIPPLE_EXPLORER_MODULE=$<TARGET_FILE:whipple_explorer>;WHIPPLE_DATA_DIR=${PROJECT_SOURCE_DIR}/data;WHIPPLE_EXECUTABLE=${WHIPPLE_NATIVE_EXECUTABLE}")

# The explorer page in headless Chromium (tests/browser/test_explore_page.py, label browser),
# written by the native program, whose share/whipple links to this module (CMakeLists.txt,
# WHIPPLE_EXPLORER_MODULE).
add_test(NAME browser_explore_page
         COMMAND /usr/bin/python3 -m pytest -p no:cacheprovider -q ${PROJECT_SOURCE_DIR}/tests/browser/test_explore_page.py)
set_tests_properties(browser_explore_page PROPERTIES LABELS browser TIMEOUT 600 DEPENDS wasm_module
                     ENVIRONMENT "WHIPPLE_EXECUTABLE=${WHIPPLE_NATIVE_EXECUTABLE};PYTHONPATH=${PROJECT_SOURCE_DIR}/tests/browser")
