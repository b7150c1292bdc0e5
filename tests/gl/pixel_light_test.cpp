// The renderer's per-pixel direct light (DisplayMesh::lights, gl/pixel_lights.h) against
// Lambert's formula on the CPU (raytrace's triangle_irradiance): a floor of one quad under a
// square light, whose four vertices alone could never show the light's falloff, must show at
// every pixel the exact irradiance × ρ/π, clipped to the horizon of a tilted normal too; and
// supersampling and the refined rectangles must keep it.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include "core/error.h"
#include "gl/headless_renderer.h"
#include "gl/headless_renderer_fixture.h"
#include "gl/pixel_lights.h"
#include "raytrace/lights/direct_light.h"
#include "raytrace/square_light.h"

namespace radlab {
namespace pixel_light {  // a room of its own in the unity build
namespace {

constexpr float kRho = 0.6f;
constexpr float kHalf = 2.0f;  // the floor's half-size
const Bounds kBounds{glm::vec3(-10.0f, -10.0f, -1.0f), glm::vec3(10.0f, 10.0f, 2.0f)};
constexpr int kSize = 40;

// The light (tests/raytrace/square_light.h): a unit square at z = 1 facing down, as the
// renderer's polygon and as the CPU's two triangles.
const glm::vec3 (&kCorners)[4] = testing::kSquareLightCorners;
const glm::vec3& kDown = testing::kSquareLightNormal;
const glm::vec3& kRadiance = testing::kSquareLightRadiance;

float exact_irradiance(glm::vec3 p, glm::vec3 n) { return testing::square_light_irradiance(p, n); }

// The floor z = 0 as one quad, every vertex with shading normal `n` and what a vertex gather
// gives it: the light wholly seen (weight ρ/π), its direct light exact at the vertex.
DisplayMesh lit_floor(glm::vec3 n, bool with_lights) {
  DisplayMesh mesh;
  for (glm::vec2 c : {glm::vec2(-kHalf, -kHalf), glm::vec2(kHalf, -kHalf), glm::vec2(kHalf, kHalf),
                      glm::vec2(-kHalf, kHalf)}) {
    const glm::vec3 p(c, 0.0f);
    const glm::vec3 direct =
        kRho * std::numbers::inv_pi_v<float> * exact_irradiance(p, n) * kRadiance;
    mesh.positions.push_back(p);
    mesh.normals.push_back(n);
    mesh.colors.push_back(direct);
    mesh.emission.push_back(glm::vec3(0.0f));
    mesh.light_weight.push_back(glm::vec3(kRho * std::numbers::inv_pi_v<float>));
    mesh.light_direct.push_back(direct);
  }
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  if (with_lights) {
    mesh.lights.push_back({{kCorners[0], kCorners[1], kCorners[2], kCorners[3]}, kDown, kRadiance});
  } else {
    mesh.light_weight.clear();
    mesh.light_direct.clear();
  }
  return mesh;
}

Camera above() {
  Camera camera;
  camera.eye = glm::vec3(0.0f, 0.0f, 6.0f);
  camera.target = glm::vec3(0.0f);
  camera.yfov = glm::radians(40.0f);
  return camera;
}

// Where pixel (x, y)'s centre ray meets the floor.
glm::vec3 floor_point(const Camera& camera, int x, int y) {
  const glm::mat4 inverse =
      glm::inverse(projection_matrix(camera, 1.0f, kBounds) * view_matrix(camera));
  const float nx = 2.0f * (static_cast<float>(x) + 0.5f) / kSize - 1.0f;
  const float ny = 1.0f - 2.0f * (static_cast<float>(y) + 0.5f) / kSize;
  auto unproject = [&](float z) {
    const glm::vec4 h = inverse * glm::vec4(nx, ny, z, 1.0f);
    return glm::vec3(h) / h.w;
  };
  const glm::vec3 a = unproject(-1.0f), b = unproject(1.0f);
  return a + (a.z / (a.z - b.z)) * (b - a);
}

// The largest deviation from ρ/π × E × L over the pixels well inside the floor, in each
// channel, relative to the brightest expected value; `pixels` says how many were compared.
float largest_deviation(const RenderedFrame& frame, glm::vec3 n, int* pixels) {
  const Camera camera = above();
  glm::vec3 worst(0.0f), brightest(1e-12f);
  *pixels = 0;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const glm::vec3 p = floor_point(camera, x, y);
      if (std::abs(p.x) > kHalf - 0.2f || std::abs(p.y) > kHalf - 0.2f) continue;
      const glm::vec3 expected =
          kRho * std::numbers::inv_pi_v<float> * exact_irradiance(p, n) * kRadiance;
      brightest = glm::max(brightest, expected);
      worst = glm::max(worst, glm::abs(frame.radiance.at(x, y) - expected));
      ++*pixels;
    }
  }
  const glm::vec3 relative = worst / brightest;
  return std::max(relative.x, std::max(relative.y, relative.z));
}

class PixelLightTest : public testing::HeadlessRendererTest {
 protected:
  static RenderedFrame draw(const DisplayMesh& mesh, int supersample = 1,
                            const Refinement& refinement = {}) {
    return renderer_->render(mesh, above(), kBounds, kSize, kSize, ShadingSettings{},
                             DisplaySettings{}, supersample, std::nullopt, refinement);
  }
};

TEST_F(PixelLightTest, EveryPixelShowsLambertsFormulaWhereFourVerticesCannot) {
  const glm::vec3 up(0.0f, 0.0f, 1.0f);
  ASSERT_TRUE(PixelLights::fits(lit_floor(up, true)));
  int pixels = 0;
  const float with = largest_deviation(draw(lit_floor(up, true)), up, &pixels);
  EXPECT_GT(pixels, kSize * kSize / 4);
  EXPECT_LT(with, 2e-3f);
  // The same vertices without the lights: Gouraud between the four corners, nothing like the
  // bright spot under the light.
  const float without = largest_deviation(draw(lit_floor(up, false)), up, &pixels);
  EXPECT_GT(without, 0.5f);
}

TEST_F(PixelLightTest, ALightAcrossThePixelsHorizonIsClippedToIt) {
  // Normals tilted 70° towards +x: the light's −x part lies behind much of the floor's horizon.
  const glm::vec3 tilted(std::sin(glm::radians(70.0f)), 0.0f, std::cos(glm::radians(70.0f)));
  int pixels = 0;
  EXPECT_LT(largest_deviation(draw(lit_floor(tilted, true)), tilted, &pixels), 2e-3f);
  EXPECT_GT(pixels, kSize * kSize / 4);
}

TEST_F(PixelLightTest, SupersampledAndRefinedPixelsKeepTheirCorrection) {
  const glm::vec3 up(0.0f, 0.0f, 1.0f);
  const DisplayMesh mesh = lit_floor(up, true);
  // The correction is worked out at the pixel's centre, the Gouraud part over its samples: a
  // linear function's mean over the pixel is its value at the centre.
  int pixels = 0;
  const RenderedFrame frame = draw(mesh, 4);
  EXPECT_LT(largest_deviation(frame, up, &pixels), 3e-3f);
  // A rectangle drawn again at the frame's own samples gives its pixels back, correction and all.
  Refinement refinement;
  refinement.rects = {PixelRect{10, 12, 8, 6}};
  refinement.supersample = 4;
  const RenderedFrame refined = draw(mesh, 4, refinement);
  for (int y = 12; y < 18; ++y) {
    for (int x = 10; x < 18; ++x) {
      const glm::vec3 a = refined.radiance.at(x, y), b = frame.radiance.at(x, y);
      EXPECT_NEAR(a.x, b.x, 1e-5f * b.x + 1e-7f) << x << ", " << y;
    }
  }
}

// Shares per pixel (scene/pixel_shares.h): the light hidden from the left half of the pixels
// (share 0) and wholly seen from the rest, as if ray-traced at each pixel's centre, while the
// vertices say it is wholly seen everywhere. A share is taken only where its distance is the
// pixel's own surface's: a pixel whose distance is off keeps the vertices' share.
TEST_F(PixelLightTest, PixelSharesTakeTheVerticesPlaceWhereTheyAreOfThePixelsOwnSurface) {
  const glm::vec3 up(0.0f, 0.0f, 1.0f);
  DisplayMesh mesh = lit_floor(up, true);
  mesh.light_albedo.assign(mesh.positions.size(), glm::vec3(kRho * std::numbers::inv_pi_v<float>));
  const Camera camera = above();
  PixelShares shares;
  shares.width = shares.height = kSize;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      shares.share.push_back(glm::vec3(x < kSize / 2 ? 0.0f : 1.0f));
      const float d = glm::length(floor_point(camera, x, y) - camera.eye);
      // Row 3's distances are half their surface's: those pixels keep the vertices' share.
      shares.distance.push_back(y == 3 ? 0.5f * d : d);
    }
  }
  const RenderedFrame frame =
      renderer_->render(mesh, camera, kBounds, kSize, kSize, ShadingSettings{}, DisplaySettings{},
                        1, std::nullopt, Refinement{}, &shares);
  int compared = 0;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const glm::vec3 p = floor_point(camera, x, y);
      if (std::abs(p.x) > kHalf - 0.2f || std::abs(p.y) > kHalf - 0.2f) continue;
      const bool hidden = x < kSize / 2 && y != 3;
      const float expected =
          hidden ? 0.0f
                 : kRho * std::numbers::inv_pi_v<float> * exact_irradiance(p, up) * kRadiance.x;
      EXPECT_NEAR(frame.radiance.at(x, y).x, expected, 2e-3f * kRadiance.x) << x << ", " << y;
      ++compared;
    }
  }
  EXPECT_GT(compared, kSize * kSize / 4);
  // Another view of the same mesh has no shares of its own: the vertices' again, lit throughout.
  const RenderedFrame again =
      renderer_->render_view(camera, kBounds, kSize, kSize, ShadingSettings{}, DisplaySettings{});
  const glm::vec3 p = floor_point(camera, kSize / 4, kSize / 2);
  EXPECT_NEAR(again.radiance.at(kSize / 4, kSize / 2).x,
              kRho * std::numbers::inv_pi_v<float> * exact_irradiance(p, up) * kRadiance.x,
              2e-3f * kRadiance.x);
  // Without the vertices' ρ/π the shares cannot be used: the vertices' share again.
  mesh.light_albedo.clear();
  const RenderedFrame without =
      renderer_->render(mesh, camera, kBounds, kSize, kSize, ShadingSettings{}, DisplaySettings{},
                        1, std::nullopt, Refinement{}, &shares);
  EXPECT_NEAR(without.radiance.at(kSize / 4, kSize / 2).x,
              again.radiance.at(kSize / 4, kSize / 2).x, 1e-5f);
}

}  // namespace
}  // namespace pixel_light
}  // namespace radlab
