// The emitters' edges drawn again at many more samples (--emitter-edge-samples, and what
// render --time-limit chooses): on the Cornell box they are where the display-referred error
// lies once the frame's samples are few, and what they cost is what time_budget predicts.

#include <string>

#include <gtest/gtest.h>

#include "app/pipeline/time_budget.h"
#include "app/radlab_process.h"
#include "core/image_error.h"
#include "core/image_io.h"
#include "scene/scene_loader.h"
#include "test_output.h"

namespace radlab {
namespace {

using testing::CommandRun;
using testing::kCornell;
using testing::run_radlab;

// At 4 × 4 samples a pixel the light's edge holds most of the error against Mitsuba's
// reference (its pixels turn white on display from 4 % coverage): 9.2 % in all, 89 % of its
// square within 2 pixels of the light. At 32 × 32 there, 3.1 %.
TEST(EmitterEdges, TakeTheLightsEdgeErrorAwayFromTheGouraudView) {
  const auto dir = testing::fresh_output_dir();
  const std::string plain = (dir / "plain.exr").string(), edges = (dir / "edges.exr").string();
  const std::string common = "render " + kCornell +
                             " --size 128x128 --supersample 4 --form-factors raycast"
                             " --shadow-rays 1 --elements-per-patch 4 --tolerance 0.05"
                             " --vertex-gather 64 ";
  ASSERT_EQ(run_radlab(common + "-o " + plain).exit_code, 0);
  const CommandRun run = run_radlab(common + "--emitter-edge-samples 32 -o " + edges);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const Image reference =
      read_linear_image(std::string(RADLAB_ASSETS_DIR) + "/cornell_box.ref-128.exr");
  const double before = image_error(read_linear_image(plain), reference).display_relative_rmse;
  const double after = image_error(read_linear_image(edges), reference).display_relative_rmse;
  EXPECT_LT(after, 0.5 * before) << before << " -> " << after;
  EXPECT_EQ(run_radlab(common + "--emitter-edge-samples 1 -o " + edges).exit_code, 2);
  EXPECT_EQ(run_radlab(common + "--emitter-edge-samples 33 -o " + edges).exit_code, 2);
}

TEST(EmitterEdges, RenderTimeLimitDrawsThemWhereTheyFit) {
  const auto dir = testing::fresh_output_dir();
  const CommandRun run = run_radlab("render " + kCornell + " --time-limit 2 --size 128x128 -o " +
                                    (dir / "t.exr").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  // Unless the time ran out for the frame itself (a loaded machine, the sanitizer build: the
  // gather's overrun left a frame below 4 × 4, which the edges may not take time from).
  bool starved = false;
  for (const char* small : {"render: 1x1 samples", "render: 2x2 samples", "render: 3x3 samples"})
    starved = starved || run.output.find(small) != std::string::npos;
  if (!starved)
    EXPECT_NE(run.output.find("the emitters' edges at 32x32 samples a pixel"), std::string::npos)
        << run.output;
  // Looking down at the floor from under the light: no emitter in view, no time kept for one
  // (a reserve for nothing took the furnished room's whole gather at S = 0.5). The Gouraud
  // view asked for: with no light in view --time-limit alone would trace.
  const CommandRun away = run_radlab("render " + kCornell +
                                     " --time-limit 1 --size 64x64 --eye 0.278,0.4,0.278"
                                     " --target 0.28,0,0.27 --mode radiosity -o " +
                                     (dir / "away.exr").string());
  ASSERT_EQ(away.exit_code, 0) << away.output;
  EXPECT_EQ(away.output.find("emitters' edges"), std::string::npos) << away.output;
  EXPECT_EQ(away.output.find("vertex gather: none"), std::string::npos) << away.output;
}

// The refinement's samples: 32 × 32 where they fit, else 16 × 16, and none that the frame's
// own samples already match; the cost grows with the pixels and the samples.
TEST(EmitterEdges, GetTheMostSamplesTheirBudgetAllows) {
  const double scene = 2000.0;  // triangles drawn
  const long long pixels = 400;
  const double s16 = predicted_refine_seconds(scene, 16, pixels);
  const double s32 = predicted_refine_seconds(scene, 32, pixels);
  EXPECT_GT(s16, 0.0);
  EXPECT_GT(s32, s16);
  // Both draw the scene 16 times (shifted grids); beyond that the cost is the samples',
  // linear in the pixels.
  const double s32_twice = predicted_refine_seconds(scene, 32, 2 * pixels);
  EXPECT_GT(s32_twice, s32);
  EXPECT_NEAR(predicted_refine_seconds(scene, 32, 3 * pixels) - s32_twice, s32_twice - s32, 1e-12);
  // 32² − 16² samples a pixel are three times 16²: so is their cost.
  EXPECT_NEAR(s32 - s16, 3.0 * (predicted_refine_seconds(scene, 16, 2 * pixels) - s16), 1e-12);
  EXPECT_EQ(light_edge_supersample_within(scene, s32, pixels, 1), 32);
  EXPECT_EQ(light_edge_supersample_within(scene, 0.5 * (s16 + s32), pixels, 1), 16);
  EXPECT_EQ(light_edge_supersample_within(scene, 0.9 * s16, pixels, 1), 0);
  EXPECT_EQ(light_edge_supersample_within(scene, 10.0, pixels, 16), 32);
  EXPECT_EQ(light_edge_supersample_within(scene, 0.5 * (s16 + s32), pixels, 16), 0);
  EXPECT_EQ(light_edge_supersample_within(scene, 10.0, pixels, 32), 0);
  EXPECT_EQ(light_edge_supersample_within(scene, 10.0, 0, 1), 0);  // no emitter in view
}

}  // namespace
}  // namespace radlab
