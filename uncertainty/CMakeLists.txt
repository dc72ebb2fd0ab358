# whipple::uncertainty: the parameters' standard uncertainties propagated to the critical
# speeds and eigenvalues of the linearized model, to first order (exact derivatives by
# ceres::Jet) and by Monte Carlo on threads. Depends on whipple::linear.
whipple_add_library(uncertainty
  first_order.cpp
  monte_carlo.cpp
)
target_link_libraries(whipple_uncertainty PUBLIC whipple::linear PRIVATE Ceres::ceres Threads::Threads)
