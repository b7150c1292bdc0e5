#include "raytrace/tracers/path_tracer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/image_io.h"
#include "raytrace/trace_scene.h"
#include "raytrace/tracers/progressive_trace.h"
#include "raytrace/tracers/tile_renderer.h"
#include "raytrace/tracers/whitted_tracer.h"
#include "scene/camera.h"
#include "scene/gltf/gltf_loader.h"

namespace radlab {
namespace {

TraceParams path_params() {
  TraceParams p;
  p.max_depth = 1 << 16;  // unbiased: Russian roulette ends the paths
  return p;
}

Scene load_asset(const std::string& name) {
  std::vector<std::string> warnings;
  return load_gltf(std::string(RADLAB_ASSETS_DIR) + "/" + name, &warnings);
}

// The furnace: a closed box, ρ = 0.5, emitting radiance 1 everywhere: L = E/(1 − ρ) = 2.
TEST(PathTracer, FurnaceConvergesToEmissionOverOneMinusRho) {
  const Scene scene = load_asset("furnace.gltf");
  const TraceScene trace(scene);
  const PathTracer tracer(trace, path_params());
  const Image image = render_image(tracer, default_camera(scene), 16, 16, 64, 1);
  double sum = 0.0;
  for (const glm::vec3& p : image.pixels) {
    sum += p.x;
    EXPECT_NEAR(p.x, 2.0f, 0.4f);  // one pixel at 64 spp
    EXPECT_EQ(p.x, p.y);           // grey in, grey out
  }
  EXPECT_NEAR(sum / image.pixels.size(), 2.0, 0.02);
}

// Against Mitsuba 3 (tests/data/cornell-box-ref-128.exr, 262144 spp, see SAMPLES.md), within
// our own noise: the whole image's mean per channel, and the means of 16 × 16 blocks.
TEST(PathTracer, CornellBoxAgreesWithTheMitsubaReference) {
  const Image reference =
      read_linear_image(std::string(RADLAB_TEST_DATA_DIR) + "/cornell-box-ref-128.exr");
  ASSERT_EQ(reference.width, 128);
  const Scene scene = load_asset("cornell_box.gltf");
  const TraceScene trace(scene);
  const PathTracer tracer(trace, path_params());
  const Image image = render_image(tracer, default_camera(scene), 128, 128, 32, 7);
  // Clamped to [0, 1] as the headline metric does, so the light's edge pixels (radiance 18
  // against walls below 1) do not drown the comparison.
  auto clamp1 = [](float v) { return std::min(v, 1.0f); };
  glm::dvec3 ours(0.0), theirs(0.0);
  double worst_block = 0.0;
  for (int by = 0; by < 8; ++by) {
    for (int bx = 0; bx < 8; ++bx) {
      double a = 0.0, b = 0.0;
      for (int y = by * 16; y < by * 16 + 16; ++y) {
        for (int x = bx * 16; x < bx * 16 + 16; ++x) {
          for (int c = 0; c < 3; ++c) {
            ours[c] += clamp1(image.at(x, y)[c]);
            theirs[c] += clamp1(reference.at(x, y)[c]);
            a += clamp1(image.at(x, y)[c]);
            b += clamp1(reference.at(x, y)[c]);
          }
        }
      }
      if (b > 0.05 * 16 * 16 * 3) worst_block = std::max(worst_block, std::fabs(a / b - 1.0));
    }
  }
  std::printf("mean ratio %.4f %.4f %.4f, worst 16x16 block %.4f\n", ours.x / theirs.x,
              ours.y / theirs.y, ours.z / theirs.z, worst_block);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(ours[c] / theirs[c], 1.0, 0.02) << "channel " << c;
  // At 1024 spp the worst block is within 0.7 % (no bias); at 32 spp noise alone reaches ~5 %.
  EXPECT_LT(worst_block, 0.09);
}

TEST(PathTracer, ImagesDoNotDependOnThreadScheduling) {
  const Scene scene = load_asset("cornell_box.gltf");
  const TraceScene trace(scene);
  const PathTracer tracer(trace, path_params());
  const Image a = render_image(tracer, default_camera(scene), 24, 24, 2, 3);
  const Image b = render_image(tracer, default_camera(scene), 24, 24, 2, 3);
  EXPECT_EQ(a.pixels, b.pixels);
  const Image c = render_image(tracer, default_camera(scene), 24, 24, 2, 4);
  EXPECT_NE(a.pixels, c.pixels);  // the seed matters
}

TEST(ProgressiveTrace, AddsOneSampleAPassAndRestarts) {
  const Scene scene = load_asset("cornell_box.gltf");
  const TraceScene trace(scene);
  TraceParams params;
  params.diffuse = DiffuseMode::direct;
  const WhittedTracer tracer(trace, params);
  ProgressiveTrace progressive(tracer);
  progressive.restart(default_camera(scene), 16, 16);
  EXPECT_EQ(progressive.samples(), 0);
  EXPECT_EQ(progressive.refine(0.0), 1);
  EXPECT_EQ(progressive.samples(), 1);
  // One pass equals a 1-spp render with the same seed.
  EXPECT_EQ(progressive.image().pixels,
            render_image(tracer, default_camera(scene), 16, 16, 1, 0).pixels);
  progressive.refine(0.0);
  progressive.refine(0.0);
  EXPECT_EQ(progressive.samples(), 3);
  EXPECT_EQ(progressive.image().pixels,
            render_image(tracer, default_camera(scene), 16, 16, 3, 0).pixels);
  progressive.restart(default_camera(scene), 8, 8);
  EXPECT_EQ(progressive.samples(), 0);
  EXPECT_EQ(progressive.image().width, 8);
}

}  // namespace
}  // namespace radlab
