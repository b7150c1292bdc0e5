#include "core/display_transform.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <thread>
#include <vector>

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

namespace {

// The 8-bit sRGB code of a linear value without the power. step_start[k] is the least
// non-negative float whose code is at least k (k = 1 … 255; 256: never): the code is monotone in
// the value (the curve rises, rounding keeps order), so bisection over the floats' bit patterns
// (ordered like the values for non-negative floats) finds each. The code at the start of each
// bucket of the top 16 bits of the float (7 bits of mantissa, 1/128 of the value wide) then
// leaves at most one step inside the bucket: the steps are at least 1/112 wide near 1, and
// wider relative to the value further down.
struct SrgbTable {
  std::array<float, 257> step_start{};
  std::vector<std::uint8_t> bucket_code;

  SrgbTable() {
    auto code = [](std::uint32_t bits) {
      return quantize_unorm8(srgb_encode(std::bit_cast<float>(bits)));
    };
    const std::uint32_t one = std::bit_cast<std::uint32_t>(1.0f);
    for (int k = 1; k < 256; ++k) {
      std::uint32_t low = 0, high = one;  // code(low) < k <= code(high)
      while (high - low > 1) {
        const std::uint32_t mid = low + (high - low) / 2;
        (code(mid) >= k ? high : low) = mid;
      }
      step_start[k] = std::bit_cast<float>(high);
    }
    step_start[256] = std::numeric_limits<float>::infinity();
    bucket_code.resize((one >> 16) + 1);
    for (std::uint32_t b = 0; b < bucket_code.size(); ++b) bucket_code[b] = code(b << 16);
  }

  std::uint8_t operator()(float linear) const {
    if (!(linear > 0.0f)) return 0;
    if (linear >= 1.0f) return 255;
    int c = bucket_code[std::bit_cast<std::uint32_t>(linear) >> 16];
    while (linear >= step_start[c + 1]) ++c;
    return static_cast<std::uint8_t>(c);
  }
};

const SrgbTable& srgb_table() {
  static const SrgbTable table;
  return table;
}

}  // namespace

std::uint8_t srgb_encode_unorm8(float linear) { return srgb_table()(linear); }

Image8 to_display(const Image& linear, const DisplaySettings& settings) {
  Image8 out(linear.width, linear.height);
  const float scale = std::exp2(settings.exposure_ev);
  const SrgbTable& srgb = srgb_table();
  auto rows = [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      for (int x = 0; x < linear.width; ++x) {
        const glm::vec3 radiance = linear.at(x, y);
        std::uint8_t* p = out.at(x, y);
        for (int c = 0; c < 3; ++c) {
          // display_color's steps, then its sRGB curve and the rounding as one table lookup.
          float v = std::isnan(radiance[c]) ? 0.0f : std::max(radiance[c] * scale, 0.0f);
          if (settings.tone_map == ToneMap::reinhard) v = v / (1.0f + v);
          p[c] = srgb(v);
        }
      }
    }
  };
  // The power and the rounding took 0.1 s of a 2048² frame on one core, a third of tracing it
  // with a point light: a lookup instead, in bands of rows over the cores (each its own rows).
  const long long pixels = static_cast<long long>(linear.width) * linear.height;
  const int bands =
      pixels < (1 << 18)
          ? 1
          : static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 16u));
  std::vector<std::thread> workers;
  for (int b = 1; b < bands; ++b)
    workers.emplace_back(rows, linear.height * b / bands, linear.height * (b + 1) / bands);
  rows(0, linear.height / bands);
  for (std::thread& w : workers) w.join();
  return out;
}

}  // namespace radlab
