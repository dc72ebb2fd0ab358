# whipple::animation: a run as a 3D animation in one self-contained web page. The drawn bodies'
# world transforms at each sample from the model's own kinematics (scene_pose.hpp), their
# shapes from the parameters (body_shapes.hpp), the samples a page keeps (page_samples.hpp),
# the page's data (animation_data.hpp) and the page itself: viewer.html with three.js inlined
# (animation_page.hpp); the explorer page, which runs the model in the browser (explorer_page.hpp,
# explorer.html). Depends on whipple::simulation (and through it whipple::nonlinear).
whipple_add_library(animation
  scene_pose.cpp
  body_shapes.cpp
  page_samples.cpp
  animation_data.cpp
  animation_page.cpp
  explorer_page.cpp
  page_files.cpp
  inertia_ellipsoid.cpp
  rest_drawing.cpp
  rest_run.cpp
)
target_link_libraries(whipple_animation PUBLIC whipple::simulation
  PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
