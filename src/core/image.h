#pragma once

#include <cassert>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace radlab {

// A linear floating-point RGB image. Pixel values are radiance (W·sr⁻¹·m⁻²); row 0 is the top
// row, as in image files.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<glm::vec3> pixels;

  Image() = default;
  Image(int w, int h) : width(w), height(h), pixels(static_cast<size_t>(w) * h, glm::vec3(0)) {}

  glm::vec3& at(int x, int y) {
    assert(x >= 0 && x < width && y >= 0 && y < height);
    return pixels[static_cast<size_t>(y) * width + x];
  }
  const glm::vec3& at(int x, int y) const {
    assert(x >= 0 && x < width && y >= 0 && y < height);
    return pixels[static_cast<size_t>(y) * width + x];
  }
};

// An 8-bit display-referred RGB image (sRGB encoded), as written to PNG. Row 0 is the top row.
struct Image8 {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // 3 bytes a pixel

  Image8() = default;
  Image8(int w, int h) : width(w), height(h), rgb(static_cast<size_t>(w) * h * 3, 0) {}

  std::uint8_t* at(int x, int y) {
    assert(x >= 0 && x < width && y >= 0 && y < height);
    return &rgb[(static_cast<size_t>(y) * width + x) * 3];
  }
  const std::uint8_t* at(int x, int y) const {
    assert(x >= 0 && x < width && y >= 0 && y < height);
    return &rgb[(static_cast<size_t>(y) * width + x) * 3];
  }
};

}  // namespace radlab
