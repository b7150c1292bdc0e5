#include "scene/gltf/gltf_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include <stb_image_write.h>
#include <tiny_gltf.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include "core/error.h"

namespace radlab {
namespace {

// Appends raw bytes as a buffer view (4-byte aligned) and returns its index.
int add_view(tinygltf::Model* model, const void* data, std::size_t bytes, int target) {
  auto& buffer = model->buffers[0].data;
  while (buffer.size() % 4 != 0) buffer.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buffer.size();
  view.byteLength = bytes;
  view.target = target;
  const auto* p = static_cast<const unsigned char*>(data);
  buffer.insert(buffer.end(), p, p + bytes);
  model->bufferViews.push_back(view);
  return static_cast<int>(model->bufferViews.size()) - 1;
}

int add_vec3_accessor(tinygltf::Model* model, const std::vector<glm::vec3>& values, bool bounds) {
  tinygltf::Accessor a;
  a.bufferView = add_view(model, values.data(), values.size() * sizeof(glm::vec3),
                          TINYGLTF_TARGET_ARRAY_BUFFER);
  a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  a.type = TINYGLTF_TYPE_VEC3;
  a.count = values.size();
  if (bounds) {  // glTF requires min and max on POSITION
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
    for (const glm::vec3& v : values) {
      lo = glm::min(lo, v);
      hi = glm::max(hi, v);
    }
    a.minValues = {lo.x, lo.y, lo.z};
    a.maxValues = {hi.x, hi.y, hi.z};
  }
  model->accessors.push_back(a);
  return static_cast<int>(model->accessors.size()) - 1;
}

int add_index_accessor(tinygltf::Model* model, const std::vector<glm::uvec3>& triangles) {
  tinygltf::Accessor a;
  a.bufferView = add_view(model, triangles.data(), triangles.size() * sizeof(glm::uvec3),
                          TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  a.type = TINYGLTF_TYPE_SCALAR;
  a.count = triangles.size() * 3;
  model->accessors.push_back(a);
  return static_cast<int>(model->accessors.size()) - 1;
}

int add_index_accessor_16(tinygltf::Model* model, const std::vector<glm::uvec3>& triangles) {
  std::vector<std::uint16_t> flat;
  flat.reserve(triangles.size() * 3);
  for (const glm::uvec3& t : triangles) {
    flat.insert(flat.end(), {static_cast<std::uint16_t>(t.x), static_cast<std::uint16_t>(t.y),
                             static_cast<std::uint16_t>(t.z)});
  }
  tinygltf::Accessor a;
  a.bufferView = add_view(model, flat.data(), flat.size() * sizeof(std::uint16_t),
                          TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
  a.type = TINYGLTF_TYPE_SCALAR;
  a.count = flat.size();
  model->accessors.push_back(a);
  return static_cast<int>(model->accessors.size()) - 1;
}

tinygltf::Value object_value(tinygltf::Value::Object members) {
  return tinygltf::Value(std::move(members));
}

tinygltf::Value rgb_value(glm::vec3 v) {
  return tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(static_cast<double>(v.x)),
                                                tinygltf::Value(static_cast<double>(v.y)),
                                                tinygltf::Value(static_cast<double>(v.z))});
}

// A node rotation (glTF's x, y, z, w) turning local -Z to `forward` and local +Y towards `up`.
std::vector<double> look_rotation(glm::vec3 forward, glm::vec3 up) {
  const glm::vec3 f = glm::normalize(forward);
  glm::vec3 r = glm::cross(f, up);
  if (glm::length(r) < 1e-6f) {
    r = glm::cross(f, std::abs(f.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0));
  }
  r = glm::normalize(r);
  const glm::vec3 u = glm::cross(r, f);
  const glm::quat q = glm::normalize(glm::quat_cast(glm::mat3(r, u, -f)));
  return {q.x, q.y, q.z, q.w};
}

tinygltf::Material write_material(const Material& m, std::set<std::string>* extensions) {
  tinygltf::Material g;
  g.name = m.name;
  g.pbrMetallicRoughness.baseColorFactor = {m.base_color.x, m.base_color.y, m.base_color.z, 1.0};
  g.pbrMetallicRoughness.metallicFactor = m.metallic;
  g.pbrMetallicRoughness.roughnessFactor = m.roughness;
  const float strength = std::max({m.emission.x, m.emission.y, m.emission.z});
  if (strength > 1.0f) {
    const glm::vec3 factor = m.emission / strength;
    g.emissiveFactor = {factor.x, factor.y, factor.z};
    g.extensions["KHR_materials_emissive_strength"] =
        object_value({{"emissiveStrength", tinygltf::Value(static_cast<double>(strength))}});
    extensions->insert("KHR_materials_emissive_strength");
  } else if (strength > 0.0f) {
    g.emissiveFactor = {m.emission.x, m.emission.y, m.emission.z};
  }
  if (m.transmission > 0.0f) {
    g.extensions["KHR_materials_transmission"] = object_value(
        {{"transmissionFactor", tinygltf::Value(static_cast<double>(m.transmission))}});
    extensions->insert("KHR_materials_transmission");
  }
  if (m.diffuse_transmission > 0.0f) {
    const glm::vec3 c = m.diffuse_transmission_color;
    g.extensions["KHR_materials_diffuse_transmission"] = object_value(
        {{"diffuseTransmissionFactor",
          tinygltf::Value(static_cast<double>(m.diffuse_transmission))},
         {"diffuseTransmissionColorFactor",
          tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(static_cast<double>(c.x)),
                                                 tinygltf::Value(static_cast<double>(c.y)),
                                                 tinygltf::Value(static_cast<double>(c.z))})}});
    extensions->insert("KHR_materials_diffuse_transmission");
  }
  if (m.ior != 1.5f) {
    g.extensions["KHR_materials_ior"] =
        object_value({{"ior", tinygltf::Value(static_cast<double>(m.ior))}});
    extensions->insert("KHR_materials_ior");
  }
  if (m.dispersion > 0.0f) {
    g.extensions["KHR_materials_dispersion"] =
        object_value({{"dispersion", tinygltf::Value(static_cast<double>(m.dispersion))}});
    extensions->insert("KHR_materials_dispersion");
  }
  return g;
}

