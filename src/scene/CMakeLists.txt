# scene: the GL-free scene model (world-space triangles, materials, cameras, lights) and the
# scene loaders: glTF (tinygltf is confined to the gltf_*.cpp files of this folder, Draco and
# meshoptimizer to gltf_draco.cpp and gltf_meshopt.cpp) and Wavefront OBJ (tinyobjloader is
# confined to obj_loader.cpp).
add_library(radlab_scene
  albedo_mesh.cpp
  camera.cpp
  csg/csg.cpp
  csg/csg_tessellation.cpp
  gltf_accessors.cpp
  gltf_csg.cpp
  gltf_draco.cpp
  gltf_loader.cpp
  gltf_materials.cpp
  gltf_meshopt.cpp
  gltf_preflight.cpp
  gltf_textures.cpp
  gltf_tinygltf_compat.cpp
  gltf_writer.cpp
  light_falloff.cpp
  obj_geometry.cpp
  obj_loader.cpp
  obj_materials.cpp
  obj_orientation.cpp
  obj_text_checks.cpp
  procedural_scenes.cpp
  scene.cpp
  scene_loader.cpp
  sky.cpp
  teapot_mesh.cpp
  teapot_patches.cpp
  texture.cpp
)
target_link_libraries(radlab_scene
  PUBLIC radlab_core
  PRIVATE TinyGLTF::TinyGLTF tinyobjloader::tinyobjloader nlohmann_json::nlohmann_json
          meshoptimizer::meshoptimizer radlab_draco_codec PkgConfig::stb)  # see radlab_draco_codec in ../..
