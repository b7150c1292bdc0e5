#include "core/image_error.h"

#include <gtest/gtest.h>

#include <cmath>

namespace radlab {
namespace {

Image flat(int w, int h, glm::vec3 value) {
  Image image(w, h);
  for (glm::vec3& p : image.pixels) p = value;
  return image;
}

TEST(ImageError, IdenticalImagesHaveNone) {
  const Image a = flat(4, 4, glm::vec3(0.3f, 2.0f, 0.0f));
  const ImageError e = image_error(a, a);
  EXPECT_EQ(e.display_relative_rmse, 0.0);
  EXPECT_EQ(e.relative_rmse, 0.0);
}

TEST(ImageError, IsTheRmseOverTheMeanAndClampsForTheDisplayFigure) {
  // Reference: half the pixels 0.2, half 0.6 (mean 0.4); the image is off by 0.1 everywhere.
  Image reference(2, 1), image(2, 1);
  reference.pixels = {glm::vec3(0.2f), glm::vec3(0.6f)};
  image.pixels = {glm::vec3(0.3f), glm::vec3(0.5f)};
  const ImageError e = image_error(image, reference);
  EXPECT_NEAR(e.relative_rmse, 0.1 / 0.4, 1e-6);
  EXPECT_NEAR(e.display_relative_rmse, 0.1 / 0.4, 1e-6);
  // Above 1 the display figure sees nothing: a light at 18 or 20 reads 1 either way.
  reference.pixels[1] = glm::vec3(18.0f);
  image.pixels[1] = glm::vec3(20.0f);
  image.pixels[0] = reference.pixels[0];
  const ImageError light = image_error(image, reference);
  EXPECT_EQ(light.display_relative_rmse, 0.0);
  EXPECT_NEAR(light.relative_rmse, std::sqrt(4.0 / 2.0) / ((0.2 + 18.0) / 2.0), 1e-6);
}

TEST(BoxDownsample, AveragesEachBlock) {
  Image image(4, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) image.at(x, y) = glm::vec3(static_cast<float>(x + 4 * y));
  const Image small = box_downsample(image, 2);
  ASSERT_EQ(small.width, 2);
  ASSERT_EQ(small.height, 1);
  EXPECT_FLOAT_EQ(small.at(0, 0).x, (0 + 1 + 4 + 5) / 4.0f);
  EXPECT_FLOAT_EQ(small.at(1, 0).x, (2 + 3 + 6 + 7) / 4.0f);
}

}  // namespace
}  // namespace radlab
