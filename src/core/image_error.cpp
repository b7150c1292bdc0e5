#include "core/image_error.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace radlab {

ImageError image_error(const Image& image, const Image& reference) {
  assert(image.width == reference.width && image.height == reference.height);
  double clamped_sq = 0.0, clamped_ref = 0.0, sq = 0.0, ref = 0.0;
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const double x = image.pixels[i][c], r = reference.pixels[i][c];
      const double xc = std::clamp(x, 0.0, 1.0), rc = std::clamp(r, 0.0, 1.0);
      clamped_sq += (xc - rc) * (xc - rc);
      clamped_ref += rc;
      sq += (x - r) * (x - r);
      ref += r;
    }
  }
  const double n = 3.0 * static_cast<double>(std::max<std::size_t>(image.pixels.size(), 1));
  ImageError e;
  e.display_relative_rmse = clamped_ref > 0.0 ? std::sqrt(clamped_sq / n) / (clamped_ref / n) : 0.0;
  e.relative_rmse = ref > 0.0 ? std::sqrt(sq / n) / (ref / n) : 0.0;
  return e;
}

Image box_downsample(const Image& image, int factor) {
  assert(factor >= 1 && image.width % factor == 0 && image.height % factor == 0);
  Image out(image.width / factor, image.height / factor);
  const float scale = 1.0f / static_cast<float>(factor * factor);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) out.at(x / factor, y / factor) += image.at(x, y) * scale;
  }
  return out;
}

}  // namespace radlab