const char* light_type(Light::Type type) {
  switch (type) {
    case Light::Type::point:
      return "point";
    case Light::Type::spot:
      return "spot";
    case Light::Type::directional:
      return "directional";
  }
  return "point";
}

// Serialises to memory (buffers embedded) and writes the file itself: tinygltf's own file
// writer does not report a file that cannot be opened.
void write_model(tinygltf::Model* model, const std::string& path) {
  const bool binary = std::filesystem::path(path).extension() == ".glb";
  tinygltf::TinyGLTF writer;
  std::ostringstream bytes;
  if (!writer.WriteGltfSceneToStream(model, bytes, /*prettyPrint=*/!binary, binary)) {
    throw Error(path, "cannot serialise glTF");
  }
  std::ofstream out(path, std::ios::binary);
  const std::string data = bytes.str();
  out.write(data.data(), static_cast<std::streamsize>(data.size()));
  out.close();
  if (!out) throw Error(path, "cannot write the file");
}

}  // namespace

namespace {

// A mesh of one primitive, named, and the node that instances it.
tinygltf::Node mesh_node(tinygltf::Model* model, const std::string& name,
                         tinygltf::Primitive primitive) {
  tinygltf::Mesh mesh;
  mesh.name = name;
  mesh.primitives.push_back(std::move(primitive));
  model->meshes.push_back(std::move(mesh));
  tinygltf::Node node;
  node.name = name;
  node.mesh = static_cast<int>(model->meshes.size()) - 1;
  return node;
}

}  // namespace

