// Textures: glTF's baseColorTexture and emissiveTexture, with their samplers, TEXCOORD sets and
// KHR_texture_transform, decoded by scene/texture.cpp.

#include <cmath>
#include <map>
#include <optional>

#include "scene/gltf/gltf_reader.h"

namespace radlab {
namespace {

TextureWrap wrap_mode(const GltfReader& reader, int mode, const std::string& what) {
  switch (mode) {
    case TINYGLTF_TEXTURE_WRAP_REPEAT:
      return TextureWrap::repeat;
    case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
      return TextureWrap::clamp_to_edge;
    case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
      return TextureWrap::mirrored_repeat;
    default:
      reader.warn(what + ": unknown wrap mode " + std::to_string(mode) + " read as REPEAT");
      return TextureWrap::repeat;
  }
}

double finite_number(const GltfReader& reader, const tinygltf::Value& v, const std::string& what) {
  if (!v.IsNumber()) reader.fail(what + " is not a number");
  const double x = v.GetNumberAsDouble();
  if (!std::isfinite(x) || std::fabs(x) > 1e9) reader.fail(what + " is not finite");
  return x;
}

glm::vec2 pair_of(const GltfReader& reader, const tinygltf::Value& v, const std::string& what) {
  if (!v.IsArray() || v.ArrayLen() != 2) reader.fail(what + " is not an array of two numbers");
  return glm::vec2(static_cast<float>(finite_number(reader, v.Get(0), what)),
                   static_cast<float>(finite_number(reader, v.Get(1), what)));
}

// The bytes of an image: kept from its URI by the loader's image callback, or its buffer view's,
// range-checked. Empty when a file named by a URI could not be read (tinygltf only warns).
std::vector<unsigned char> image_bytes(const GltfReader& reader, int index,
                                       const std::string& what) {
  const tinygltf::Image& image = reader.model.images[index];
  if (image.bufferView < 0) return image.image;
  const auto& views = reader.model.bufferViews;
  if (static_cast<std::size_t>(image.bufferView) >= views.size()) {
    reader.fail(what + ": bufferView " + std::to_string(image.bufferView) + " out of range");
  }
  const tinygltf::BufferView& view = views[image.bufferView];
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= reader.model.buffers.size()) {
    reader.fail(what + ": bufferView " + std::to_string(image.bufferView) + " names buffer " +
                std::to_string(view.buffer) + ", out of range");
  }
  const auto& data = reader.model.buffers[view.buffer].data;
  if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset) {
    reader.fail(what + ": bufferView " + std::to_string(image.bufferView) + " (bytes " +
                std::to_string(view.byteOffset) + ", length " + std::to_string(view.byteLength) +
                ") overruns its buffer of " + std::to_string(data.size()) + " bytes");
  }
  const auto begin = data.begin() + static_cast<std::ptrdiff_t>(view.byteOffset);
  return std::vector<unsigned char>(begin, begin + static_cast<std::ptrdiff_t>(view.byteLength));
}

struct TextureReader {
  const GltfReader& reader;
  std::vector<Texture> textures;
  std::map<int, std::optional<int>> by_gltf_texture;  // glTF texture → index in `textures`
  std::map<int, std::optional<Texture>> by_image;     // decoded once each

  std::optional<Texture> image(int index, const std::string& what) {
    auto found = by_image.find(index);
    if (found != by_image.end()) return found->second;
    const tinygltf::Image& image = reader.model.images[index];
    const std::string name = "image " + std::to_string(index);
    const std::vector<unsigned char> bytes = image_bytes(reader, index, name);
    std::optional<Texture> decoded;
    if (bytes.empty()) {
      reader.warn(what + ": " + name + (image.uri.empty() ? "" : " ('" + image.uri + "')") +
                  " could not be read; the texture is left out");
    } else {
      decoded =
          decode_texture(bytes.data(), bytes.size(), reader.file, name, reader.limits.texture);
      decoded->name = image.name.empty() ? name : image.name;
    }
    by_image[index] = decoded;
    return decoded;
  }

