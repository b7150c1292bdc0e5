# app: the `radlab` command. Parses the command line in one place (cli_options), runs one
# command, and turns radlab::Error into "error: SUBJECT: what is wrong" and exit 1.
add_library(radlab_app_lib
  # The commands, and the one place their options are parsed.
  cli_options.cpp
  cli_option_groups.cpp
  sky_options.cpp
  generate_command.cpp
  render_command.cpp
  render_compare.cpp
  render_gouraud.cpp
  render_traced.cpp
  solve_command.cpp
  # The scene -> solve -> field -> image pipeline that commands, viewer and bench share.
  pipeline/pixel_light_choice.cpp
  pipeline/pixel_light_probe.cpp
  pipeline/radiosity_field.cpp
  pipeline/radiosity_pipeline.cpp
  pipeline/scene_setup.cpp
  pipeline/stage_costs.cpp
  pipeline/time_budget.cpp
  # The interactive viewer: its frame loop, session, controls and panels (ImGui only in
  # viewer_panels.cpp).
  viewer/orbit_camera.cpp
  viewer/plot_axis.cpp
  viewer/progressive_session.cpp
  viewer/raytraced_view.cpp
  viewer/solve_invalidation.cpp
  viewer/step_comparison.cpp
  viewer/view_command.cpp
  viewer/viewer_controls.cpp
  viewer/viewer_panels.cpp
  # radlab bench: the error-against-time grid, its references and report, and the suites.
  bench/bench_command.cpp
  bench/bench_cost_model.cpp
  bench/bench_process.cpp
  bench/bench_reference.cpp
  bench/bench_report.cpp
  bench/bench_runs.cpp
  bench/bench_scale.cpp
  bench/bench_skips.cpp
  bench/bench_time_limit.cpp
  bench/bench_trace_speed.cpp
)
target_link_libraries(radlab_app_lib
  PUBLIC radlab_gl radlab_radiosity radlab_raytrace
  PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::imgui Eigen3::Eigen)

add_executable(radlab main.cpp)
target_link_libraries(radlab PRIVATE radlab_app_lib)
# The binary sits at the top of the build folder, where the README's commands look for it.
set_target_properties(radlab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(radlab_app_lib PRIVATE
  RADLAB_VERSION="${PROJECT_VERSION}"
  RADLAB_DEFAULT_SCENE="${PROJECT_SOURCE_DIR}/assets/cornell_box.gltf")
