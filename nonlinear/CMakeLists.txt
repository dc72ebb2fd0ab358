# whipple::nonlinear: the nonlinear Whipple bicycle (sections 3-4 of the paper): templated
# kinematics, contact constraints and Newton-Euler dynamics (double and ceres::Jet, compiled
# once, here, for the scalars of scalar.hpp), the pitch solve, the equations of motion at a
# state, the index-1 DAE and its IDA integration, the ODE in independent coordinates and its
# explicit integration (DOP853), input tables of applied torques, the numerical linearization and the
# fit of (5.3).
# Depends on whipple::core only, never on whipple::linear.
whipple_add_library(nonlinear
  model.cpp
  kinematics.cpp
  contact.cpp
  dynamics.cpp
  pitch.cpp
  constrained_accelerations.cpp
  eom.cpp
  dae_residual.cpp
  ida_handles.cpp
  ida_integrator.cpp
  ida_lu_solver.cpp
  initial_conditions.cpp
  linearization.cpp
  linearization_fit.cpp
  simulation.cpp
  simulation_options.cpp
  input_table.cpp
  input_interpolation.cpp
  ida_simulation.cpp
  erk_simulation.cpp
  erk_integrator.cpp
  ode_model.cpp
  speed_partition.cpp
  state_from_independent.cpp
  trajectory.cpp
)
# SUNDIALS is private: only the integrator's sources (and its private headers) include it.
target_link_libraries(whipple_nonlinear
  PUBLIC whipple::core Eigen3::Eigen Ceres::ceres
  PRIVATE SUNDIALS::ida SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)
# The sources that compile the model's templates for the scalars of scalar.hpp (double and the
# Jets; pitch.cpp the Jets only) are the slowest of the build; they compile side by side,
# outside the unity batches.
set_source_files_properties(kinematics.cpp contact.cpp dynamics.cpp pitch.cpp constrained_accelerations.cpp eom.cpp
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
