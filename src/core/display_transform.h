#pragma once

#include <string_view>

#include <glm/vec3.hpp>

#include "core/image.h"

namespace radlab {

// How linear radiance becomes a display value: exposure, tone map, then the sRGB transfer curve.
// The GL display shader (shaders/display.frag) implements the same formulas; a GL test checks
// that both agree, so PNGs, the window and reference comparisons all mean the same thing.
enum class ToneMap { clamp, reinhard };

struct DisplaySettings {
  float exposure_ev = 0.0f;  // radiance is scaled by 2^exposure_ev before tone mapping
  ToneMap tone_map = ToneMap::clamp;
};

// Parses "clamp" or "reinhard"; returns false for anything else.
bool parse_tone_map(std::string_view text, ToneMap* out);

// IEC 61966-2-1 sRGB encoding of a linear value in [0, 1].
float srgb_encode(float linear);
float srgb_decode(float encoded);

// Display value in [0, 1] (sRGB encoded) of a linear radiance.
glm::vec3 display_color(glm::vec3 radiance, const DisplaySettings& settings);

// Quantises a display value in [0, 1] to 8 bits, rounding to nearest.
std::uint8_t quantize_unorm8(float value);

// quantize_unorm8(srgb_encode(linear)), exactly, for any linear value (NaN aside), without the
// power: the first linear value of each of the 255 steps is found once, then a binary search.
std::uint8_t srgb_encode_unorm8(float linear);

Image8 to_display(const Image& linear, const DisplaySettings& settings);

}  // namespace radlab
