#pragma once

#include "core/image.h"

namespace radlab {

// How far an image is from a reference, as `radlab bench` reports it.
struct ImageError {
  // The headline: both images clamped to [0, 1] radiance (exposure 0), then
  // sqrt(mean((x − ref)²)) / mean(ref) over pixels and channels. Unclamped, the directly
  // visible light's edge pixels (radiance ~18 against walls below 1) dominate every method.
  double display_relative_rmse = 0.0;
  double relative_rmse = 0.0;  // the same, unclamped
};

// The images must be the same size (asserted).
ImageError image_error(const Image& image, const Image& reference);

// Each factor × factor block averaged into one pixel: a box pixel filter from a supersampled
// render (the reference's filter). Width and height must be multiples of factor.
Image box_downsample(const Image& image, int factor);

}  // namespace radlab
