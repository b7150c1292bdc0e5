# app: the `radlab` command. Parses the command line in one place (cli_options), runs one
# command, and turns radlab::Error into "error: SUBJECT: what is wrong" and exit 1.
add_library(radlab_app_lib
  bench_command.cpp
  bench_reference.cpp
  bench_report.cpp
  bench_runs.cpp
  bench_scale.cpp
  bench_skips.cpp
  bench_trace_speed.cpp
  cli_options.cpp
  generate_command.cpp
  radiosity_field.cpp
  radiosity_pipeline.cpp
  raytraced_view.cpp
  scene_setup.cpp
  viewer_controls.cpp
  orbit_camera.cpp
  progressive_session.cpp
  render_command.cpp
  solve_command.cpp
  solve_invalidation.cpp
  step_comparison.cpp
  time_budget.cpp
  view_command.cpp
  viewer_panels.cpp
)
target_link_libraries(radlab_app_lib
  PUBLIC radlab_gl radlab_radiosity radlab_raytrace
  PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::imgui)

add_executable(radlab main.cpp)
target_link_libraries(radlab PRIVATE radlab_app_lib)
# The binary sits at the top of the build folder, where the README's commands look for it.
set_target_properties(radlab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(radlab_app_lib PRIVATE
  RADLAB_VERSION="${PROJECT_VERSION}"
  RADLAB_DEFAULT_SCENE="${PROJECT_SOURCE_DIR}/assets/cornell_box.gltf")
