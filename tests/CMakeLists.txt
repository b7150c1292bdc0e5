# radlab's tests: GoogleTest executables, one per library, run through CTest.
# Test data lives beside the tests (tests/data, tests/golden); nothing here reads ../shared.
include(GoogleTest)

set(RADLAB_TEST_DEFINITIONS
  RADLAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  RADLAB_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  RADLAB_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
  RADLAB_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/output)

# Under RADLAB_SANITIZE, Mesa's own allocations kept until exit are suppressed (lsan.supp);
# the environment reaches the radlab processes that the CLI tests start, too.
# intercept_tls_get_addr=0: GCC 12's LeakSanitizer guesses a dynamic TLS block's extent from
# what it takes for glibc's header whenever the block's address is 16 past a page, and an ASan
# heap chunk can be (a Mesa module's TLS, 0x603000021010 on a run): the "header" is then the
# chunk's own, the range garbage, and the leak check crashes at exit ("Tracer caught signal
# 11", a passing test failed). The blocks stay scanned through glibc's DTV, which static TLS
# points to, so no leak goes unseen and none is invented.
set(RADLAB_ASAN_OPTIONS "intercept_tls_get_addr=0")
set(RADLAB_TEST_ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp"
    "ASAN_OPTIONS=${RADLAB_ASAN_OPTIONS}" "UBSAN_OPTIONS=print_stacktrace=1")

# The environment goes on in a CTest script of its own, after the discovered tests' script,
# through their TEST_LIST: gtest_discover_tests flattens PROPERTIES into one list, so a list
# value there keeps only its first entry as ENVIRONMENT and takes the others for property
# names (until session 13 the GoogleTest tests ran without ASAN_OPTIONS, and the CI crashed as
# above). core/test_environment_test checks that every entry arrives.
function(radlab_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE ${RADLAB_TEST_DEFINITIONS})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60
                       TEST_LIST ${name}_TESTS)
  set(environment_script "${CMAKE_CURRENT_BINARY_DIR}/${name}_environment.cmake")
  file(WRITE "${environment_script}"
       "if(${name}_TESTS)\n"
       "  set_tests_properties(\${${name}_TESTS}\n"
       "                       PROPERTIES ENVIRONMENT [==[${RADLAB_TEST_ENVIRONMENT}]==])\n"
       "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${environment_script}")
endfunction()

# The longest of an executable's discovered tests (15-56 s each under the sanitizers) get a
# COST, so that ctest starts them first and the other core works beside them rather than idle
# at the end: a clean clone, as the CI's, has no timings of its own yet. Through TEST_LIST too.
function(radlab_start_first name)
  set(script "${CMAKE_CURRENT_BINARY_DIR}/${name}_start_first.cmake")
  set(text "")
  foreach(test ${ARGN})
    string(APPEND text "list(FIND ${name}_TESTS \"${test}\" at)\n"
                       "if(NOT at EQUAL -1)\n"
                       "  set_tests_properties(${test} PROPERTIES COST 900)\n"
                       "endif()\n")
  endforeach()
  file(WRITE "${script}" "${text}")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${script}")
endfunction()

radlab_test(core_test core
  core/display_transform_test.cpp
  core/test_environment_test.cpp
  core/image_compare_test.cpp
  core/image_error_test.cpp
  core/image_io_test.cpp)
target_link_libraries(core_test PRIVATE radlab_core)
string(REPLACE ";" "|" RADLAB_TEST_ENVIRONMENT_ENTRIES "${RADLAB_TEST_ENVIRONMENT}")
target_compile_definitions(core_test
                           PRIVATE RADLAB_TEST_ENVIRONMENT_ENTRIES="${RADLAB_TEST_ENVIRONMENT_ENTRIES}")

radlab_test(scene_test scene
  scene/camera_test.cpp
  scene/compressed_gltf.cpp
  scene/csg_test.cpp
  scene/corpus_load_test.cpp
  scene/emitter_footprint_test.cpp
  scene/gltf_builder.cpp
  scene/gltf_compression_test.cpp
  scene/gltf_loader_test.cpp
  scene/gltf_rejection_test.cpp
  scene/obj_loader_test.cpp
  scene/obj_rejection_test.cpp
  scene/procedural_scenes_test.cpp
  scene/scene_assets_test.cpp
  scene/sky_test.cpp
  scene/texture_test.cpp)
