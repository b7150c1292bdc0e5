// The area lights' visible share per pixel (raytrace/pixel_light_shares.h) under a straight
// shadow edge, against the share in closed form: the light's visible part is a rectangle, and
// Lambert's formula gives its irradiance exactly.
#include "raytrace/pixel_light_shares.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "raytrace/lights/direct_light.h"
#include "raytrace/trace_test_scenes.h"

namespace radlab {
namespace pixel_shares {  // a room of its own in the unity build
namespace {

using testing::add_material;
using testing::add_quad;
using testing::looking;

constexpr float kLightHeight = 2.0f, kBoardHeight = 1.0f, kHalfLight = 0.5f;

// A floor z = 0 under a unit square light at z = 2 facing down, and a board at z = 1 over
// x < 0 (wide enough that every ray from the floor to the light with x < 0 there meets it).
Scene half_shadowed_floor() {
  Scene scene;
  const int grey = add_material(&scene, glm::vec3(0.5f));
  const int lamp = add_material(&scene, glm::vec3(0.0f), glm::vec3(10.0f));
  add_quad(&scene, "floor", grey, {-3, -3, 0}, {3, -3, 0}, {3, 3, 0}, {-3, 3, 0});
  const float h = kHalfLight, z = kLightHeight;
  add_quad(&scene, "light", lamp, {-h, -h, z}, {-h, h, z}, {h, h, z}, {h, -h, z});
  add_quad(&scene, "board", grey, {-4, -4, kBoardHeight}, {-4, 4, kBoardHeight},
           {0, 4, kBoardHeight}, {0, -4, kBoardHeight});
  return scene;
}

// Lambert's formula for the part x ≥ x0 of the light, seen from floor point p.
float visible_irradiance(glm::vec3 p, float x0) {
  x0 = std::clamp(x0, -kHalfLight, kHalfLight);
  if (x0 >= kHalfLight) return 0.0f;
  const float h = kHalfLight, z = kLightHeight;
  const glm::vec3 c[4] = {{x0, -h, z}, {x0, h, z}, {h, h, z}, {h, -h, z}};
  float e = 0.0f;
  for (int t = 0; t < 2; ++t) {
    EmitterTriangle tri;
    tri.a = c[0], tri.b = c[1 + t], tri.c = c[2 + t];
    tri.normal = glm::vec3(0.0f, 0.0f, -1.0f);
    tri.radiance = glm::vec3(1.0f);
    e += triangle_irradiance(tri, p, glm::vec3(0.0f, 0.0f, 1.0f)).x;
  }
  return e;
}

TEST(PixelLightShares, AStraightShadowEdgeGivesEachPixelItsShareInClosedForm) {
  const Scene scene = half_shadowed_floor();
  const TraceScene traced(scene);
  // Under the board, looking straight down at the floor.
  const Camera camera =
      looking({0.0f, 0.0f, 0.8f}, {0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, glm::radians(110.0f));
  constexpr int kSize = 32;
  const PinholeCamera pinhole(camera, kSize, kSize);
  PixelShareParams params;
  params.light_samples = 1024;
  const PixelShares shares = pixel_light_shares(traced, pinhole, params);
  ASSERT_EQ(shares.width, kSize);
  ASSERT_EQ(shares.height, kSize);
  int lit = 0, hidden = 0, penumbra = 0;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const glm::vec3 d = pinhole.direction(x + 0.5f, y + 0.5f);
      const float t = -camera.eye.z / d.z;
      const glm::vec3 p = camera.eye + t * d;
      const std::size_t k = static_cast<std::size_t>(y) * kSize + x;
      EXPECT_NEAR(shares.distance[k], t, 1e-4f * t) << x << ", " << y;
      // A ray from p to light point q crosses z = 1 at x = (p.x + q.x) / 2: hidden for
      // q.x < −p.x.
      const float expected = visible_irradiance(p, -p.x) / visible_irradiance(p, -kHalfLight);
      const float share = shares.share[k].x;
      if (expected == 1.0f) {
        EXPECT_EQ(share, 1.0f) << x << ", " << y;  // wholly seen: exact
        ++lit;
      } else if (expected == 0.0f) {
        EXPECT_EQ(share, 0.0f) << x << ", " << y;  // wholly hidden: exact
        ++hidden;
      } else {
        EXPECT_NEAR(share, expected, 0.01f) << x << ", " << y << " at x = " << p.x;
        ++penumbra;
      }
      EXPECT_EQ(shares.share[k].x, shares.share[k].y);  // a white light
    }
  }
  EXPECT_GT(lit, 50);
  EXPECT_GT(hidden, 50);
  EXPECT_GT(penumbra, 50);
}

// A small light's sharp shadow edge crossing a column of pixels 30 % of the way into it: those
// pixels take about their lit part, 70 %, from the points spread over them, where their centres
// alone (lit) would give them all of it; the columns on either side stay exactly lit or dark.
TEST(PixelLightShares, APixelAShadowsEdgeCrossesTakesItsPartOfEachSide) {
  Scene scene;
  const int grey = add_material(&scene, glm::vec3(0.5f));
  const int lamp = add_material(&scene, glm::vec3(0.0f), glm::vec3(10.0f));
  add_quad(&scene, "floor", grey, {-3, -3, 0}, {3, -3, 0}, {3, 3, 0}, {-3, 3, 0});
  const float h = 0.01f, z = kLightHeight;  // a penumbra 2 cm wide on the floor, about x = 0
  add_quad(&scene, "light", lamp, {-h, -h, z}, {-h, h, z}, {h, h, z}, {h, -h, z});
  add_quad(&scene, "board", grey, {-4, -4, kBoardHeight}, {-4, 4, kBoardHeight},
           {0, 4, kBoardHeight}, {0, -4, kBoardHeight});
  const TraceScene traced(scene);
  // Straight down over 0.8 m of floor in 8 columns of 10 cm: column 4 spans x in [-0.03, 0.07].
  const Camera camera = looking({-0.03f, 0.0f, 0.8f}, {-0.03f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f},
                                2.0f * std::atan(0.5f));
  constexpr int kSize = 8;
  const PinholeCamera pinhole(camera, kSize, kSize);
  PixelShareParams params;
  params.light_samples = 256;
  const PixelShares shares = pixel_light_shares(traced, pinhole, params);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const float share = shares.share[static_cast<std::size_t>(y) * kSize + x].x;
      if (x < 4) EXPECT_EQ(share, 0.0f) << x << ", " << y;
      if (x == 4) EXPECT_NEAR(share, 0.7f, 0.12f) << y;
      if (x > 4) EXPECT_EQ(share, 1.0f) << x << ", " << y;
    }
  }
}

TEST(PixelLightShares, PixelsWithoutALightFacingThemHaveNone) {
  // The same floor seen from below it: its back faces, which no light faces; and pixels that
  // see nothing at all.
  const Scene scene = half_shadowed_floor();
  const TraceScene traced(scene);
  const Camera camera =
      looking({0.0f, 0.0f, -1.0f}, {0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, glm::radians(150.0f));
  const PinholeCamera pinhole(camera, 16, 16);
  const PixelShares shares = pixel_light_shares(traced, pinhole, {});
  int misses = 0;
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) {
      const std::size_t k = static_cast<std::size_t>(y) * 16 + x;
      EXPECT_LT(shares.distance[k], 0.0f);
      EXPECT_EQ(shares.share[k], glm::vec3(1.0f));
      const glm::vec3 d = pinhole.direction(x + 0.5f, y + 0.5f);
      const glm::vec3 p = camera.eye + (-camera.eye.z / d.z) * d;
      if (std::max(std::abs(p.x), std::abs(p.y)) > 3.0f) ++misses;
    }
  }
  EXPECT_GT(misses, 0);
  EXPECT_LT(misses, 128);
}

}  // namespace
}  // namespace pixel_shares
}  // namespace radlab
