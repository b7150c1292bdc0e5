#include "core/display_transform.h"

#include <algorithm>
#include <cmath>

namespace radlab {

bool parse_tone_map(std::string_view text, ToneMap* out) {
  if (text == "clamp") {
    *out = ToneMap::clamp;
    return true;
  }
  if (text == "reinhard") {
    *out = ToneMap::reinhard;
    return true;
  }
  return false;
}

float srgb_encode(float linear) {
  const float x = std::clamp(linear, 0.0f, 1.0f);
  return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
}

float srgb_decode(float encoded) {
  const float x = std::clamp(encoded, 0.0f, 1.0f);
  return x <= 0.04045f ? x / 12.92f : std::pow((x + 0.055f) / 1.055f, 2.4f);
}

glm::vec3 display_color(glm::vec3 radiance, const DisplaySettings& settings) {
  const float scale = std::exp2(settings.exposure_ev);
  glm::vec3 result;
  for (int c = 0; c < 3; ++c) {
    // NaN never reaches a file as garbage: it shows as black.
    float v = std::isnan(radiance[c]) ? 0.0f : std::max(radiance[c] * scale, 0.0f);
    if (settings.tone_map == ToneMap::reinhard) v = v / (1.0f + v);
    result[c] = srgb_encode(v);
  }
  return result;
}

std::uint8_t quantize_unorm8(float value) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(value, 0.0f, 1.0f) * 255.0f));
}

Image8 to_display(const Image& linear, const DisplaySettings& settings) {
  Image8 out(linear.width, linear.height);
  for (int y = 0; y < linear.height; ++y) {
    for (int x = 0; x < linear.width; ++x) {
      const glm::vec3 d = display_color(linear.at(x, y), settings);
      std::uint8_t* p = out.at(x, y);
      for (int c = 0; c < 3; ++c) p[c] = quantize_unorm8(d[c]);
    }
  }
  return out;
}

}  // namespace radlab