# Draco's and meshoptimizer's encoders make the compressed test files.
target_link_libraries(scene_test PRIVATE radlab_scene nlohmann_json::nlohmann_json
                                         radlab_draco_codec meshoptimizer::meshoptimizer)
target_compile_definitions(scene_test
                           PRIVATE RADLAB_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/corpus")
# The compressed-glTF corpus's generator (corpus/make_compressed_corpus.cpp), built on demand.
add_executable(make_compressed_corpus EXCLUDE_FROM_ALL corpus/make_compressed_corpus.cpp
               scene/compressed_gltf.cpp scene/gltf_builder.cpp)
target_include_directories(make_compressed_corpus PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(make_compressed_corpus PRIVATE ${RADLAB_TEST_DEFINITIONS}
                           RADLAB_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/corpus")
target_link_libraries(make_compressed_corpus PRIVATE radlab_scene GTest::gtest
                      nlohmann_json::nlohmann_json radlab_draco_codec meshoptimizer::meshoptimizer)

radlab_test(gl_test gl
  gl/gl_context_test.cpp
  gl/headless_render_test.cpp
  gl/hemicube_physical_bound_test.cpp
  gl/hemicube_test.cpp
  gl/hemicube_translucent_test.cpp
  gl/pixel_light_test.cpp
  gl/screenshot_test.cpp
  gl/texture_render_test.cpp)
target_link_libraries(gl_test PRIVATE radlab_gl radlab_raytrace)
radlab_start_first(gl_test HemicubeTest.GroupedPatchesOfACurvedModelShootFromTheirSurface
                   HemicubeTest.CoaxialDisksWithinTwoPercent
                   HemicubeTest.ExactCoplanarCornellLightNeitherSpecklesNorLeaks
                   HemicubeTest.AgreesWithRaycastOnTheCornellBox HemicubeTest.FurnaceWithinHalfAPercent)

radlab_test(app_test app
  app/cli_test.cpp
  app/csg_agreement_test.cpp
  app/emitter_edges_test.cpp
  app/frame_renderer_test.cpp
  app/limits_cli_test.cpp
  app/progressive_session_test.cpp
  app/sky_agreement_test.cpp
  app/sky_cli_test.cpp
  app/solve_cli_test.cpp
  app/viewer_controls_test.cpp
  app/viewer_logic_test.cpp
  app/plot_axis_test.cpp
  app/frame_clock_test.cpp
  app/gather_passes_test.cpp
  app/pixel_direct_test.cpp
  app/split_across_geometry_test.cpp
  app/time_budget_test.cpp
  app/bench_cost_model_test.cpp
  app/irradiance_cache_cli_test.cpp)
target_link_libraries(app_test PRIVATE radlab_app_lib nlohmann_json::nlohmann_json)
radlab_start_first(app_test BenchCli.QuickRunWritesEveryTableTheReportAndThePlot
                   CsgAgreement.TheExactSurfaceAndItsTessellationShowTheSameRadiosity)
target_compile_definitions(app_test PRIVATE RADLAB_BINARY="$<TARGET_FILE:radlab>"
                           RADLAB_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/corpus")
add_dependencies(app_test radlab)

# Soak (label soak): a hundred reloads and a long progressive solve, with flat memory and GL
# objects. Its own executable, so that the app tests stay quick.
radlab_test(soak_test soak app/soak_test.cpp)
target_link_libraries(soak_test PRIVATE radlab_app_lib)

# The real window, under a virtual X server: it must show what the headless renderer shows.
add_test(NAME window_under_xvfb
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/window_test.sh $<TARGET_FILE:radlab>
                 ${CMAKE_CURRENT_BINARY_DIR}/output)
# GLX unloads its Mesa driver before LeakSanitizer looks, so the driver's leftovers show up
# as "<unknown module>", which no suppression can name: leak checking is off for this one
# test (address and undefined-behaviour checks stay on).
# The longest test (37 s, 60 s under the sanitizers): COST makes ctest start it first, so the
# other core works beside it instead of idling at the end (a clean clone has no timings yet).
set_tests_properties(window_under_xvfb PROPERTIES LABELS "app;window" SKIP_RETURN_CODE 77
                     TIMEOUT 120 COST 1000
                     ENVIRONMENT "${RADLAB_TEST_ENVIRONMENT};ASAN_OPTIONS=${RADLAB_ASAN_OPTIONS}:detect_leaks=0")

radlab_test(radiosity_test radiosity
  radiosity/adaptive_mesh_test.cpp
  radiosity/analytic_solutions_test.cpp
  radiosity/closed_room_energy_test.cpp
  radiosity/contact_cuts_test.cpp
  radiosity/covered_elements_test.cpp
  radiosity/solve_run_test.cpp
  radiosity/diffuse_transmission_test.cpp
  radiosity/elements_across_geometry_test.cpp
  radiosity/element_textures_test.cpp
  radiosity/gather_filter_test.cpp
  radiosity/hierarchical_solver_test.cpp
  radiosity/indirect_radiosity_test.cpp
  radiosity/obj_scene_solve_test.cpp
  radiosity/patch_gauss_seidel_test.cpp
  radiosity/physical_bound_test.cpp
  radiosity/polygon_form_factor_test.cpp
  radiosity/punctual_lights_test.cpp
  radiosity/radiosity_mesh_test.cpp
  radiosity/model_meshing_test.cpp
  radiosity/raycast_form_factors_test.cpp
  radiosity/sky_light_test.cpp
  radiosity/vertex_welder_test.cpp)
target_link_libraries(radiosity_test PRIVATE radlab_radiosity radlab_raytrace)
radlab_start_first(radiosity_test Hierarchical.PhysicalBoundAndPowerBalanceOnEveryGeneratedScene)

radlab_test(raytrace_test raytrace
  raytrace/low_discrepancy_test.cpp
  raytrace/achromatic_trace_test.cpp
  raytrace/area_lights_test.cpp
  raytrace/csg_trace_test.cpp
  raytrace/gouraud_frame_test.cpp
  raytrace/diffuse_transmission_trace_test.cpp
  raytrace/dispersion_test.cpp
  raytrace/optics_test.cpp
  raytrace/path_tracer_test.cpp
  raytrace/sky_trace_test.cpp
  raytrace/texture_trace_test.cpp
  raytrace/pixel_light_shares_test.cpp
  raytrace/trace_scene_test.cpp
  raytrace/vertex_gather_test.cpp
  raytrace/whitted_tracer_test.cpp
  raytrace/irradiance_cache_test.cpp
  raytrace/first_gather_cache_test.cpp)
target_link_libraries(raytrace_test PRIVATE radlab_raytrace)

# The numerical stress suite (issue 7): extreme reflectance, scales, element sizes, degenerate
# geometry, 100k elements, float against double. `ctest -L stress`.
radlab_test(stress_test stress
  stress/coplanar_light_stress_test.cpp
  stress/degenerate_geometry_stress_test.cpp
  stress/element_size_ratio_stress_test.cpp
  stress/float_accumulation_stress_test.cpp
  stress/furnace_stress_test.cpp
  stress/large_mesh_stress_test.cpp
  stress/scale_stress_test.cpp)
target_link_libraries(stress_test PRIVATE radlab_radiosity radlab_raytrace radlab_app_lib)
# The bad-input corpus (tests/corpus, written by make_corpus.py): the real binary on each file,
# as expected.tsv says (one CTest test a line, label "corpus"; run_case.py checks the outcome).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(RADLAB_CORPUS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${RADLAB_CORPUS_DIR}/expected.tsv)
file(READ ${RADLAB_CORPUS_DIR}/expected.tsv corpus_manifest)
# Only the first two fields (file, command) are read here: fragments may hold ';' or '['.
string(REGEX MATCHALL "(^|\n)[^\t\n#]+\t[a-z]+" corpus_cases "${corpus_manifest}")
foreach(corpus_case IN LISTS corpus_cases)
  string(STRIP "${corpus_case}" corpus_case)
  string(REPLACE "\t" ";" corpus_fields "${corpus_case}")
  list(GET corpus_fields 0 corpus_file)
  list(GET corpus_fields 1 corpus_command)
  add_test(NAME corpus/${corpus_file}/${corpus_command}
           COMMAND Python3::Interpreter ${RADLAB_CORPUS_DIR}/run_case.py $<TARGET_FILE:radlab>
                   ${CMAKE_CURRENT_BINARY_DIR}/output/corpus ${RADLAB_CORPUS_DIR} ${corpus_file}
                   ${corpus_command})
  set_tests_properties(corpus/${corpus_file}/${corpus_command} PROPERTIES LABELS corpus TIMEOUT 60
                       ENVIRONMENT "${RADLAB_TEST_ENVIRONMENT}")
endforeach()
