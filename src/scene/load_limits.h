#pragma once

#include <cstddef>

#include "scene/texture.h"

namespace radlab {

// Limits that keep a hostile file from eating the machine, whatever its format.
struct LoadLimits {
  std::size_t max_file_bytes = std::size_t{1} << 30;  // the scene file and each file it names
  std::size_t max_triangles = 20'000'000;
  TextureLimits texture;  // each image a material uses
};

}  // namespace radlab
