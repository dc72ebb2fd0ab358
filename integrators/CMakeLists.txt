# whipple::integrators: integrators that know nothing of the bicycle. The DAE integrator
# F(t, y, y') = 0 over SUNDIALS IDA (RAII owners of its objects, its own LU linear solver,
# callbacks that never let an exception cross into C) and the explicit DOP853 integrator of an
# ODE with dense output and root finding. Depends on whipple::common only.
whipple_add_library(integrators erk_integrator.cpp)
target_link_libraries(whipple_integrators PUBLIC whipple::common)
# SUNDIALS is private: only this folder's sources and private headers include it. The
# WebAssembly build (WHIPPLE_WASM) has the explicit integrator alone.
if(NOT WHIPPLE_WASM)
  target_sources(whipple_integrators PRIVATE ida_handles.cpp ida_lu_solver.cpp ida_integrator.cpp)
  target_link_libraries(whipple_integrators
    PRIVATE SUNDIALS::ida SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)
endif()
