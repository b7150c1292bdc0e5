// The Gouraud view by camera rays (render_gouraud_frame) against what the GL renderer is to
// draw, worked out exactly: a linear colour's interpolation, an edge's coverage at the rooks
// pattern's samples, the recessed and one-sided triangles' rules, the refined rectangles, and
// the per-pixel direct light against Lambert's formula on two triangles (triangle_irradiance,
// not the polygon formula the frame uses). tests/app/frame_renderer_test.cpp compares the two
// renderers' pictures of the Cornell box.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "raytrace/lights/direct_light.h"
#include "raytrace/square_light.h"
#include "raytrace/tracers/gouraud_frame.h"

namespace radlab {
namespace gouraud_frame {  // a room of its own in the unity build
namespace {

constexpr int kSize = 32;

// Straight down the −z axis from z = 6 at the plane z = 0: the image maps onto the plane by
// an affine map (x right, y up the image's rows' other way).
Camera above() {
  Camera camera;
  camera.eye = glm::vec3(0.0f, 0.0f, 6.0f);
  camera.target = glm::vec3(0.0f);
  camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
  camera.yfov = glm::radians(40.0f);
  return camera;
}

// Where image position (x, y) (pixels, (0, 0) the top-left corner) meets the plane z = h.
glm::vec3 plane_point(const PinholeCamera& camera, float x, float y, float h = 0.0f) {
  const glm::vec3 d = camera.direction(x, y);
  return camera.eye() + ((h - camera.eye().z) / d.z) * d;
}

// A quad from (x0, y0) to (x1, y1) at height z, every vertex coloured by `color(p)`.
template <typename Color>
void add_quad(DisplayMesh* mesh, float x0, float y0, float x1, float y1, float z, Color color,
              bool facing_up = true) {
  const auto first = static_cast<unsigned>(mesh->positions.size());
  for (glm::vec2 c : {glm::vec2(x0, y0), glm::vec2(x1, y0), glm::vec2(x1, y1), glm::vec2(x0, y1)}) {
    const glm::vec3 p(c, z);
    mesh->positions.push_back(p);
    mesh->normals.push_back(glm::vec3(0.0f, 0.0f, facing_up ? 1.0f : -1.0f));
    mesh->colors.push_back(color(p));
    mesh->emission.push_back(glm::vec3(0.0f));
  }
  if (facing_up) {
    mesh->triangles.push_back({first, first + 1, first + 2});
    mesh->triangles.push_back({first, first + 2, first + 3});
  } else {
    mesh->triangles.push_back({first, first + 2, first + 1});
    mesh->triangles.push_back({first, first + 3, first + 2});
  }
}

glm::vec3 linear_color(const glm::vec3& p) {
  return glm::vec3(1.0f + 0.3f * p.x, 2.0f - 0.2f * p.y, 0.5f + 0.1f * p.x + 0.1f * p.y);
}

TEST(GouraudFrame, ShowsALinearColourExactlyAtEveryPixelItCovers) {
  DisplayMesh mesh;
  add_quad(&mesh, -10.0f, -10.0f, 10.0f, 10.0f, 0.0f, linear_color);
  const PinholeCamera camera(above(), kSize, kSize);
  for (int ss : {1, 3, 4}) {
    GouraudFrameParams params;
    params.supersample = ss;
    const Image image = render_gouraud_frame(mesh, camera, params);
    // A linear function's mean over the pixel (its samples symmetric about the centre: the
    // grid, or the rooks pattern's 16 columns and rows) is its value at the centre.
    for (int y = 0; y < kSize; ++y) {
      for (int x = 0; x < kSize; ++x) {
        const glm::vec3 expected = linear_color(plane_point(camera, x + 0.5f, y + 0.5f));
        const glm::vec3 got = image.at(x, y);
        for (int c = 0; c < 3; ++c)
          ASSERT_NEAR(got[c], expected[c], 2e-4f * expected[c]) << ss << ": " << x << ", " << y;
      }
    }
  }
}

TEST(GouraudFrame, AnEdgesCoverageIsItsShareOfTheRooksSamples) {
  // A white half-plane from a quarter of the way into column 10 (its right three quarters).
  // 4 × 4 samples are 16 shifted grids of one, 16 distinct columns a pixel: 12 of them fall on
  // it. 3 × 3 is a plain grid: 2 of its 3 columns.
  const PinholeCamera camera(above(), kSize, kSize);
  const float edge = plane_point(camera, 10.25f, 0.0f).x;
  DisplayMesh mesh;
  add_quad(&mesh, edge, -10.0f, 10.0f, 10.0f, 0.0f, [](glm::vec3) { return glm::vec3(1.0f); });
  for (auto [ss, share] : {std::pair{4, 12.0f / 16.0f}, std::pair{3, 2.0f / 3.0f},
                           std::pair{8, 24.0f / 32.0f}, std::pair{1, 1.0f}}) {
    GouraudFrameParams params;
    params.supersample = ss;
    const Image image = render_gouraud_frame(mesh, camera, params);
    for (int y = 0; y < kSize; ++y) {
      ASSERT_NEAR(image.at(9, y).x, 0.0f, 1e-6f) << ss;
      ASSERT_NEAR(image.at(10, y).x, share, 1e-5f) << ss << ", row " << y;
      ASSERT_NEAR(image.at(11, y).x, 1.0f, 1e-5f) << ss;
    }
  }
}

TEST(GouraudFrame, RecessedTrianglesLoseToCoplanarOnesAndOneSidedShowTheirFrontOnly) {
  const auto red = [](glm::vec3) { return glm::vec3(1.0f, 0.0f, 0.0f); };
  const auto green = [](glm::vec3) { return glm::vec3(0.0f, 1.0f, 0.0f); };
  const auto blue = [](glm::vec3) { return glm::vec3(0.0f, 0.0f, 1.0f); };
  DisplayMesh mesh;
  // Recessed first: a red floor under the whole view, and a red plate above the green one's
  // left half (nearer the eye, so it shows there whatever its recess).
  add_quad(&mesh, -10.0f, -10.0f, 10.0f, 10.0f, 0.0f, red);
  add_quad(&mesh, -10.0f, -10.0f, 0.0f, 10.0f, 0.5f, red);
  mesh.recessed_triangles = 4;
  add_quad(&mesh, -10.0f, -10.0f, 10.0f, 10.0f, 0.0f, green);
  // One-sided last: a blue plate over the top half of the image facing up (seen) and, over the
  // bottom half, one facing down (its back seen: culled).
  add_quad(&mesh, -10.0f, 0.0f, 10.0f, 10.0f, 1.0f, blue);
  add_quad(&mesh, -10.0f, -10.0f, 10.0f, 0.0f, 1.0f, blue, false);
  mesh.one_sided_triangles = 4;
  const PinholeCamera camera(above(), kSize, kSize);
  const Image image = render_gouraud_frame(mesh, camera, GouraudFrameParams{});
  EXPECT_EQ(image.at(20, 20), glm::vec3(0.0f, 1.0f, 0.0f));  // bottom right: green over red
  EXPECT_EQ(image.at(5, 20), glm::vec3(1.0f, 0.0f, 0.0f));   // bottom left: the raised plate
  EXPECT_EQ(image.at(20, 5), glm::vec3(0.0f, 0.0f, 1.0f));   // top: the one-sided front
  EXPECT_EQ(image.at(5, 5), glm::vec3(0.0f, 0.0f, 1.0f));
  // Nothing is seen from below the floor: black, as GL's clear.
  Camera under = above();
  under.eye = glm::vec3(0.0f, 0.0f, -3.0f);
  under.target = glm::vec3(0.0f, 0.0f, -10.0f);
  const Image none = render_gouraud_frame(mesh, PinholeCamera(under, 8, 8), GouraudFrameParams{});
  for (const glm::vec3& p : none.pixels) EXPECT_EQ(p, glm::vec3(0.0f));
}

TEST(GouraudFrame, RefinedRectanglesAreDrawnAgainAtTheirSamplesAndOnlyThey) {
  const PinholeCamera camera(above(), kSize, kSize);
  const float edge = plane_point(camera, 10.3f, 0.0f).x;
  DisplayMesh mesh;
  add_quad(&mesh, edge, -10.0f, 10.0f, 10.0f, 0.0f, [](glm::vec3) { return glm::vec3(1.0f); });
  GouraudFrameParams plain;
  plain.supersample = 3;
  const Image frame = render_gouraud_frame(mesh, camera, plain);
  GouraudFrameParams refined = plain;
  refined.refine_rects = {PixelRect{8, 4, 4, 3}};
  refined.refine_supersample = 32;
  const Image again = render_gouraud_frame(mesh, camera, refined);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const bool inside = x >= 8 && x < 12 && y >= 4 && y < 7;
      if (!inside) {
        ASSERT_EQ(again.at(x, y), frame.at(x, y)) << x << ", " << y;
      } else if (x == 10) {
        // 32 × 32: 128 distinct columns, 90 of them right of 0.3.
        EXPECT_NEAR(again.at(x, y).x, 90.0f / 128.0f, 1e-5f);
        EXPECT_NEAR(frame.at(x, y).x, 2.0f / 3.0f, 1e-5f);
      }
    }
  }
}

// The per-pixel direct light: a floor of one quad under a unit square light at z = 1, whose
// four vertices alone could never show the light's falloff.
constexpr float kRho = 0.6f;
const glm::vec3 (&kCorners)[4] = testing::kSquareLightCorners;
const glm::vec3& kDown = testing::kSquareLightNormal;
const glm::vec3& kRadiance = testing::kSquareLightRadiance;

float exact_irradiance(glm::vec3 p, glm::vec3 n) { return testing::square_light_irradiance(p, n); }

DisplayMesh lit_floor(glm::vec3 n) {
  DisplayMesh mesh;
  add_quad(&mesh, -2.0f, -2.0f, 2.0f, 2.0f, 0.0f, [&](glm::vec3 p) {
    return kRho * std::numbers::inv_pi_v<float> * exact_irradiance(p, n) * kRadiance;
  });
  mesh.normals.assign(4, n);
  mesh.light_weight.assign(4, glm::vec3(kRho * std::numbers::inv_pi_v<float>));
  mesh.light_direct = mesh.colors;
  mesh.lights.push_back({{kCorners[0], kCorners[1], kCorners[2], kCorners[3]}, kDown, kRadiance});
  return mesh;
}

TEST(GouraudFrame, EveryPixelShowsLambertsFormulaWhereFourVerticesCannot) {
  const PinholeCamera camera(above(), kSize, kSize);
  const glm::vec3 tilted(std::sin(glm::radians(70.0f)), 0.0f, std::cos(glm::radians(70.0f)));
  for (const glm::vec3 n : {glm::vec3(0.0f, 0.0f, 1.0f), tilted}) {
    for (int ss : {1, 4}) {
      GouraudFrameParams params;
      params.supersample = ss;
      const Image image = render_gouraud_frame(lit_floor(n), camera, params);
      int compared = 0;
      for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
          const glm::vec3 p = plane_point(camera, x + 0.5f, y + 0.5f);
          if (std::abs(p.x) > 1.8f || std::abs(p.y) > 1.8f) continue;
          const glm::vec3 expected =
              kRho * std::numbers::inv_pi_v<float> * exact_irradiance(p, n) * kRadiance;
          for (int c = 0; c < 3; ++c)
            ASSERT_NEAR(image.at(x, y)[c], expected[c], 1e-3f * kRadiance[c]) << x << ", " << y;
          ++compared;
        }
      }
      EXPECT_GT(compared, kSize * kSize / 4);
    }
  }
  // Without the lights the Gouraud part alone: far off under the light.
  DisplayMesh plain = lit_floor(glm::vec3(0.0f, 0.0f, 1.0f));
  plain.lights.clear();
  const Image image = render_gouraud_frame(plain, camera, GouraudFrameParams{});
  const glm::vec3 p = plane_point(camera, kSize / 2 + 0.5f, kSize / 2 + 0.5f);
  EXPECT_GT(
      kRho * std::numbers::inv_pi_v<float> * exact_irradiance(p, glm::vec3(0, 0, 1)) * kRadiance.x,
      2.0f * image.at(kSize / 2, kSize / 2).x);
}

