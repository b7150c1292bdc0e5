#include "core/image_compare.h"

#include <gtest/gtest.h>

namespace radlab {
namespace {

Image8 flat(int w, int h, std::uint8_t value) {
  Image8 image(w, h);
  std::fill(image.rgb.begin(), image.rgb.end(), value);
  return image;
}

TEST(CompareImages, IdenticalImagesMatchWithZeroDifference) {
  const Image8 a = flat(10, 10, 100);
  const ImageDifference d = compare_images(a, a, CompareSettings{});
  EXPECT_TRUE(d.same_size);
  EXPECT_EQ(d.share_differing, 0.0);
  EXPECT_EQ(d.mean_abs, 0.0);
  EXPECT_TRUE(images_match(d, CompareSettings{}));
}

TEST(CompareImages, SmallNoiseEverywhereStillMatches) {
  // llvmpipe on another CPU may round differently by a level or two everywhere.
  const Image8 a = flat(10, 10, 100);
  const Image8 b = flat(10, 10, 102);
  const ImageDifference d = compare_images(a, b, CompareSettings{});
  EXPECT_EQ(d.share_differing, 0.0);
  EXPECT_NEAR(d.mean_abs, 2.0 / 255.0, 1e-12);
  EXPECT_TRUE(images_match(d, CompareSettings{}));
}

TEST(CompareImages, CountsPixelsOverTheTolerance) {
  const Image8 a = flat(10, 10, 100);
  Image8 b = a;
  b.at(3, 4)[1] = 200;  // one channel of one pixel of 100
  b.at(7, 7)[2] = 0;
  const ImageDifference d = compare_images(b, a, CompareSettings{});
  EXPECT_DOUBLE_EQ(d.share_differing, 0.02);
  EXPECT_NEAR(d.max_abs, 100.0 / 255.0, 1e-12);
  CompareSettings strict;
  strict.threshold = 0.01;
  EXPECT_FALSE(images_match(d, strict));
  CompareSettings lenient;
  lenient.threshold = 0.02;
  EXPECT_TRUE(images_match(d, lenient));
}

TEST(CompareImages, DifferentSizesNeverMatch) {
  const ImageDifference d = compare_images(flat(4, 4, 0), flat(4, 5, 0), CompareSettings{});
  EXPECT_FALSE(d.same_size);
  EXPECT_FALSE(images_match(d, CompareSettings{}));
}

TEST(DifferenceImage, MarksDifferingPixelsRed) {
  const Image8 a = flat(3, 1, 50);
  Image8 b = a;
  b.at(1, 0)[0] = 250;
  const Image8 diff = difference_image(b, a, CompareSettings{});
  EXPECT_EQ(diff.at(1, 0)[0], 255);
  EXPECT_EQ(diff.at(1, 0)[1], 0);
  EXPECT_NE(diff.at(0, 0)[1], 0);  // context pixels are grey, not red
}

}  // namespace
}  // namespace radlab
