// The tracers sample a textured surface's texture at each hit.

#include <gtest/gtest.h>

#include "raytrace/trace_scene.h"
#include "raytrace/tracers/path_tracer.h"
#include "raytrace/tracers/tile_renderer.h"
#include "raytrace/tracers/whitted_tracer.h"
#include "scene/camera.h"

namespace radlab {
namespace {

// A 2 × 2 texture of these codes (grey), nearest.
Texture grey_2x2(std::array<int, 4> codes) {
  Texture t;
  t.width = t.height = 2;
  for (int c : codes) t.srgb.insert(t.srgb.end(), 3, static_cast<std::uint8_t>(c));
  t.nearest = true;
  return t;
}

// The unit square in z = 0 facing +z, UV = (x, 1 − y), under an emitting square at z = 1.
Scene square_under_light(glm::vec3 factor, const Texture* texture) {
  Scene scene;
  Material floor;
  floor.name = "floor";
  floor.metallic = 0.0f;
  floor.base_color = floor.reflectance = factor;
  if (texture) {
    scene.textures.push_back(*texture);
    floor.base_color_texture.texture = 0;
  }
  Material light;
  light.name = "light";
  light.metallic = 0.0f;
  light.emission = glm::vec3(1.0f);
  scene.materials = {floor, light};
  auto quad = [&](const std::string& name, int material, std::array<glm::vec3, 4> p, float nz) {
    Surface s;
    s.name = name;
    s.material = material;
    s.positions = {p[0], p[1], p[2], p[3]};
    s.normals.assign(4, glm::vec3(0, 0, nz));
    s.triangles = {{0, 1, 2}, {0, 2, 3}};
    s.texcoords[0] = {
        {p[0].x, 1 - p[0].y}, {p[1].x, 1 - p[1].y}, {p[2].x, 1 - p[2].y}, {p[3].x, 1 - p[3].y}};
    scene.surfaces.push_back(s);
  };
  quad("floor", 0, {glm::vec3(0, 0, 0), {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, 1.0f);
  quad("light", 1, {glm::vec3(0, 0, 1), {0, 1, 1}, {1, 1, 1}, {1, 0, 1}}, -1.0f);
  return scene;
}

TEST(TextureTrace, AHitReadsTheTexelUnderIt) {
  const Scene scene = square_under_light(glm::vec3(1.0f), nullptr);
  Scene textured = scene;
  textured.textures.push_back(grey_2x2({0, 64, 128, 255}));
  textured.materials[0].base_color_texture.texture = 0;
  const TraceScene trace(textured);
  // UV (x, 1 − y): the top row of the image (codes 0, 64) lies along y = 1.
  const std::pair<glm::vec2, int> probes[] = {
      {{0.25f, 0.75f}, 0}, {{0.75f, 0.75f}, 64}, {{0.25f, 0.25f}, 128}, {{0.75f, 0.25f}, 255}};
  for (const auto& [xy, code] : probes) {
    TraceHit hit;
    ASSERT_TRUE(trace.intersect(glm::vec3(xy, 0.5f), glm::vec3(0, 0, -1), 1.0f, &hit));
    EXPECT_EQ(hit.surface, 0);
    EXPECT_FLOAT_EQ(trace.albedo_factor(hit).x, srgb_to_linear(static_cast<std::uint8_t>(code)));
    EXPECT_FLOAT_EQ(trace.diffuse_at(hit, glm::vec3(1.0f)).x,
                    std::min(srgb_to_linear(static_cast<std::uint8_t>(code)), kMaxReflectance));
  }
}

TEST(TextureTrace, AConstantTextureRendersAsTheFactorOfItsColour) {
  const float c = srgb_to_linear(150);
  const Texture constant = grey_2x2({150, 150, 150, 150});
  const Scene plain = square_under_light(glm::vec3(c), nullptr);
  const Scene textured = square_under_light(glm::vec3(1.0f), &constant);
  Camera camera;
  camera.eye = {0.5f, 0.5f, 0.9f};
  camera.target = {0.5f, 0.5f, 0.0f};
  camera.up = {0, 1, 0};
  camera.yfov = 1.2f;
  TraceParams params;
  params.max_depth = 4;
  for (int mode = 0; mode < 2; ++mode) {
    const TraceScene a(plain), b(textured);
    const PathTracer pa(a, params), pb(b, params);
    const WhittedTracer wa(a, params), wb(b, params);
    const Integrator& ia = mode == 0 ? static_cast<const Integrator&>(pa) : wa;
    const Integrator& ib = mode == 0 ? static_cast<const Integrator&>(pb) : wb;
    const Image x = render_image(ia, camera, 12, 12, 4, 3);
    const Image y = render_image(ib, camera, 12, 12, 4, 3);
    ASSERT_EQ(x.pixels.size(), y.pixels.size());
    for (std::size_t i = 0; i < x.pixels.size(); ++i) {
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(y.pixels[i][k], x.pixels[i][k], 1e-5f * (1 + x.pixels[i][k])) << mode;
    }
  }
}

}  // namespace
}  // namespace radlab
