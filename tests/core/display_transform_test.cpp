#include "core/display_transform.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include <gtest/gtest.h>

namespace radlab {
namespace {

TEST(SrgbEncode, MatchesTheStandardAtKnownPoints) {
  EXPECT_FLOAT_EQ(srgb_encode(0.0f), 0.0f);
  EXPECT_FLOAT_EQ(srgb_encode(1.0f), 1.0f);
  // Linear segment below 0.0031308.
  EXPECT_FLOAT_EQ(srgb_encode(0.002f), 12.92f * 0.002f);
  // Mid grey: 0.18 linear is 0.4613561 encoded (1.055 · 0.18^(1/2.4) − 0.055).
  EXPECT_NEAR(srgb_encode(0.18f), 1.055 * std::pow(0.18, 1.0 / 2.4) - 0.055, 1e-6);
  // Out of range values clamp.
  EXPECT_FLOAT_EQ(srgb_encode(-1.0f), 0.0f);
  EXPECT_FLOAT_EQ(srgb_encode(7.0f), 1.0f);
}

TEST(SrgbEncode, DecodeInvertsEncode) {
  for (float x = 0.0f; x <= 1.0f; x += 0.01f) {
    EXPECT_NEAR(srgb_decode(srgb_encode(x)), x, 1e-5f) << x;
  }
}

// The table lookup is the power and the rounding exactly: on a sweep over the floats in [0, 1],
// on both sides of every step (where an off-by-one would show), and out of range.
TEST(SrgbEncodeUnorm8, IsTheCurveAndTheRoundingExactly) {
  auto reference = [](float v) { return quantize_unorm8(srgb_encode(v)); };
  const std::uint32_t one = std::bit_cast<std::uint32_t>(1.0f);
  for (std::uint32_t bits = 0; bits <= one; bits += 4099) {
    const float v = std::bit_cast<float>(bits);
    ASSERT_EQ(srgb_encode_unorm8(v), reference(v)) << v;
  }
  int steps = 0;
  for (std::uint32_t bits = 1; bits <= one; ++bits) {
    // Walk from one step to the next by bisection, then check around the step.
    const std::uint8_t below = reference(std::bit_cast<float>(bits - 1));
    if (reference(std::bit_cast<float>(bits)) == below) {
      std::uint32_t low = bits, high = one;
      if (reference(std::bit_cast<float>(high)) == below) break;
      while (high - low > 1) {
        const std::uint32_t mid = low + (high - low) / 2;
        (reference(std::bit_cast<float>(mid)) == below ? low : high) = mid;
      }
      bits = high;
    }
    ++steps;
    for (std::uint32_t b = bits - 2; b <= bits + 2 && b <= one; ++b) {
      const float v = std::bit_cast<float>(b);
      ASSERT_EQ(srgb_encode_unorm8(v), reference(v)) << v;
    }
  }
  EXPECT_EQ(steps, 255);
  for (float v : {-1.0f, 1.0f, 1.5f, 1e30f, std::numeric_limits<float>::infinity()})
    EXPECT_EQ(srgb_encode_unorm8(v), reference(v)) << v;
}

// The image conversion (in bands over the cores) gives what display_color gives pixel by pixel.
TEST(ToDisplay, IsDisplayColorQuantisedForEveryPixel) {
  Image linear(700, 400);  // over the size where the rows are split into bands
  for (int y = 0; y < linear.height; ++y)
    for (int x = 0; x < linear.width; ++x)
      linear.at(x, y) = glm::vec3(x / 350.0f, y / 399.0f, std::fmod(0.37f * (x + y), 3.0f) - 1.0f);
  linear.at(3, 4) = glm::vec3(std::nanf(""), 0.5f, 0.0f);
  for (DisplaySettings settings : {DisplaySettings{}, DisplaySettings{1.5f, ToneMap::reinhard}}) {
    const Image8 out = to_display(linear, settings);
    for (int y = 0; y < linear.height; ++y) {
      for (int x = 0; x < linear.width; ++x) {
        const glm::vec3 d = display_color(linear.at(x, y), settings);
        for (int c = 0; c < 3; ++c)
          ASSERT_EQ(out.at(x, y)[c], quantize_unorm8(d[c])) << x << "," << y;
      }
    }
  }
}

TEST(DisplayColor, ExposureScalesByPowersOfTwo) {
  DisplaySettings one_stop_up;
  one_stop_up.exposure_ev = 1.0f;
  const glm::vec3 a = display_color(glm::vec3(0.1f), one_stop_up);
  const glm::vec3 b = display_color(glm::vec3(0.2f), DisplaySettings{});
  EXPECT_FLOAT_EQ(a.x, b.x);
}

TEST(DisplayColor, ReinhardMapsOneToAHalf) {
  DisplaySettings reinhard;
  reinhard.tone_map = ToneMap::reinhard;
  EXPECT_FLOAT_EQ(display_color(glm::vec3(1.0f), reinhard).y, srgb_encode(0.5f));
  // Nothing saturates under Reinhard: a very bright value stays just below white.
  EXPECT_LT(display_color(glm::vec3(1000.0f), reinhard).x, 1.0f);
}

TEST(DisplayColor, NanAndNegativeShowAsBlack) {
  const glm::vec3 d = display_color(glm::vec3(std::nanf(""), -3.0f, 0.0f), DisplaySettings{});
  EXPECT_EQ(d, glm::vec3(0.0f));
}

TEST(ToDisplay, QuantisesToNearest) {
  EXPECT_EQ(quantize_unorm8(0.0f), 0);
  EXPECT_EQ(quantize_unorm8(1.0f), 255);
  EXPECT_EQ(quantize_unorm8(0.5f), 128);  // 127.5 rounds up
  EXPECT_EQ(quantize_unorm8(2.0f), 255);
  Image linear(2, 1);
  linear.at(0, 0) = glm::vec3(1.0f, 0.0f, 0.18f);
  linear.at(1, 0) = glm::vec3(0.5f);
  const Image8 d = to_display(linear, DisplaySettings{});
  EXPECT_EQ(d.at(0, 0)[0], 255);
  EXPECT_EQ(d.at(0, 0)[1], 0);
  EXPECT_EQ(d.at(0, 0)[2], quantize_unorm8(srgb_encode(0.18f)));
  EXPECT_EQ(d.at(1, 0)[0], quantize_unorm8(srgb_encode(0.5f)));
}

TEST(ParseToneMap, KnowsItsNames) {
  ToneMap t = ToneMap::reinhard;
  EXPECT_TRUE(parse_tone_map("clamp", &t));
  EXPECT_EQ(t, ToneMap::clamp);
  EXPECT_TRUE(parse_tone_map("reinhard", &t));
  EXPECT_EQ(t, ToneMap::reinhard);
  EXPECT_FALSE(parse_tone_map("aces", &t));
}

}  // namespace
}  // namespace radlab
