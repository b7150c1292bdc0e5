// Textured surfaces on the GL renderer: the texture's albedo at each pixel times the vertices'
// irradiance, sharp however coarse the mesh; a constant texture renders as the factor would.

#include <chrono>
#include <cmath>

#include <gtest/gtest.h>
#include <glm/trigonometric.hpp>

#include "core/error.h"
#include "gl/headless_renderer.h"
#include "gl/headless_renderer_fixture.h"
#include "radiosity/display_textures.h"
#include "radiosity/form_factors/form_factors.h"
#include "radiosity/radiosity_result.h"
#include "radiosity/solvers/solve_run.h"

namespace radlab {
namespace {

Texture grey_texture(int w, int h, const std::vector<int>& codes) {
  Texture t;
  t.width = w;
  t.height = h;
  for (int c : codes) t.srgb.insert(t.srgb.end(), 3, static_cast<std::uint8_t>(c));
  t.nearest = true;
  return t;
}

Camera looking_down(glm::vec3 at, float distance) {
  Camera camera;
  camera.eye = at + glm::vec3(0.0f, 0.0f, distance);
  camera.target = at;
  camera.yfov = glm::radians(40.0f);
  return camera;
}

class TextureRenderTest : public testing::HeadlessRendererTest {};

TEST_F(TextureRenderTest, EachPixelIsTheTexelsAlbedoTimesTheIrradiance) {
  // A 4 × 4 texture on a square of side 8 seen from above: each texel covers 2 × 2 units.
  std::vector<int> codes(16);
  for (int i = 0; i < 16; ++i) codes[i] = 15 * i + 10;
  const std::vector<Texture> textures = {grey_texture(4, 4, codes)};
  DisplayMesh mesh;
  mesh.positions = {{-4, -4, 0}, {4, -4, 0}, {4, 4, 0}, {-4, 4, 0}};
  mesh.normals.assign(4, glm::vec3(0, 0, 1));
  mesh.colors.assign(4, glm::vec3(0.5f));  // B/π = 0.5 over ρ̄ = 0.25: irradiance/π 2
  mesh.emission.assign(4, glm::vec3(0.0f));
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  mesh.texcoords[0] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};  // the image upright
  mesh.texcoords[1].assign(4, glm::vec2(0.0f));
  mesh.albedo_mean.assign(4, glm::vec3(0.25f));
  mesh.emission_mean.assign(4, glm::vec3(0.0f));
  mesh.materials.push_back({TextureRef{0, 0, {}}, TextureRef{}, glm::vec3(1.0f), glm::vec3(0.0f)});
  mesh.textured_ranges.push_back({0, 2, 0});
  mesh.textures = &textures;
  // 40° at distance 4/tan(20°) frames the square exactly in 64 × 64 pixels: 16 a texel.
  const RenderedFrame frame = renderer_->render(
      mesh, looking_down(glm::vec3(0.0f), 4.0f / std::tan(glm::radians(20.0f))),
      {glm::vec3(-5), glm::vec3(5)}, 64, 64, ShadingSettings{}, DisplaySettings{});
  for (int ty = 0; ty < 4; ++ty) {
    for (int tx = 0; tx < 4; ++tx) {
      const float expected =
          2.0f * std::min(srgb_to_linear(static_cast<std::uint8_t>(codes[ty * 4 + tx])), 0.999f);
      const glm::vec3 p = frame.radiance.at(tx * 16 + 8, ty * 16 + 8);
      EXPECT_NEAR(p.x, expected, 2e-3f * expected + 1e-4f) << tx << " " << ty;
      EXPECT_EQ(p.x, p.z);
    }
  }
}

// The floor under an emitting square, its colour from a factor or from a constant texture.
Scene lit_floor(bool textured) {
  Scene scene;
  const glm::vec3 colour(srgb_to_linear(180), srgb_to_linear(90), srgb_to_linear(40));
  Texture t = grey_texture(2, 2, {0, 0, 0, 0});
  for (std::size_t i = 0; i < t.srgb.size(); i += 3) {
    t.srgb[i] = 180;
    t.srgb[i + 1] = 90;
    t.srgb[i + 2] = 40;
  }
  scene.textures.push_back(t);
  Material floor, light;
  floor.metallic = light.metallic = 0.0f;
  floor.base_color = floor.reflectance = textured ? glm::vec3(1.0f) : colour;
  if (textured) floor.base_color_texture.texture = 0;
  light.emission = glm::vec3(3.0f);
  scene.materials = {floor, light};
  auto quad = [&](int material, std::array<glm::vec3, 4> p) {
    Surface s;
    s.name = material == 0 ? "floor" : "light";
    s.material = material;
    s.positions = {p[0], p[1], p[2], p[3]};
    const glm::vec3 n = glm::normalize(glm::cross(p[1] - p[0], p[2] - p[0]));
    s.normals.assign(4, n);
    s.triangles = {{0, 1, 2}, {0, 2, 3}};
    s.texcoords[0] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    scene.surfaces.push_back(s);
  };
  quad(0, {glm::vec3(0, 0, 0), {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  quad(1, {glm::vec3(0, 0, 0.5f), {0, 1, 0.5f}, {1, 1, 0.5f}, {1, 0, 0.5f}});
  return scene;
}

Image render_solved(const Scene& scene, HeadlessRenderer* renderer) {
  RadiosityMesh mesh = build_radiosity_mesh(scene, {0.25f, 2});
  auto ff = make_analytic_form_factors(mesh);
  SolverParams params;
  auto solver = make_solver(mesh, *ff, params);
  StopCriteria stop;
  stop.tolerance = 1e-6;
  run_solver(*solver, mesh, stop, std::chrono::steady_clock::now());
  const std::vector<glm::dvec3> shown = shown_radiosity(mesh, solver->state(), false);
  DisplayMesh display = radiosity_display_mesh(mesh, shown);
  add_display_textures(scene, mesh, &display);
  EXPECT_EQ(display.textured(), scene.materials[0].textured());
  return renderer
      ->render(display, looking_down(glm::vec3(0.5f, 0.5f, 0.0f), 0.45f),
               {glm::vec3(0), glm::vec3(1)}, 32, 32, ShadingSettings{}, DisplaySettings{})
      .radiance;
}

TEST_F(TextureRenderTest, AConstantTextureRendersAsTheFactorOfItsColour) {
  const Image plain = render_solved(lit_floor(false), renderer_);
  const Image textured = render_solved(lit_floor(true), renderer_);
  double sum = 0.0;
  for (std::size_t i = 0; i < plain.pixels.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      sum += plain.pixels[i][c];
      EXPECT_NEAR(textured.pixels[i][c], plain.pixels[i][c], 2e-3f * plain.pixels[i][c] + 1e-5f)
          << i;
    }
  }
  EXPECT_GT(sum, 0.0);
}

}  // namespace
}  // namespace radlab
