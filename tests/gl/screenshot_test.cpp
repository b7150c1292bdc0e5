// Screenshot tests: shipped scenes rendered headless and compared with golden images in
// tests/golden using radlab's own metric (the one `radlab render --compare` uses). On failure
// the render and a difference image are left in the test output folder.
//
// To accept a deliberate change of the pictures: RADLAB_UPDATE_GOLDEN=1 ctest -R Screenshot,
// then look at every changed file under tests/golden before committing it.

#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/image_compare.h"
#include "core/image_io.h"
#include "gl/headless_renderer.h"
#include "scene/albedo_mesh.h"
#include "scene/camera.h"
#include "scene/gltf/gltf_loader.h"
#include "test_output.h"

namespace radlab {
namespace {

struct ScreenshotCase {
  const char* scene;   // path
  const char* golden;  // file name in tests/golden
};

// Readable test names in failure messages instead of a byte dump.
void PrintTo(const ScreenshotCase& c, std::ostream* os) { *os << c.golden; }

class ScreenshotTest : public ::testing::TestWithParam<ScreenshotCase> {};

TEST_P(ScreenshotTest, AlbedoViewMatchesGolden) {
  const ScreenshotCase& c = GetParam();
  std::vector<std::string> warnings;
  const Scene scene = load_gltf(c.scene, &warnings);
  std::unique_ptr<HeadlessRenderer> renderer;
  try {
    renderer = std::make_unique<HeadlessRenderer>();
  } catch (const Error& e) {
    FAIL() << "cannot create an OSMesa OpenGL 4.5 core context: " << e.what();
  }
  const RenderedFrame frame =
      renderer->render(albedo_mesh(scene), default_camera(scene), scene_bounds(scene), 128, 128,
                       ShadingSettings{true}, DisplaySettings{});

  const std::string golden = std::string(RADLAB_GOLDEN_DIR) + "/" + c.golden;
  if (std::getenv("RADLAB_UPDATE_GOLDEN")) {
    write_png(golden, frame.display);
    GTEST_SKIP() << "wrote " << golden;
  }
  ASSERT_TRUE(std::filesystem::exists(golden))
      << golden << " is missing; create it with RADLAB_UPDATE_GOLDEN=1";
  const Image8 reference = read_png(golden);
  const CompareSettings settings;
  const ImageDifference d = compare_images(frame.display, reference, settings);
  if (!images_match(d, settings)) {
    const auto dir = testing::fresh_output_dir();
    write_png((dir / "render.png").string(), frame.display);
    if (d.same_size)
      write_png((dir / "diff.png").string(), difference_image(frame.display, reference, settings));
    ADD_FAILURE() << c.scene << ": " << 100.0 * d.share_differing
                  << " % of pixels differ (render and diff in " << dir << ")";
  }
  // The metric must also be able to fail: the same render through another camera differs.
  Camera moved = default_camera(scene);
  moved.eye += 0.3f * (moved.target - moved.eye);
  const RenderedFrame other = renderer->render(albedo_mesh(scene), moved, scene_bounds(scene), 128,
                                               128, ShadingSettings{true}, DisplaySettings{});
  EXPECT_FALSE(images_match(compare_images(other.display, reference, settings), settings));
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, ScreenshotTest,
    ::testing::Values(ScreenshotCase{RADLAB_ASSETS_DIR "/cornell_box.gltf",
                                     "cornell_box_albedo_128.png"},
                      ScreenshotCase{RADLAB_ASSETS_DIR "/cornell_mirror_glass.gltf",
                                     "cornell_mirror_glass_albedo_128.png"},
                      ScreenshotCase{RADLAB_TEST_DATA_DIR "/Box.gltf", "box_albedo_128.png"}),
    [](const ::testing::TestParamInfo<ScreenshotCase>& info) {
      std::string name = std::filesystem::path(info.param.golden).stem().string();
      for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return name;
    });

}  // namespace
}  // namespace radlab
