# whipple::nonlinear: the nonlinear Whipple bicycle (sections 3-4 of the paper): templated
# kinematics, contact constraints and Newton-Euler dynamics (double and ceres::Jet), the
# pitch solve, the equations of motion at a state, the index-1 DAE and its IDA integration.
# Depends on whipple::core only, never on whipple::linear.
add_library(whipple_nonlinear
  model.cpp
  constraint_projection.cpp
  ida_handles.cpp
  ida_integrator.cpp
  initial_conditions.cpp
  simulation.cpp
  simulation_options.cpp
  speed_partition.cpp
  trajectory.cpp
)
add_library(whipple::nonlinear ALIAS whipple_nonlinear)
target_link_libraries(whipple_nonlinear
  PUBLIC whipple::core Eigen3::Eigen Ceres::ceres
         SUNDIALS::ida SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense
  PRIVATE whipple_options)
target_compile_features(whipple_nonlinear PUBLIC cxx_std_20)
# The numerical linearization and the fit of (5.3).
target_sources(whipple_nonlinear PRIVATE linearization.cpp linearization_fit.cpp)
