#include "core/image_compare.h"

#include <algorithm>
#include <cassert>
#include <cstdlib>

namespace radlab {
namespace {

int channel_difference(const std::uint8_t* a, const std::uint8_t* b, int c) {
  return std::abs(static_cast<int>(a[c]) - static_cast<int>(b[c]));
}

int pixel_difference(const std::uint8_t* a, const std::uint8_t* b) {
  return std::max(
      {channel_difference(a, b, 0), channel_difference(a, b, 1), channel_difference(a, b, 2)});
}

}  // namespace

ImageDifference compare_images(const Image8& image, const Image8& reference,
                               const CompareSettings& settings) {
  ImageDifference result;
  result.same_size = image.width == reference.width && image.height == reference.height;
  if (!result.same_size || image.width == 0 || image.height == 0) return result;

  const int tolerance = static_cast<int>(settings.pixel_tolerance * 255.0f);
  long long sum = 0;
  long long differing = 0;
  int worst = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* a = image.at(x, y);
      const std::uint8_t* b = reference.at(x, y);
      for (int c = 0; c < 3; ++c) sum += channel_difference(a, b, c);
      const int d = pixel_difference(a, b);
      worst = std::max(worst, d);
      if (d > tolerance) ++differing;
    }
  }
  const double pixels = static_cast<double>(image.width) * image.height;
  result.mean_abs = static_cast<double>(sum) / (3.0 * pixels * 255.0);
  result.max_abs = worst / 255.0;
  result.share_differing = static_cast<double>(differing) / pixels;
  return result;
}

bool images_match(const ImageDifference& difference, const CompareSettings& settings) {
  return difference.same_size && difference.share_differing <= settings.threshold;
}

Image8 difference_image(const Image8& image, const Image8& reference,
                        const CompareSettings& settings) {
  assert(image.width == reference.width && image.height == reference.height);
  const int tolerance = static_cast<int>(settings.pixel_tolerance * 255.0f);
  Image8 out(image.width, image.height);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* a = image.at(x, y);
      const std::uint8_t* b = reference.at(x, y);
      std::uint8_t* o = out.at(x, y);
      const int d = pixel_difference(a, b);
      if (d > tolerance) {
        o[0] = 255;
        o[1] = 0;
        o[2] = 0;
      } else {
        const int grey = (b[0] + b[1] + b[2]) / 12;  // a quarter of the mean, as context
        const int tint = std::min(255, grey + d * 8);
        o[0] = static_cast<std::uint8_t>(tint);
        o[1] = static_cast<std::uint8_t>(grey);
        o[2] = static_cast<std::uint8_t>(grey);
      }
    }
  }
  return out;
}

}  // namespace radlab
