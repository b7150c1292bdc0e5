# The libFuzzer targets for the scene loaders (RADLAB_FUZZ=ON; see .ci/fuzz.sh): glTF first.
add_executable(gltf_loader_fuzzer gltf_loader_fuzzer.cpp tinygltf_instrumented.cpp
               stb_image_instrumented.cpp)
target_link_libraries(gltf_loader_fuzzer PRIVATE radlab_scene TinyGLTF::TinyGLTF
                                                 nlohmann_json::nlohmann_json PkgConfig::stb)
target_compile_definitions(gltf_loader_fuzzer
                           PRIVATE RADLAB_FUZZ_SCENE_DIR="${PROJECT_SOURCE_DIR}/tests/corpus")
target_link_options(gltf_loader_fuzzer PRIVATE -fsanitize=fuzzer)

# The libFuzzer target for the OBJ + MTL loader.
add_executable(obj_loader_fuzzer obj_loader_fuzzer.cpp tinyobjloader_instrumented.cpp)
target_link_libraries(obj_loader_fuzzer PRIVATE radlab_scene tinyobjloader::tinyobjloader)
target_compile_definitions(obj_loader_fuzzer
                           PRIVATE RADLAB_FUZZ_SCENE_DIR="${PROJECT_SOURCE_DIR}/tests/corpus")
target_link_options(obj_loader_fuzzer PRIVATE -fsanitize=fuzzer)

# The instrumented copies of the libraries are implementation files (TINYGLTF_IMPLEMENTATION,
# STB_IMAGE_IMPLEMENTATION): each compiles alone, never batched with another in a unity build.
set_source_files_properties(tinygltf_instrumented.cpp stb_image_instrumented.cpp
                            tinyobjloader_instrumented.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
