#include "core/image_io.h"

#include <cstring>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"
#include "test_output.h"

namespace radlab {
namespace {

Image ramp(int w, int h) {
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) image.at(x, y) = glm::vec3(x * 0.25f, y * 1e-3f, 18.387f + x * y);
  }
  return image;
}

TEST(ImageIo, PngRoundTripsExactly) {
  const auto dir = testing::fresh_output_dir();
  Image8 image(5, 3);
  for (std::size_t i = 0; i < image.rgb.size(); ++i)
    image.rgb[i] = static_cast<std::uint8_t>(i * 7);
  const std::string path = (dir / "a.png").string();
  write_png(path, image);
  const Image8 back = read_png(path);
  EXPECT_EQ(back.width, 5);
  EXPECT_EQ(back.height, 3);
  EXPECT_EQ(back.rgb, image.rgb);
}

TEST(ImageIo, ExrAndPfmRoundTripFloatsExactly) {
  const auto dir = testing::fresh_output_dir();
  const Image image = ramp(7, 4);
  for (const char* name : {"a.exr", "a.pfm"}) {
    const std::string path = (dir / name).string();
    write_linear_image(path, image);
    const Image back = read_linear_image(path);
    ASSERT_EQ(back.width, image.width) << name;
    ASSERT_EQ(back.height, image.height) << name;
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
      EXPECT_EQ(back.pixels[i], image.pixels[i]) << name << " pixel " << i;
    }
  }
}

TEST(ImageIo, PfmRowsRunBottomUpOnDisk) {
  // Row 0 of an Image is the top row; PFM stores the bottom row first.
  const auto dir = testing::fresh_output_dir();
  Image image(1, 2);
  image.at(0, 0) = glm::vec3(1.0f);  // top
  image.at(0, 1) = glm::vec3(2.0f);  // bottom
  const std::string path = (dir / "rows.pfm").string();
  write_linear_image(path, image);
  std::ifstream in(path, std::ios::binary);
  std::string header((std::istreambuf_iterator<char>(in)), {});
  float first;
  std::memcpy(&first, header.data() + header.size() - 2 * sizeof(glm::vec3), sizeof(float));
  EXPECT_EQ(first, 2.0f);
}

TEST(ImageIo, FormatsComeFromExtensions) {
  ImageFormat f;
  EXPECT_TRUE(image_format_from_path("x/OUT.PNG", &f));
  EXPECT_EQ(f, ImageFormat::png);
  EXPECT_TRUE(image_format_from_path("a.b/out.exr", &f));
  EXPECT_EQ(f, ImageFormat::exr);
  EXPECT_TRUE(image_format_from_path("out.pfm", &f));
  EXPECT_EQ(f, ImageFormat::pfm);
  EXPECT_FALSE(image_format_from_path("out.jpg", &f));
  EXPECT_FALSE(image_format_from_path("a.png/out", &f));
}

TEST(ImageIo, ErrorsNameTheFile) {
  const auto dir = testing::fresh_output_dir();
  const std::string missing = (dir / "missing.exr").string();
  try {
    read_linear_image(missing);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), missing);
  }
  const std::string garbage = (dir / "garbage.png").string();
  std::ofstream(garbage) << "not a png";
  EXPECT_THROW(read_png(garbage), Error);
  const std::string truncated = (dir / "short.pfm").string();
  std::ofstream(truncated) << "PF\n4 4\n-1.0\n"
                           << "abc";
  EXPECT_THROW(read_linear_image(truncated), Error);
  EXPECT_THROW(write_png((dir / "no/such/folder/x.png").string(), Image8(1, 1)), Error);
}

}  // namespace
}  // namespace radlab
