# scene: the GL-free scene model (world-space triangles, materials, cameras, lights) and the
# scene loaders: glTF in gltf/ (tinygltf is confined to its .cpp files, Draco and meshoptimizer
# to gltf/gltf_draco.cpp and gltf/gltf_meshopt.cpp) and Wavefront OBJ in obj/ (tinyobjloader is
# confined to obj/obj_loader.cpp); procedural/ the generated scenes (the bench's and the tests').
add_library(radlab_scene
  albedo_mesh.cpp
  camera.cpp
  csg/csg.cpp
  csg/csg_tessellation.cpp
  emitter_footprint.cpp
  gltf/gltf_accessors.cpp
  gltf/gltf_csg.cpp
  gltf/gltf_draco.cpp
  gltf/gltf_loader.cpp
  gltf/gltf_materials.cpp
  gltf/gltf_meshopt.cpp
  gltf/gltf_node_geometry.cpp
  gltf/gltf_parse.cpp
  gltf/gltf_preflight.cpp
  gltf/gltf_textures.cpp
  gltf/gltf_tinygltf_compat.cpp
  gltf/gltf_writer.cpp
  light_falloff.cpp
  obj/obj_geometry.cpp
  obj/obj_loader.cpp
  obj/obj_materials.cpp
  obj/obj_orientation.cpp
  obj/obj_text_checks.cpp
  procedural/procedural_scenes.cpp
  scene.cpp
  scene_loader.cpp
  sky.cpp
  procedural/teapot_mesh.cpp
  procedural/teapot_patches.cpp
  texture.cpp
)
target_link_libraries(radlab_scene
  PUBLIC radlab_core
  PRIVATE TinyGLTF::TinyGLTF tinyobjloader::tinyobjloader nlohmann_json::nlohmann_json
          meshoptimizer::meshoptimizer radlab_draco_codec PkgConfig::stb)  # see radlab_draco_codec in ../..