namespace {

int add_vec2_accessor(tinygltf::Model* model, const std::vector<glm::vec2>& values) {
  tinygltf::Accessor a;
  a.bufferView = add_view(model, values.data(), values.size() * sizeof(glm::vec2),
                          TINYGLTF_TARGET_ARRAY_BUFFER);
  a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  a.type = TINYGLTF_TYPE_VEC2;
  a.count = values.size();
  model->accessors.push_back(a);
  return static_cast<int>(model->accessors.size()) - 1;
}

int gltf_wrap(TextureWrap wrap) {
  switch (wrap) {
    case TextureWrap::clamp_to_edge:
      return TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
    case TextureWrap::mirrored_repeat:
      return TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT;
    default:
      return TINYGLTF_TEXTURE_WRAP_REPEAT;
  }
}

// A scene texture as a glTF texture: its sRGB8 texels as an embedded PNG, its sampler.
int add_texture(tinygltf::Model* model, const Texture& t) {
  std::vector<unsigned char> png;
  auto append = [](void* context, void* data, int size) {
    auto* out = static_cast<std::vector<unsigned char>*>(context);
    const auto* bytes = static_cast<const unsigned char*>(data);
    out->insert(out->end(), bytes, bytes + size);
  };
  stbi_write_png_to_func(append, &png, t.width, t.height, 3, t.srgb.data(), t.width * 3);
  tinygltf::Image image;
  image.name = t.name;
  image.mimeType = "image/png";
  image.bufferView = add_view(model, png.data(), png.size(), 0);
  model->images.push_back(image);
  tinygltf::Sampler sampler;
  sampler.wrapS = gltf_wrap(t.wrap_s);
  sampler.wrapT = gltf_wrap(t.wrap_t);
  sampler.magFilter = t.nearest ? TINYGLTF_TEXTURE_FILTER_NEAREST : TINYGLTF_TEXTURE_FILTER_LINEAR;
  model->samplers.push_back(sampler);
  tinygltf::Texture texture;
  texture.source = static_cast<int>(model->images.size()) - 1;
  texture.sampler = static_cast<int>(model->samplers.size()) - 1;
  model->textures.push_back(texture);
  return static_cast<int>(model->textures.size()) - 1;
}

tinygltf::Value pair_value(glm::vec2 v) {
  return tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(static_cast<double>(v.x)),
                                                tinygltf::Value(static_cast<double>(v.y))});
}

}  // namespace

void write_baked_gltf(const std::string& path, const std::vector<BakedSurface>& surfaces,
                      const std::vector<Texture>& textures) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "radlab solve --export";
  model.buffers.resize(1);
  model.extensionsUsed = {"KHR_materials_unlit"};

  tinygltf::Material unlit;
  unlit.name = "baked";
  unlit.pbrMetallicRoughness.baseColorFactor = {1.0, 1.0, 1.0, 1.0};
  unlit.pbrMetallicRoughness.metallicFactor = 0.0;
  unlit.pbrMetallicRoughness.roughnessFactor = 1.0;
  unlit.extensions["KHR_materials_unlit"] = tinygltf::Value(tinygltf::Value::Object());
  model.materials.push_back(unlit);

  std::vector<int> written(textures.size(), -1);  // scene texture → glTF texture
  bool transformed = false;
  tinygltf::Scene scene;
  for (const BakedSurface& s : surfaces) {
    if (s.triangles.empty()) continue;
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.material = 0;
    const bool textured =
        s.textured() && static_cast<std::size_t>(s.texture.texture) < textures.size();
    if (textured) {
      int& index = written[s.texture.texture];
      if (index < 0) index = add_texture(&model, textures[s.texture.texture]);
      tinygltf::Material m = unlit;
      m.name = s.name;
      const glm::vec3 f = s.albedo_factor;
      m.pbrMetallicRoughness.baseColorFactor = {f.x, f.y, f.z, 1.0};
      m.pbrMetallicRoughness.baseColorTexture.index = index;
      const TextureTransform& t = s.texture.transform;
      if (!t.identity()) {
        m.pbrMetallicRoughness.baseColorTexture.extensions["KHR_texture_transform"] =
            object_value({{"offset", pair_value(t.offset)},
                          {"scale", pair_value(t.scale)},
                          {"rotation", tinygltf::Value(static_cast<double>(t.rotation))}});
        transformed = true;
      }
      model.materials.push_back(m);
      primitive.material = static_cast<int>(model.materials.size()) - 1;
      primitive.attributes["TEXCOORD_0"] = add_vec2_accessor(&model, s.texcoords);
    }
    primitive.attributes["POSITION"] = add_vec3_accessor(&model, s.positions, true);
    primitive.attributes["NORMAL"] = add_vec3_accessor(&model, s.normals, false);
    // COLOR_0 must lie in [0, 1] (glTF 2.0 §3.7.2.1), which is what a display shows at
    // exposure 0; the full radiance, emitters included, travels in _RADIANCE (an
    // application-specific attribute) so nothing is lost.
    std::vector<glm::vec3> clamped(s.colors.size());
    for (std::size_t i = 0; i < clamped.size(); ++i) {
      clamped[i] = glm::clamp(s.colors[i], glm::vec3(0.0f), glm::vec3(1.0f));
    }
    primitive.attributes["COLOR_0"] = add_vec3_accessor(&model, clamped, false);
    primitive.attributes["_RADIANCE"] = add_vec3_accessor(
        &model, textured && s.radiance.size() == s.colors.size() ? s.radiance : s.colors, false);
    primitive.indices = add_index_accessor(&model, s.triangles);
    model.nodes.push_back(mesh_node(&model, s.name, std::move(primitive)));
    scene.nodes.push_back(static_cast<int>(model.nodes.size()) - 1);
  }
  if (transformed) model.extensionsUsed.push_back("KHR_texture_transform");
  model.buffers[0].name = "baked";
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  write_model(&model, path);
}

