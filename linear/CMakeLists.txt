# whipple::linear: the linearized model of Meijaard et al. (2007): Appendix A, the matrices
# of (5.3) and their state-space form, eigen-analysis with modes and mode shapes, critical
# speeds, transfer functions.
whipple_add_library(linear
  appendix_a.cpp
  characteristic_polynomial.cpp
  critical_speeds.cpp
  eigen_analysis.cpp
  linear_model.cpp
  mode.cpp
  mode_shape.cpp
  transfer_function.cpp
)
target_link_libraries(whipple_linear PUBLIC whipple::core Eigen3::Eigen)
