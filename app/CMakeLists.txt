# The `whipple` command: a thin front end over the libraries. Each subcommand's work and its
# registration with CLI11 are in its own file (the option helpers they share in
# cli_options.cpp); main.cpp assembles them.
add_executable(whipple
  main.cpp
  cli_options.cpp
  speed_list.cpp
  text_format.cpp
  linear_commands.cpp
  bode_command.cpp
  modes_command.cpp
  eigen_comparison.cpp
  figure_output.cpp
  uncertainty_commands.cpp
  linearize_command.cpp
  validate_command.cpp
  simulate_command.cpp
  simulate_inputs.cpp
  animation_output.cpp
  eom_command.cpp
  study_command.cpp
  study_show.cpp
  contact_forces_output.cpp
  bicycle_model.cpp
  bicycle_loading.cpp
  turn_output.cpp
  turn_command.cpp
  turn_animation.cpp
  turns_command.cpp
  stability_map_command.cpp
  turn_figures.cpp
  progress_meter.cpp
  draw_command.cpp
  explore_command.cpp
  scratch_directory.cpp
  video_output.cpp
)
target_include_directories(whipple PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(whipple PRIVATE whipple::output whipple::study whipple::animation nlohmann_json::nlohmann_json CLI11::CLI11 whipple_options)
install(TARGETS whipple RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
