// The renderer on OSMesa, checked against exact expectations: emitted radiance reaches the
// linear target unchanged, the display pass is the CPU display transform, the headlight is
// |n·v|, depth testing works, and images are the right way up.

#include <chrono>
#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "core/display_transform.h"
#include "core/error.h"
#include "gl/headless_renderer.h"
#include "gl/headless_renderer_fixture.h"

namespace radlab {
namespace {

// A square of half-size `s` in the plane z = `z`, facing +z.
void add_square(DisplayMesh* mesh, float s, float z, glm::vec3 color, glm::vec3 emission,
                glm::vec2 center = glm::vec2(0.0f)) {
  const auto base = static_cast<unsigned>(mesh->positions.size());
  for (glm::vec2 c : {glm::vec2(-s, -s), glm::vec2(s, -s), glm::vec2(s, s), glm::vec2(-s, s)}) {
    mesh->positions.emplace_back(center.x + c.x, center.y + c.y, z);
    mesh->normals.emplace_back(0.0f, 0.0f, 1.0f);
    mesh->colors.push_back(color);
    mesh->emission.push_back(emission);
  }
  mesh->triangles.emplace_back(base, base + 1, base + 2);
  mesh->triangles.emplace_back(base, base + 2, base + 3);
}

Camera looking_down_minus_z(float distance) {
  Camera camera;
  camera.eye = glm::vec3(0.0f, 0.0f, distance);
  camera.target = glm::vec3(0.0f);
  camera.yfov = glm::radians(40.0f);
  return camera;
}

const Bounds kBounds{glm::vec3(-10.0f, -10.0f, -1.0f), glm::vec3(10.0f, 10.0f, 1.0f)};

class HeadlessRenderTest : public testing::HeadlessRendererTest {};

TEST_F(HeadlessRenderTest, ContextIsOpenGl45Core) {
  EXPECT_NE(renderer_->context_description().find("4.5"), std::string::npos)
      << renderer_->context_description();
}

// `radlab render` makes its renderer on another thread, its shaders compiled there, while it
// loads and solves: on this thread it must draw exactly what one made here draws, supersampled
// (the shifted grids' 16 passes, a deadline's timed passes) and refined alike.
TEST_F(HeadlessRenderTest, OneMadeOnAnotherThreadDrawsTheSame) {
  DisplayMesh mesh;
  add_square(&mesh, 10.0f, -1.0f, glm::vec3(0.3f, 0.6f, 0.1f), glm::vec3(0.0f));
  add_square(&mesh, 0.7f, 0.0f, glm::vec3(0.0f), glm::vec3(18.0f, 17.0f, 16.0f),
             glm::vec2(0.3f, 0.2f));
  const Camera camera = looking_down_minus_z(5.0f);
  const auto far_future = std::chrono::steady_clock::now() + std::chrono::hours(1);
  Refinement refinement;
  refinement.rects = {PixelRect{4, 4, 12, 12}};
  refinement.supersample = 16;
  auto draw = [&](HeadlessRenderer& renderer) {
    return renderer.render(mesh, camera, kBounds, 24, 24, ShadingSettings{}, DisplaySettings{}, 4,
                           far_future, refinement);
  };
  const RenderedFrame here = draw(*renderer_);
  HeadlessRendererPreload preload;
  const std::unique_ptr<HeadlessRenderer> made = preload.take();
  ASSERT_NE(made, nullptr);
  const RenderedFrame there = draw(*made);
  EXPECT_EQ(there.samples, 16);
  ASSERT_EQ(there.radiance.pixels.size(), here.radiance.pixels.size());
  int lit = 0;
  for (std::size_t i = 0; i < here.radiance.pixels.size(); ++i) {
    ASSERT_EQ(there.radiance.pixels[i], here.radiance.pixels[i]) << "pixel " << i;
    lit += here.radiance.pixels[i].x > 1.0f;
  }
  EXPECT_GT(lit, 4);  // the light shows, and its edge is in the refined rectangle
  EXPECT_EQ(there.display.rgb, here.display.rgb);
}

TEST_F(HeadlessRenderTest, EmissionReachesTheLinearTargetExactly) {
  DisplayMesh mesh;
  const glm::vec3 emission(0.25f, 0.5f, 18.387f);
  add_square(&mesh, 10.0f, 0.0f, glm::vec3(0.0f), emission);
  const RenderedFrame frame = renderer_->render(mesh, looking_down_minus_z(5.0f), kBounds, 32, 24,
                                                ShadingSettings{}, DisplaySettings{});
  ASSERT_EQ(frame.radiance.width, 32);
  ASSERT_EQ(frame.radiance.height, 24);
  for (const glm::vec3& p : frame.radiance.pixels) ASSERT_EQ(p, emission);
}

TEST_F(HeadlessRenderTest, DisplayPassIsTheCpuDisplayTransform) {
  for (ToneMap tone_map : {ToneMap::clamp, ToneMap::reinhard}) {
    for (float exposure : {-2.0f, 0.0f, 1.5f}) {
      for (float value : {0.0f, 0.001f, 0.0031308f, 0.01f, 0.05f, 0.18f, 0.5f, 0.9f, 1.0f, 3.0f}) {
        DisplayMesh mesh;
        add_square(&mesh, 10.0f, 0.0f, glm::vec3(0.0f), glm::vec3(value, value * 0.5f, 1.0f));
        const DisplaySettings display{exposure, tone_map};
        const RenderedFrame frame = renderer_->render(mesh, looking_down_minus_z(5.0f), kBounds, 4,
                                                      4, ShadingSettings{}, display);
        const glm::vec3 expected = display_color(glm::vec3(value, value * 0.5f, 1.0f), display);
        for (int c = 0; c < 3; ++c) {
          // GPU pow() may differ from the CPU's in the last bits: one level of 255 at most.
          EXPECT_NEAR(frame.display.at(1, 2)[c], quantize_unorm8(expected[c]), 1)
              << "value " << value << " exposure " << exposure << " channel " << c;
        }
      }
    }
  }
}

TEST_F(HeadlessRenderTest, HeadlightShadesByCosineToTheEye) {
  // All four corners of the square see the eye at the same angle, so Gouraud interpolation
  // gives one exact value: ρ · d / sqrt(2 s² + d²).
  const float s = 10.0f, d = 5.0f;
  DisplayMesh mesh;
  add_square(&mesh, s, 0.0f, glm::vec3(0.5f), glm::vec3(0.0f));
  const RenderedFrame frame = renderer_->render(mesh, looking_down_minus_z(d), kBounds, 16, 16,
                                                ShadingSettings{true}, DisplaySettings{});
  const float expected = 0.5f * d / std::sqrt(2.0f * s * s + d * d);
  EXPECT_NEAR(frame.radiance.at(8, 8).x, expected, 1e-5f);
  EXPECT_NEAR(frame.radiance.at(0, 15).y, expected, 1e-5f);
}

TEST_F(HeadlessRenderTest, NearerSurfacesHideFartherOnesWhateverTheDrawOrder) {
  for (bool near_first : {true, false}) {
    DisplayMesh mesh;
    const glm::vec3 red(1, 0, 0), green(0, 1, 0);
    if (near_first) add_square(&mesh, 1.0f, 0.5f, glm::vec3(0.0f), red);
    add_square(&mesh, 10.0f, -0.5f, glm::vec3(0.0f), green);
    if (!near_first) add_square(&mesh, 1.0f, 0.5f, glm::vec3(0.0f), red);
    const RenderedFrame frame = renderer_->render(mesh, looking_down_minus_z(5.0f), kBounds, 32, 32,
                                                  ShadingSettings{}, DisplaySettings{});
    EXPECT_EQ(frame.radiance.at(16, 16), red) << near_first;
    EXPECT_EQ(frame.radiance.at(1, 1), green) << near_first;
  }
}

TEST_F(HeadlessRenderTest, ImagesAreTheRightWayUp) {
  // An emitter above and to the right of the view axis lands in the top-right of the image.
  DisplayMesh mesh;
  add_square(&mesh, 0.5f, 0.0f, glm::vec3(0.0f), glm::vec3(1.0f), glm::vec2(1.0f, 1.0f));
  const RenderedFrame frame = renderer_->render(mesh, looking_down_minus_z(5.0f), kBounds, 32, 32,
                                                ShadingSettings{}, DisplaySettings{});
  EXPECT_EQ(frame.radiance.at(24, 8), glm::vec3(1.0f));  // top right
  EXPECT_EQ(frame.radiance.at(8, 24), glm::vec3(0.0f));  // bottom left: background
  EXPECT_EQ(frame.display.at(24, 8)[0], 255);
  EXPECT_EQ(frame.display.at(8, 8)[0], 0);
}

TEST_F(HeadlessRenderTest, AnEmptyMeshRendersBlack) {
  const RenderedFrame frame = renderer_->render(DisplayMesh{}, looking_down_minus_z(5.0f), kBounds,
                                                8, 8, ShadingSettings{}, DisplaySettings{});
  for (const glm::vec3& p : frame.radiance.pixels) EXPECT_EQ(p, glm::vec3(0.0f));
}

// Supersampling's coverage of an edge 30 % into a pixel: a plain 16 × 16 grid can only say
// 5/16 (0.3125); the shifted grids' 64 distinct columns and rows say 19/64 (0.297), which is
// what keeps the Cornell light's edge pixels honest.
TEST_F(HeadlessRenderTest, SupersamplingResolvesAnEdgeToASixtyFourthOfAPixel) {
  // From distance 5 with a 40° field of view, x = 0.075 · 5 · tan 20° lands at 4.3 pixels of 8.
  const float edge = 0.075f * 5.0f * std::tan(glm::radians(20.0f));
  for (bool vertical : {true, false}) {
    DisplayMesh mesh;
    const glm::vec2 center =
        vertical ? glm::vec2(edge - 10.0f, 0.0f) : glm::vec2(0.0f, edge - 10.0f);
    add_square(&mesh, 10.0f, 0.0f, glm::vec3(0.0f), glm::vec3(1.0f), center);
    const RenderedFrame frame = renderer_->render(mesh, looking_down_minus_z(5.0f), kBounds, 8, 8,
                                                  ShadingSettings{}, DisplaySettings{}, 16);
    // The square covers x < 4.3 (or, rows counted from the top, y > 3.7).
    const float covered = vertical ? frame.radiance.at(4, 6).x : frame.radiance.at(6, 3).x;
    EXPECT_NEAR(covered, 0.3f, 0.006f) << (vertical ? "vertical edge" : "horizontal edge");
    EXPECT_FLOAT_EQ(vertical ? frame.radiance.at(3, 6).x : frame.radiance.at(6, 4).x, 1.0f);
    EXPECT_FLOAT_EQ(vertical ? frame.radiance.at(5, 6).x : frame.radiance.at(6, 2).x, 0.0f);
  }
}

TEST_F(HeadlessRenderTest, ADeadlineCutsThePassesAndKeepsTheirMean) {
  // The edge of SupersamplingResolves…, 16 × 16 samples: 16 passes of a 4 × 4 grid. With the
  // deadline already past, the first pass alone (one pass at least), near the cell's centre:
  // of its 4 columns at 0.13, 0.38, 0.63, 0.88 of the pixel, one lies left of the edge at 0.3.
  // Covered pixels stay exactly 1: the passes drawn are averaged, not summed into 16ths.
  const float edge = 0.075f * 5.0f * std::tan(glm::radians(20.0f));
  DisplayMesh mesh;
  add_square(&mesh, 10.0f, 0.0f, glm::vec3(0.0f), glm::vec3(1.0f), glm::vec2(edge - 10.0f, 0.0f));
  const auto now = std::chrono::steady_clock::now();
  const RenderedFrame cut = renderer_->render(mesh, looking_down_minus_z(5.0f), kBounds, 8, 8,
                                              ShadingSettings{}, DisplaySettings{}, 16, now);
  EXPECT_EQ(cut.samples, 16);
  EXPECT_FLOAT_EQ(cut.radiance.at(4, 6).x, 0.25f);
  EXPECT_FLOAT_EQ(cut.radiance.at(3, 6).x, 1.0f);
  EXPECT_FLOAT_EQ(cut.radiance.at(5, 6).x, 0.0f);
  // A deadline far off draws all 16 passes, as none does.
  const RenderedFrame whole =
      renderer_->render(mesh, looking_down_minus_z(5.0f), kBounds, 8, 8, ShadingSettings{},
                        DisplaySettings{}, 16, now + std::chrono::hours(1));
  EXPECT_EQ(whole.samples, 256);
  EXPECT_NEAR(whole.radiance.at(4, 6).x, 0.3f, 0.006f);
  EXPECT_FLOAT_EQ(whole.radiance.at(3, 6).x, 1.0f);
}

// Under a deadline the passes' shaders are compiled first by drawing one pixel of each
// (Renderer::compile_passes); nothing of that may stay: the frame is the one no deadline draws,
// bottom-left pixel (the one drawn) included, and the same twice over.
TEST_F(HeadlessRenderTest, ADeadlineFarOffDrawsWhatNoDeadlineDraws) {
  const float edge = 0.075f * 5.0f * std::tan(glm::radians(20.0f));
  DisplayMesh mesh;
  add_square(&mesh, 10.0f, 0.0f, glm::vec3(0.0f), glm::vec3(1.0f, 0.5f, 0.25f),
             glm::vec2(edge - 10.0f, 0.0f));
  add_square(&mesh, 10.0f, -1.0f, glm::vec3(0.0f), glm::vec3(0.2f, 0.4f, 0.8f));
  const auto later = std::chrono::steady_clock::now() + std::chrono::hours(1);
  const RenderedFrame plain = renderer_->render(mesh, looking_down_minus_z(5.0f), kBounds, 8, 8,
                                                ShadingSettings{}, DisplaySettings{}, 8);
  for (int round = 0; round < 2; ++round) {
    const RenderedFrame timed = renderer_->render(mesh, looking_down_minus_z(5.0f), kBounds, 8, 8,
                                                  ShadingSettings{}, DisplaySettings{}, 8, later);
    EXPECT_EQ(timed.samples, 64);
    ASSERT_EQ(timed.radiance.pixels.size(), plain.radiance.pixels.size());
    for (std::size_t i = 0; i < plain.radiance.pixels.size(); ++i)
      EXPECT_EQ(timed.radiance.pixels[i], plain.radiance.pixels[i]) << "pixel " << i;
    EXPECT_EQ(timed.display.rgb, plain.display.rgb);
  }
}

// Renderer::refine draws a window of the frame through a narrowed projection; at the frame's own
// samples that must give the window's pixels back (the same samples at the same places), and
// leave every pixel outside it as it was.
TEST_F(HeadlessRenderTest, ARefinedWindowAtTheFramesOwnSamplesIsTheFrame) {
  DisplayMesh mesh;
  add_square(&mesh, 0.6f, 0.0f, glm::vec3(0.2f, 0.4f, 0.1f), glm::vec3(0.0f));
  add_square(&mesh, 0.3f, 0.5f, glm::vec3(0.0f), glm::vec3(3.0f, 1.0f, 0.5f),
             glm::vec2(0.2f, -0.1f));
  add_square(&mesh, 0.25f, 0.25f, glm::vec3(0.9f, 0.1f, 0.3f), glm::vec3(0.0f),
             glm::vec2(-0.4f, 0.35f));
  const Camera camera = looking_down_minus_z(3.0f);
  const RenderedFrame frame =
      renderer_->render(mesh, camera, kBounds, 40, 30, ShadingSettings{}, DisplaySettings{}, 8);
  Refinement refinement;
  refinement.rects = {PixelRect{7, 4, 13, 9}, PixelRect{22, 15, 11, 12}};
  refinement.supersample = 8;
  const RenderedFrame refined = renderer_->render(mesh, camera, kBounds, 40, 30, ShadingSettings{},
                                                  DisplaySettings{}, 8, std::nullopt, refinement);
  int inside = 0;
  for (int y = 0; y < 30; ++y) {
    for (int x = 0; x < 40; ++x) {
      const glm::vec3 a = frame.radiance.at(x, y), b = refined.radiance.at(x, y);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(b[c], a[c], 1e-5f) << x << "," << y;
    }
  }
  for (const PixelRect& r : refinement.rects) inside += static_cast<int>(r.area());
  EXPECT_EQ(inside, 13 * 9 + 11 * 12);
  // The display target follows the radiance it shows.
  EXPECT_EQ(refined.display.rgb, to_display(refined.radiance, DisplaySettings{}).rgb);
}

// An edge 77/128 of the way into a pixel: 16 × 16 samples (64 columns) can only say 38/64,
// 0.0078 off; the emitters' refinement at 32 × 32 (128 columns) says 77/128. Only the window
// changes: the pixels beside it keep the frame's one sample a pixel.
TEST_F(HeadlessRenderTest, ARefinedWindowResolvesAnEdgeToAHundredAndTwentyEighthOfAPixel) {
  const float pixel = 2.0f * 5.0f * std::tan(glm::radians(20.0f)) / 8.0f;  // at z = 0
  const float covered = 77.0f / 128.0f;
  DisplayMesh mesh;  // covers x < 4 + covered pixels (x = 0 is 4 pixels in)
  add_square(&mesh, 10.0f, 0.0f, glm::vec3(0.0f), glm::vec3(1.0f),
             glm::vec2(covered * pixel - 10.0f, 0.0f));
  const Camera camera = looking_down_minus_z(5.0f);
  const RenderedFrame sixteen =
      renderer_->render(mesh, camera, kBounds, 8, 8, ShadingSettings{}, DisplaySettings{}, 16);
  EXPECT_GT(std::abs(sixteen.radiance.at(4, 6).x - covered), 0.007f);
  Refinement refinement;
  refinement.rects = {PixelRect{3, 5, 3, 2}};
  refinement.supersample = 32;
  const RenderedFrame refined = renderer_->render(mesh, camera, kBounds, 8, 8, ShadingSettings{},
                                                  DisplaySettings{}, 1, std::nullopt, refinement);
  EXPECT_NEAR(refined.radiance.at(4, 6).x, covered, 0.001f);
  EXPECT_NEAR(refined.radiance.at(4, 5).x, covered, 0.001f);
  EXPECT_FLOAT_EQ(refined.radiance.at(3, 6).x, 1.0f);
  EXPECT_FLOAT_EQ(refined.radiance.at(5, 6).x, 0.0f);
  // Outside the window, the frame's single sample at the pixel's centre: covered (0.5 < 0.6).
  EXPECT_FLOAT_EQ(refined.radiance.at(4, 4).x, 1.0f);
}

}  // namespace
}  // namespace radlab
