// Run before main() of the WebAssembly test programs (--pre-js, tests/wasm/CMakeLists.txt):
// emscripten's getenv reads its own environment (ENV), not node's, so the variables ctest sets
// (WHIPPLE_SHARE_DIR, where whipple::data_directory() looks) are copied into it.
Module['preRun'] = Module['preRun'] || [];
Module['preRun'].push(function() { Object.assign(ENV, process.env); });
