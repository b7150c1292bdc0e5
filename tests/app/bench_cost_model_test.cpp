#include "app/bench/bench_cost_model.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/pipeline/time_budget.h"
#include "app/radlab_process.h"
#include "scene/scene_loader.h"
#include "test_output.h"

namespace radlab {
namespace {

using testing::CommandRun;
using testing::run_radlab;

// Data made by known coefficients is fitted back to them exactly (it has no noise).
TEST(FitRelativeNonnegative, RecoversTheCoefficientsOfExactData) {
  const std::vector<double> truth = {0.02, 3e-7, 4e-8};
  std::vector<double> a, b;
  for (double t : {36.0, 900.0, 6000.0, 35000.0})
    for (double n : {16384.0, 262144.0, 4194304.0}) {
      a.insert(a.end(), {1.0, t, n});
      b.push_back(truth[0] + truth[1] * t + truth[2] * n);
    }
  const std::vector<double> fit = fit_relative_nonnegative(a, b, 3);
  ASSERT_EQ(fit.size(), 3u);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(fit[j] / truth[j], 1.0, 1e-9) << j;
}

// Where the unconstrained fit wants a negative coefficient, that term is dropped (0) and the
// others refitted: y = 2x exactly, with a constant term that would go negative on data y = 2x − 1.
TEST(FitRelativeNonnegative, KeepsEveryCoefficientNonNegative) {
  std::vector<double> a, b;
  for (double x : {1.0, 2.0, 3.0, 5.0, 8.0}) {
    a.insert(a.end(), {1.0, x});
    b.push_back(2.0 * x - 0.5);
  }
  const std::vector<double> fit = fit_relative_nonnegative(a, b, 2);
  EXPECT_EQ(fit[0], 0.0);
  EXPECT_GT(fit[1], 0.0);
  // The one-term relative fit of b ≈ c·x: c = Σ(x/b) / Σ(x/b)².
  double s1 = 0.0, s2 = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const double r = a[2 * i + 1] / b[i];
    s1 += r;
    s2 += r * r;
  }
  EXPECT_NEAR(fit[1], s1 / s2, 1e-12);
}

TEST(ParseRenderStages, ReadsTheLineAndRefusesOthers) {
  const RenderStages s = parse_render_stages(
      "time limit 1 s: ...\nstages: load 0.0120 s, mesh 0.0300 s, solve 0.4000 s, gather 0.2000 "
      "s, render 0.0900 s (predicted 0.0800 s, 12x12 samples, 144 drawn, 36 triangles), total "
      "0.7500 s\nwrote x.exr\n");
  ASSERT_TRUE(s.parsed);
  EXPECT_DOUBLE_EQ(s.load, 0.012);
  EXPECT_DOUBLE_EQ(s.render, 0.09);
  EXPECT_DOUBLE_EQ(s.predicted_render, 0.08);
  EXPECT_EQ(s.supersample, 12);
  EXPECT_EQ(s.samples_drawn, 144);
  EXPECT_DOUBLE_EQ(s.triangles, 36.0);
  EXPECT_DOUBLE_EQ(s.total, 0.75);
  EXPECT_EQ(s.edge_supersample, 0);  // a line from before the edges' field: none drawn
  EXPECT_EQ(s.edge_pixels, 0);
  const RenderStages e = parse_render_stages(
      "stages: load 0.0120 s, mesh 0.0300 s, solve 0.4000 s, gather 0.2000 s, render 0.0900 s "
      "(predicted 0.0800 s, 8x8 samples, 64 drawn, 36 triangles), total 0.7500 s, edges 32x32 on "
      "208 pixels, 4584 triangles drawn\nwrote x.exr\n");
  ASSERT_TRUE(e.parsed);
  EXPECT_EQ(e.edge_supersample, 32);
  EXPECT_EQ(e.edge_pixels, 208);
  EXPECT_DOUBLE_EQ(e.drawn_triangles, 4584.0);
  EXPECT_DOUBLE_EQ(s.drawn_triangles, 36.0);  // without the field: the scene's
  EXPECT_FALSE(parse_render_stages("wrote x.exr\n").parsed);
  EXPECT_FALSE(parse_render_stages("stages: load 0.1 s, mesh\n").parsed);
}

// What render --time-limit prints is what the bench reads: the stages add up to no more than the
// total, the render's prediction is time_budget's model for the samples it planned (the
// emitters' edges included), and the triangles are the Cornell box's.
TEST(ParseRenderStages, ReadsWhatRenderTimeLimitPrints) {
  const auto dir = testing::fresh_output_dir();
  const CommandRun run = run_radlab("render " RADLAB_ASSETS_DIR "/cornell_box.gltf -o " +
                                    (dir / "x.exr").string() + " --size 32x32 --time-limit 0.4");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const RenderStages s = parse_render_stages(run.output);
  ASSERT_TRUE(s.parsed) << run.output;
  const Scene scene = load_scene(RADLAB_ASSETS_DIR "/cornell_box.gltf", nullptr);
  EXPECT_EQ(s.triangles, static_cast<double>(triangle_count(scene)));
  EXPECT_GE(s.supersample, 1);
  EXPECT_GE(s.samples_drawn, 1);
  EXPECT_LE(s.samples_drawn, s.supersample * s.supersample);
  EXPECT_GT(s.solve, 0.0);
  EXPECT_GT(s.render, 0.0);
  EXPECT_LE(s.load + s.mesh + s.solve + s.gather + s.render, s.total + 1e-3);
  EXPECT_GT(s.drawn_triangles, s.triangles);  // the elements' triangles
  // The time limit draws an untextured scene's frame by camera rays, and says so.
  EXPECT_EQ(s.frame_renderer, FrameRenderer::embree) << run.output;
  const RenderCostTerms terms =
      render_cost_terms(s.drawn_triangles, s.supersample, 32, 32, s.edge_supersample, s.edge_pixels,
                        FrameRenderer::embree);
  double predicted = 0.0;
  for (int i = 0; i < kRenderCostTerms; ++i)
    predicted += render_cost_coefficients(FrameRenderer::embree)[i] * terms[i];
  EXPECT_NEAR(s.predicted_render, predicted, 1e-4);
}

TEST(ParseRenderStages, ALineWithoutItsFrameFieldWasDrawnByGl) {
  const char* gl =
      "stages: load 0.0020 s, mesh 0.0030 s, solve 0.0300 s, gather 0.0600 s, render 0.0400 s "
      "(predicted 0.0330 s, 3x3 samples, 9 drawn, 32 triangles), total 0.1500 s, edges 32x32 on "
      "208 pixels, 2082 triangles drawn\n";
  const RenderStages a = parse_render_stages(gl);
  ASSERT_TRUE(a.parsed);
  EXPECT_EQ(a.frame_renderer, FrameRenderer::opengl);
  EXPECT_EQ(a.drawn_triangles, 2082.0);
  const std::string rays =
      std::string(gl).replace(std::string(gl).find(" drawn\n"), 7, " drawn, frame embree\n");
  const RenderStages b = parse_render_stages(rays);
  ASSERT_TRUE(b.parsed);
  EXPECT_EQ(b.frame_renderer, FrameRenderer::embree);
  EXPECT_EQ(b.edge_pixels, 208);
  // The field of a later line does not count for this one.
  const RenderStages c = parse_render_stages(std::string(gl) + "next, frame embree\n");
  EXPECT_EQ(c.frame_renderer, FrameRenderer::opengl);
}

}  // namespace
}  // namespace radlab
