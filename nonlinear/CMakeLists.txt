# whipple::nonlinear: the nonlinear Whipple bicycle (sections 3-4 of the paper): templated
# kinematics, contact constraints and Newton-Euler dynamics (double and ceres::Jet, compiled
# once, here, for the scalars of scalar.hpp), the pitch solve, the split of the rates into
# independent and dependent ones, the equations of motion at a state, the numerical
# linearization and the fit of (5.3). Its runs are whipple::simulation's.
# Depends on whipple::core only, never on whipple::linear.
whipple_add_library(nonlinear
  model.cpp
  kinematics.cpp
  contact.cpp
  dynamics.cpp
  pitch.cpp
  constrained_accelerations.cpp
  eom.cpp
  linearization.cpp
  speed_partition.cpp
  state_from_independent.cpp
)
# The fit of (5.3) needs the Ceres solver, which the WebAssembly build (WHIPPLE_WASM) lacks.
if(NOT WHIPPLE_WASM)
  target_sources(whipple_nonlinear PRIVATE linearization_fit.cpp)
endif()
target_link_libraries(whipple_nonlinear PUBLIC whipple::core Eigen3::Eigen Ceres::ceres)
# The sources that compile the model's templates for the scalars of scalar.hpp (double and the
# Jets; pitch.cpp the Jets only) are the slowest of the build; they compile side by side,
# outside the unity batches.
set_source_files_properties(kinematics.cpp contact.cpp dynamics.cpp pitch.cpp constrained_accelerations.cpp eom.cpp
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
