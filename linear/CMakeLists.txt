# whipple::linear: the linearized model of Meijaard et al. (2007): Appendix A, the matrices
# of (5.3) and their state-space form, eigen-analysis with modes, critical speeds.
add_library(whipple_linear
  appendix_a.cpp
  characteristic_polynomial.cpp
  critical_speeds.cpp
  eigen_analysis.cpp
  linear_model.cpp
  mode.cpp
)
add_library(whipple::linear ALIAS whipple_linear)
target_link_libraries(whipple_linear PUBLIC whipple::core Eigen3::Eigen PRIVATE whipple_options)
