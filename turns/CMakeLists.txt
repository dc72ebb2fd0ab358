# whipple::turns: steady turns of the nonlinear Whipple bicycle (constant lean, steer, pitch
# and wheel rates), found from the model's own equations of motion, with the linearization
# about each and its eigenvalues, and the families of turns traced by continuation.
# Depends on whipple::nonlinear, and on whipple::linear for Brent's method.
whipple_add_library(turns
  turn_equations.cpp
  steady_turn.cpp
  turn_stability.cpp
  turn_search.cpp
  turn_families.cpp
  speed_held_stability.cpp
  upright_branch.cpp
  boundary_tracing.cpp
  stability_map.cpp
)
target_link_libraries(whipple_turns PUBLIC whipple::nonlinear whipple::linear)
