#pragma once

#include "core/image.h"

namespace radlab {

// The screenshot-test metric used by radlab's own tests and by `radlab render --compare`.
//
// Both images are compared display-referred (8-bit sRGB, what a person sees). A pixel
// "differs" when any channel is off by more than `pixel_tolerance` (in [0, 1] display units);
// the images match when the share of differing pixels is at most the threshold. Counting
// pixels rather than averaging errors keeps the test blind to the ±1/255 noise and the odd edge
// pixel that llvmpipe produces on different CPUs, yet sensitive to anything a person would
// notice: a missing object, a wrong colour, a shifted camera.
struct CompareSettings {
  float pixel_tolerance = 0.05f;  // about 13/255
  double threshold = 0.01;        // at most 1 % of the pixels may differ
};

struct ImageDifference {
  bool same_size = false;
  double mean_abs = 0.0;  // mean over pixels and channels, display units
  double max_abs = 0.0;   // largest channel difference, display units
  double share_differing = 1.0;
};

ImageDifference compare_images(const Image8& image, const Image8& reference,
                               const CompareSettings& settings);

bool images_match(const ImageDifference& difference, const CompareSettings& settings);

// A picture of where two images of the same size differ: the reference in dim grey, pixels
// within tolerance tinted by their difference, differing pixels in red.
Image8 difference_image(const Image8& image, const Image8& reference,
                        const CompareSettings& settings);

}  // namespace radlab