TEST(GouraudFrame, PixelSharesTakeTheVerticesPlaceWhereTheyAreOfThePixelsOwnSurface) {
  const glm::vec3 up(0.0f, 0.0f, 1.0f);
  DisplayMesh mesh = lit_floor(up);
  mesh.light_albedo.assign(4, glm::vec3(kRho * std::numbers::inv_pi_v<float>));
  const PinholeCamera camera(above(), kSize, kSize);
  PixelShares shares;
  shares.width = shares.height = kSize;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      shares.share.push_back(glm::vec3(x < kSize / 2 ? 0.0f : 1.0f));
      const float d = glm::length(plane_point(camera, x + 0.5f, y + 0.5f) - camera.eye());
      shares.distance.push_back(y == 3 ? 0.5f * d : d);  // row 3's are of another surface
    }
  }
  GouraudFrameParams params;
  params.shares = &shares;
  const Image image = render_gouraud_frame(mesh, camera, params);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const glm::vec3 p = plane_point(camera, x + 0.5f, y + 0.5f);
      if (std::abs(p.x) > 1.8f || std::abs(p.y) > 1.8f) continue;
      const bool hidden = x < kSize / 2 && y != 3;
      const float lit =
          kRho * std::numbers::inv_pi_v<float> * exact_irradiance(p, up) * kRadiance.x;
      EXPECT_NEAR(image.at(x, y).x, hidden ? 0.0f : lit, 1e-3f * kRadiance.x) << x << ", " << y;
    }
  }
}

TEST(GouraudFrame, DrawsWhatIsNotTexturedAndTheSamePictureEveryTime) {
  DisplayMesh mesh = lit_floor(glm::vec3(0.0f, 0.0f, 1.0f));
  EXPECT_TRUE(gouraud_frame_draws(mesh));
  const PinholeCamera camera(above(), kSize, kSize);
  GouraudFrameParams params;
  params.supersample = 8;
  const Image a = render_gouraud_frame(mesh, camera, params);
  const Image b = render_gouraud_frame(mesh, camera, params);
  EXPECT_EQ(a.pixels, b.pixels);
  std::vector<Texture> textures(1);
  mesh.textures = &textures;
  mesh.textured_ranges.push_back({0, 2, 0});
  mesh.materials.resize(1);
  EXPECT_FALSE(gouraud_frame_draws(mesh));
  // An empty mesh: a black frame of the camera's size.
  const Image empty = render_gouraud_frame(DisplayMesh{}, camera, params);
  EXPECT_EQ(empty.width, kSize);
  for (const glm::vec3& p : empty.pixels) EXPECT_EQ(p, glm::vec3(0.0f));
}

}  // namespace
}  // namespace gouraud_frame
}  // namespace radlab
