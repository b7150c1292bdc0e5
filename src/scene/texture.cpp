#include "scene/texture.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <memory>

#include <stb_image.h>
#include <glm/common.hpp>

#include "core/error.h"

namespace radlab {
namespace {

const std::array<float, 256>& srgb_table() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) {
      const double c = i / 255.0;
      t[i] = static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
    }
    return t;
  }();
  return table;
}

std::uint8_t linear_to_srgb8(float linear) {
  const double c = std::clamp(static_cast<double>(linear), 0.0, 1.0);
  const double s = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
  return static_cast<std::uint8_t>(std::lround(s * 255.0));
}

bool is_png(const unsigned char* b, std::size_t n) {
  static const unsigned char magic[8] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
  return n >= 8 && std::memcmp(b, magic, 8) == 0;
}

bool is_jpeg(const unsigned char* b, std::size_t n) {
  return n >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF;
}

// Where a coordinate lands under a wrap mode, for an image `size` texels along it.
int wrap_index(int i, int size, TextureWrap wrap) {
  switch (wrap) {
    case TextureWrap::clamp_to_edge:
      return std::clamp(i, 0, size - 1);
    case TextureWrap::mirrored_repeat: {
      const int period = 2 * size;
      int m = i % period;
      if (m < 0) m += period;
      return m < size ? m : period - 1 - m;
    }
    case TextureWrap::repeat:
    default: {
      int m = i % size;
      return m < 0 ? m + size : m;
    }
  }
}

void finish(Texture* t) {
  glm::dvec3 sum(0.0);
  for (int y = 0; y < t->height; ++y) {
    for (int x = 0; x < t->width; ++x) sum += glm::dvec3(texel_linear(*t, x, y));
  }
  const double n = static_cast<double>(t->width) * static_cast<double>(t->height);
  t->mean = n > 0.0 ? glm::vec3(sum / n) : glm::vec3(0.0f);
}

}  // namespace

glm::vec2 TextureTransform::apply(glm::vec2 uv) const {
  if (identity()) return uv;
  const glm::vec2 s = uv * scale;
  const float c = std::cos(rotation), n = std::sin(rotation);
  return offset + glm::vec2(c * s.x + n * s.y, -n * s.x + c * s.y);
}

float srgb_to_linear(std::uint8_t code) { return srgb_table()[code]; }

Texture decode_texture(const unsigned char* bytes, std::size_t size, const std::string& file,
                       const std::string& what, const TextureLimits& limits) {
  if (!is_png(bytes, size) && !is_jpeg(bytes, size)) {
    throw Error(file, what + ": not a PNG or JPEG image");
  }
  if (size > static_cast<std::size_t>(INT_MAX)) throw Error(file, what + ": image file too large");
  const int n = static_cast<int>(size);
  int width = 0, height = 0, channels = 0;
  if (!stbi_info_from_memory(bytes, n, &width, &height, &channels)) {
    throw Error(file, what + ": cannot decode image header (" + stbi_failure_reason() + ")");
  }
  if (width <= 0 || height <= 0 || width > limits.max_dimension || height > limits.max_dimension ||
      static_cast<std::size_t>(width) * static_cast<std::size_t>(height) > limits.max_pixels) {
    throw Error(file, what + ": image of " + std::to_string(width) + " x " +
                          std::to_string(height) + " pixels is over the limit (" +
                          std::to_string(limits.max_dimension) + " a side, " +
                          std::to_string(limits.max_pixels) + " pixels)");
  }
  if (channels < 1 || channels > 4) {
    throw Error(file, what + ": image has " + std::to_string(channels) + " channels");
  }
  int w = 0, h = 0, c = 0;
  std::unique_ptr<stbi_uc, decltype(&stbi_image_free)> data(
      stbi_load_from_memory(bytes, n, &w, &h, &c, 3), &stbi_image_free);
  if (!data) throw Error(file, what + ": cannot decode image (" + stbi_failure_reason() + ")");
  if (w != width || h != height) throw Error(file, what + ": image size changed while decoding");
  Texture t;
  t.width = w;
  t.height = h;
  t.srgb.assign(data.get(), data.get() + static_cast<std::size_t>(w) * h * 3);
  finish(&t);
  return t;
}

Texture texture_from_linear(int width, int height, const std::vector<glm::vec3>& linear) {
  Texture t;
  t.width = width;
  t.height = height;
  t.srgb.resize(static_cast<std::size_t>(width) * height * 3);
  for (std::size_t i = 0; i < linear.size() && i * 3 + 2 < t.srgb.size(); ++i) {
    for (int c = 0; c < 3; ++c) t.srgb[i * 3 + c] = linear_to_srgb8(linear[i][c]);
  }
  finish(&t);
  return t;
}

glm::vec3 texel_linear(const Texture& t, int x, int y) {
  const std::size_t i = (static_cast<std::size_t>(y) * t.width + x) * 3;
  const auto& table = srgb_table();
  return glm::vec3(table[t.srgb[i]], table[t.srgb[i + 1]], table[t.srgb[i + 2]]);
}

glm::vec3 sample_texture(const Texture& t, glm::vec2 uv) {
  if (t.width <= 0 || t.height <= 0) return glm::vec3(1.0f);
  if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) uv = glm::vec2(0.0f);
  // Far outside [0, 1] floats lose their fraction; any value there is as good as another.
  uv = glm::clamp(uv, glm::vec2(-1e6f), glm::vec2(1e6f));
  const float x = uv.x * static_cast<float>(t.width), y = uv.y * static_cast<float>(t.height);
  if (t.nearest) {
    return texel_linear(t, wrap_index(static_cast<int>(std::floor(x)), t.width, t.wrap_s),
                        wrap_index(static_cast<int>(std::floor(y)), t.height, t.wrap_t));
  }
  // Bilinear between texel centres (at half-integer coordinates), in linear space.
  const float fx = x - 0.5f, fy = y - 0.5f;
  const float x0f = std::floor(fx), y0f = std::floor(fy);
  const float ax = fx - x0f, ay = fy - y0f;
  const int x0 = static_cast<int>(x0f), y0 = static_cast<int>(y0f);
  const int xa = wrap_index(x0, t.width, t.wrap_s), xb = wrap_index(x0 + 1, t.width, t.wrap_s);
  const int ya = wrap_index(y0, t.height, t.wrap_t), yb = wrap_index(y0 + 1, t.height, t.wrap_t);
  const glm::vec3 top = (1.0f - ax) * texel_linear(t, xa, ya) + ax * texel_linear(t, xb, ya);
  const glm::vec3 bottom = (1.0f - ax) * texel_linear(t, xa, yb) + ax * texel_linear(t, xb, yb);
  return (1.0f - ay) * top + ay * bottom;
}

}  // namespace radlab
