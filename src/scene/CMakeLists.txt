# scene: the GL-free scene model (world-space triangles, materials, cameras, lights) and the
# glTF loader. tinygltf is confined to the gltf_*.cpp files of this folder.
add_library(radlab_scene
  albedo_mesh.cpp
  camera.cpp
  gltf_accessors.cpp
  gltf_loader.cpp
  gltf_materials.cpp
  gltf_preflight.cpp
  gltf_writer.cpp
  light_falloff.cpp
  procedural_scenes.cpp
  scene.cpp
  sky.cpp
  teapot_mesh.cpp
  teapot_patches.cpp
)
target_link_libraries(radlab_scene
  PUBLIC radlab_core
  PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
