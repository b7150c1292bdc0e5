#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace radlab {

// A colour texture as glTF's baseColorTexture and emissiveTexture define it: sRGB-encoded
// 8-bit RGB texels (alpha dropped), row 0 at the top (v = 0), sampled in linear RGB with its
// sampler's wrap modes, bilinear unless the sampler asks for NEAREST magnification.
enum class TextureWrap { repeat, clamp_to_edge, mirrored_repeat };

struct Texture {
  std::string name;
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> srgb;  // width × height × 3, row-major from the top row
  TextureWrap wrap_s = TextureWrap::repeat;
  TextureWrap wrap_t = TextureWrap::repeat;
  bool nearest = false;
  glm::vec3 mean{0.0f};  // the mean linear colour over the image (what a full period averages)
};

// KHR_texture_transform: uv' = offset + R(rotation) · (scale ⊙ uv), with R turning the UVs
// counter-clockwise as the extension specifies (u' = c·u + s·v, v' = −s·u + c·v).
struct TextureTransform {
  glm::vec2 offset{0.0f};
  glm::vec2 scale{1.0f};
  float rotation = 0.0f;
  glm::vec2 apply(glm::vec2 uv) const;
  bool identity() const {
    return offset == glm::vec2(0.0f) && scale == glm::vec2(1.0f) && rotation == 0.0f;
  }
};

// A material's use of a texture: which (index into Scene::textures), through which TEXCOORD
// set (0 or 1) and transform. texture < 0: none.
struct TextureRef {
  int texture = -1;
  int texcoord = 0;
  TextureTransform transform;
  bool used() const { return texture >= 0; }
};

// Caps that keep a hostile image from eating the machine (checked from the header, before any
// pixel is decoded).
struct TextureLimits {
  int max_dimension = 16384;
  std::size_t max_pixels = std::size_t{1} << 26;  // 64 M pixels (192 MiB of RGB)
};

// sRGB transfer function, 8-bit code value → linear (a table).
float srgb_to_linear(std::uint8_t code);

// Decodes a PNG or JPEG (nothing else: the codecs in reach of a file stay few) into a texture.
// Throws Error(file, what + ": ...") for anything else, for a header over the limits, or for
// data that does not decode.
Texture decode_texture(const unsigned char* bytes, std::size_t size, const std::string& file,
                       const std::string& what, const TextureLimits& limits = {});

// A texture made from linear colours in memory (tests, generated scenes): encoded to sRGB8.
Texture texture_from_linear(int width, int height, const std::vector<glm::vec3>& linear);

// The linear colour at uv (glTF's convention: (0, 0) the top-left corner of the image).
glm::vec3 sample_texture(const Texture& texture, glm::vec2 uv);

// The texel (x, y) as linear RGB, x and y already inside the image.
glm::vec3 texel_linear(const Texture& texture, int x, int y);

}  // namespace radlab