void write_scene_gltf(const Scene& scene, const std::string& path) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "radlab (" + scene.source + ")";
  model.buffers.resize(1);
  std::set<std::string> extensions;
  for (const Material& m : scene.materials)
    model.materials.push_back(write_material(m, &extensions));

  tinygltf::Scene root;
  const auto add_node = [&](tinygltf::Node node) {
    model.nodes.push_back(std::move(node));
    root.nodes.push_back(static_cast<int>(model.nodes.size()) - 1);
  };
  for (const Surface& s : scene.surfaces) {
    if (s.triangles.empty()) continue;
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.material = s.material;
    primitive.attributes["POSITION"] = add_vec3_accessor(&model, s.positions, true);
    if (s.normals.size() == s.positions.size()) {
      primitive.attributes["NORMAL"] = add_vec3_accessor(&model, s.normals, false);
    }
    primitive.indices = s.positions.size() <= 0xFFFF ? add_index_accessor_16(&model, s.triangles)
                                                     : add_index_accessor(&model, s.triangles);
    tinygltf::Node node = mesh_node(&model, s.name, std::move(primitive));
    tinygltf::Value::Object radlab;
    if (s.sphere) radlab["sphere"] = tinygltf::Value(true);
    if (s.analytic_radiance) radlab["analytic_radiance"] = rgb_value(*s.analytic_radiance);
    if (!radlab.empty()) node.extras = object_value({{"radlab", object_value(std::move(radlab))}});
    add_node(std::move(node));
  }

  const Bounds bounds = scene_bounds(scene);
  const double size = std::max(static_cast<double>(bounds.radius()), 1e-3);
  for (const Camera& c : scene.cameras) {
    tinygltf::Camera camera;
    camera.name = c.name;
    camera.type = "perspective";
    camera.perspective.yfov = c.yfov;
    camera.perspective.znear = 1e-3 * size;
    camera.perspective.zfar =
        100.0 * size + static_cast<double>(glm::length(c.eye - bounds.center()));
    model.cameras.push_back(camera);
    tinygltf::Node node;
    node.name = c.name;
    node.camera = static_cast<int>(model.cameras.size()) - 1;
    node.translation = {c.eye.x, c.eye.y, c.eye.z};
    node.rotation = look_rotation(c.target - c.eye, c.up);
    add_node(std::move(node));
  }
  for (const Light& l : scene.lights) {
    tinygltf::Light light;
    light.name = l.name;
    light.type = light_type(l.type);
    light.color = {l.color.x, l.color.y, l.color.z};
    light.intensity = l.intensity;
    light.range = l.range;
    light.spot.innerConeAngle = l.inner_cone;
    light.spot.outerConeAngle = l.outer_cone;
    model.lights.push_back(light);
    tinygltf::Node node;
    node.name = l.name;
    node.translation = {l.position.x, l.position.y, l.position.z};
    node.rotation = look_rotation(l.direction, glm::vec3(0, 1, 0));
    node.extensions["KHR_lights_punctual"] =
        object_value({{"light", tinygltf::Value(static_cast<int>(model.lights.size()) - 1)}});
    add_node(std::move(node));
  }
  model.extensionsUsed.assign(extensions.begin(), extensions.end());
  if (model.buffers[0].data.empty()) model.buffers.clear();
  model.scenes.push_back(root);
  model.defaultScene = 0;
  write_model(&model, path);
}

}  // namespace radlab
