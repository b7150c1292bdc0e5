// --frame-renderer: the radiosity view drawn by OpenGL or by camera rays (Embree) is the same
// picture, per-pixel direct light, its shadows per pixel and the emitters' refined edges
// included: on the Cornell box the two agree far closer than either is to the reference, and a
// screenshot test of one passes against the other.

#include <string>

#include <gtest/gtest.h>

#include "app/radlab_process.h"
#include "core/image_error.h"
#include "core/image_io.h"
#include "test_output.h"

namespace radlab {
namespace {

using testing::CommandRun;
using testing::kCornell;
using testing::run_radlab;

const std::string kSettings =
    " --size 96x96 --form-factors raycast --shadow-rays 1 --elements-per-patch 3"
    " --tolerance 0.05 --vertex-gather 32 --pixel-shadow-samples 16 ";

TEST(FrameRenderer, RaysAndOpenGlDrawTheSamePicture) {
  const auto dir = testing::fresh_output_dir();
  for (const char* samples : {"--supersample 3 --emitter-edge-samples 16", "--supersample 4"}) {
    const std::string gl = (dir / "gl.exr").string(), rays = (dir / "rays.exr").string();
    const std::string common = "render " + kCornell + kSettings + samples;
    const CommandRun a = run_radlab(common + " --frame-renderer opengl -o " + gl);
    ASSERT_EQ(a.exit_code, 0) << a.output;
    const CommandRun b = run_radlab(common + " --frame-renderer embree -o " + rays);
    ASSERT_EQ(b.exit_code, 0) << b.output;
    const Image by_gl = read_linear_image(gl), by_rays = read_linear_image(rays);
    const ImageError between = image_error(by_rays, by_gl);
    // They part where a sample lies on an edge, which the rasteriser's rule and the rays
    // resolve to either side: at 4 × 4 a column of pixels whose centres lie on the tall box's
    // front edge takes its per-pixel light from the other face (0.56 %).
    EXPECT_LT(between.relative_rmse, 0.01) << samples;
    EXPECT_LT(between.display_relative_rmse, 0.01) << samples;
    // Their mean radiance alike: no light lost or gained by either.
    double mean_gl = 0.0, mean_rays = 0.0;
    for (std::size_t i = 0; i < by_gl.pixels.size(); ++i) {
      mean_gl += by_gl.pixels[i].x;
      mean_rays += by_rays.pixels[i].x;
    }
    EXPECT_GT(mean_gl, 0.0);
    EXPECT_NEAR(mean_rays / mean_gl, 1.0, 2e-3) << samples;
  }
}

TEST(FrameRenderer, AScreenshotOfTheRaysPassesAgainstOneByOpenGl) {
  const auto dir = testing::fresh_output_dir();
  const std::string gl = (dir / "gl.png").string(), rays = (dir / "rays.png").string();
  const std::string common = "render " + kCornell + kSettings + "--supersample 2";
  ASSERT_EQ(run_radlab(common + " -o " + gl).exit_code, 0);  // OpenGL: the default
  const CommandRun run =
      run_radlab(common + " --frame-renderer embree -o " + rays + " --compare " + gl);
  EXPECT_EQ(run.exit_code, 0) << run.output;
}

// The time limit's own choice is the rays, but a textured scene's albedo at the pixel is GL's.
TEST(FrameRenderer, TheTimeLimitDrawsByRaysAllButATexturedScene) {
  const auto dir = testing::fresh_output_dir();
  const std::string out =
      " --size 32x32 --time-limit 0.3 --mode radiosity -o " + (dir / "x.exr").string();
  const CommandRun plain = run_radlab("render " + kCornell + out);
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  EXPECT_NE(plain.output.find(", frame embree\n"), std::string::npos) << plain.output;
  const CommandRun textured =
      run_radlab("render " RADLAB_CORPUS_DIR "/texture_external.gltf" + out);
  ASSERT_EQ(textured.exit_code, 0) << textured.output;
  EXPECT_NE(textured.output.find(", frame opengl\n"), std::string::npos) << textured.output;
  // Asked for by name, GL keeps the time-limited frame.
  const CommandRun gl = run_radlab("render " + kCornell + out + " --frame-renderer opengl");
  ASSERT_EQ(gl.exit_code, 0) << gl.output;
  EXPECT_NE(gl.output.find(", frame opengl\n"), std::string::npos) << gl.output;
}

TEST(FrameRenderer, OnlyOpenGlOrEmbreeAreRenderers) {
  const auto dir = testing::fresh_output_dir();
  const CommandRun run =
      run_radlab("render " + kCornell + " --frame-renderer vulkan -o " + (dir / "x.png").string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("--frame-renderer"), std::string::npos) << run.output;
  // Only the radiosity view has a frame to draw so.
  for (const char* mode : {"albedo", "raytrace", "pathtrace"}) {
    const CommandRun other = run_radlab("render " + kCornell + " --mode " + mode +
                                        " --frame-renderer embree -o " + (dir / "x.png").string());
    EXPECT_EQ(other.exit_code, 2) << mode;
    EXPECT_NE(other.output.find("for the radiosity view"), std::string::npos) << other.output;
  }
}

}  // namespace
}  // namespace radlab