  // The scene texture for glTF texture `index`, or none (after a warning).
  std::optional<int> texture(int index, const std::string& what) {
    auto found = by_gltf_texture.find(index);
    if (found != by_gltf_texture.end()) return found->second;
    const auto& model = reader.model;
    if (index < 0 || static_cast<std::size_t>(index) >= model.textures.size()) {
      reader.fail(what + ": texture " + std::to_string(index) + " out of range");
    }
    const tinygltf::Texture& g = model.textures[index];
    const std::string name = "texture " + std::to_string(index);
    std::optional<int> result;
    if (g.source < 0) {
      reader.warn(what + ": " + name + " has no PNG or JPEG source; left out");
    } else if (static_cast<std::size_t>(g.source) >= model.images.size()) {
      reader.fail(name + ": image " + std::to_string(g.source) + " out of range");
    } else if (std::optional<Texture> t = image(g.source, what)) {
      if (g.sampler >= 0) {
        if (static_cast<std::size_t>(g.sampler) >= model.samplers.size()) {
          reader.fail(name + ": sampler " + std::to_string(g.sampler) + " out of range");
        }
        const tinygltf::Sampler& s = model.samplers[g.sampler];
        const std::string sampler = "sampler " + std::to_string(g.sampler);
        t->wrap_s = wrap_mode(reader, s.wrapS, sampler);
        t->wrap_t = wrap_mode(reader, s.wrapT, sampler);
        t->nearest = s.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST;
      }
      result = static_cast<int>(textures.size());
      textures.push_back(std::move(*t));
    }
    by_gltf_texture[index] = result;
    return result;
  }

  TextureRef reference(const tinygltf::TextureInfo& info, const std::string& what) {
    TextureRef ref;
    if (info.index < 0) return ref;
    int texcoord = info.texCoord;
    auto ext = info.extensions.find("KHR_texture_transform");
    if (ext != info.extensions.end() && ext->second.IsObject()) {
      const tinygltf::Value& t = ext->second;
      const std::string where = what + " KHR_texture_transform";
      if (t.Has("offset"))
        ref.transform.offset = pair_of(reader, t.Get("offset"), where + " offset");
      if (t.Has("scale")) ref.transform.scale = pair_of(reader, t.Get("scale"), where + " scale");
      if (t.Has("rotation")) {
        ref.transform.rotation =
            static_cast<float>(finite_number(reader, t.Get("rotation"), where + " rotation"));
      }
      if (t.Has("texCoord")) {
        texcoord = static_cast<int>(finite_number(reader, t.Get("texCoord"), where + " texCoord"));
      }
    }
    if (texcoord != 0 && texcoord != 1) {
      reader.warn(what + ": TEXCOORD_" + std::to_string(texcoord) +
                  " is not read (only sets 0 and 1); the texture is left out");
      return ref;
    }
    ref.texcoord = texcoord;
    if (std::optional<int> t = texture(info.index, what)) ref.texture = *t;
    return ref;
  }
};

}  // namespace

std::vector<Texture> read_textures(const GltfReader& reader, std::vector<Material>* materials) {
  TextureReader r{reader, {}, {}, {}};
  const auto& source = reader.model.materials;
  for (std::size_t i = 0; i < source.size() && i < materials->size(); ++i) {
    Material& m = (*materials)[i];
    const std::string what = "material '" + m.name + "'";
    m.base_color_texture =
        r.reference(source[i].pbrMetallicRoughness.baseColorTexture, what + " baseColorTexture");
    m.emissive_texture = r.reference(source[i].emissiveTexture, what + " emissiveTexture");
    // Without its texture the factor is ρ itself, clamped as any other material's.
    if (!m.base_color_texture.used())
      m.reflectance = glm::min(m.reflectance, glm::vec3(kMaxReflectance));
  }
  return std::move(r.textures);
}

}  // namespace radlab
