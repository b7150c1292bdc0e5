// Textured surfaces in radiosity: each element's ρ and E are the texture's mean over it.

#include "radiosity/meshing/element_textures.h"

#include <random>

#include <gtest/gtest.h>

#include "radiosity_test_scenes.h"
#include "radiosity_test_support.h"
#include "scene/gltf/gltf_loader.h"
#include "scene/gltf/gltf_writer.h"

namespace radlab {
namespace {

using testing::add_material;
using testing::add_quad;

// A w × h texture of these 8-bit codes (grey), nearest or bilinear, repeating.
Texture grey_texture(int w, int h, const std::vector<int>& codes, bool nearest) {
  Texture t;
  t.width = w;
  t.height = h;
  for (int c : codes) t.srgb.insert(t.srgb.end(), 3, static_cast<std::uint8_t>(c));
  t.nearest = nearest;
  return t;
}

// The unit square in z = 0 with UV = (x, y), its material's base colour (or emission) textured.
Scene textured_square(const Texture& texture, bool emissive = false) {
  Scene scene;
  const int m = add_material(&scene, glm::vec3(1.0f), glm::vec3(emissive ? 1.0f : 0.0f));
  scene.textures.push_back(texture);
  TextureRef ref;
  ref.texture = 0;
  (emissive ? scene.materials[m].emissive_texture : scene.materials[m].base_color_texture) = ref;
  add_quad(&scene, "square", m, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0});
  scene.surfaces[0].texcoords[0] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  return scene;
}

TEST(ElementTextures, AnElementsRhoIsTheMeanOfTheTexelsItCovers) {
  std::mt19937 random(7);
  std::vector<int> codes(64);
  for (int& c : codes) c = static_cast<int>(random() % 256);
  const Scene scene = textured_square(grey_texture(8, 8, codes, true));
  // 4 × 4 elements of 2 × 2 texels each.
  const RadiosityMesh mesh = build_radiosity_mesh(scene, {0.5f, 2});
  ASSERT_EQ(mesh.elements.size(), 16u);
  ASSERT_EQ(mesh.element_albedo_scale.size(), 16u);
  for (const Element& e : mesh.elements) {
    const int x0 = static_cast<int>(std::floor(e.center.x * 4.0f)) * 2;
    const int y0 = static_cast<int>(std::floor(e.center.y * 4.0f)) * 2;
    double mean = 0.0;
    for (int y = y0; y < y0 + 2; ++y)
      for (int x = x0; x < x0 + 2; ++x) mean += srgb_to_linear(codes[y * 8 + x]) / 4.0;
    EXPECT_NEAR(mesh.reflectance(e).x, std::min(mean, 0.999), 1e-6)
        << e.center.x << " " << e.center.y;
  }
}

TEST(ElementTextures, ABilinearCheckerboardAveragesToItsMean) {
  std::vector<int> codes(64);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) codes[y * 8 + x] = (x + y) % 2 ? 255 : 0;
  const Scene scene = textured_square(grey_texture(8, 8, codes, false));
  for (int k : {1, 2}) {
    const RadiosityMesh mesh = build_radiosity_mesh(scene, {0.5f, k});
    for (const Element& e : mesh.elements) EXPECT_NEAR(mesh.reflectance(e).x, 0.5, 1e-6);
  }
}

// The floor under an emitting square, its colour from a factor or from a constant texture.
Scene lit_floor(bool textured, bool textured_light) {
  Scene scene;
  const glm::vec3 colour(srgb_to_linear(180), srgb_to_linear(90), srgb_to_linear(40));
  const Texture constant = grey_texture(2, 2, {0, 0, 0, 0}, false);
  Texture coloured = constant;
  for (std::size_t i = 0; i < coloured.srgb.size(); i += 3) {
    coloured.srgb[i] = 180;
    coloured.srgb[i + 1] = 90;
    coloured.srgb[i + 2] = 40;
  }
  scene.textures.push_back(coloured);
  TextureRef ref;
  ref.texture = 0;
  const int floor = add_material(&scene, textured ? glm::vec3(1.0f) : colour);
  if (textured) scene.materials[floor].base_color_texture = ref;
  const int light =
      add_material(&scene, glm::vec3(0.0f), textured_light ? glm::vec3(2.0f) : 2.0f * colour);
  if (textured_light) scene.materials[light].emissive_texture = ref;
  add_quad(&scene, "floor", floor, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0});
  add_quad(&scene, "light", light, {0, 0, 0.5f}, {0, 1, 0.5f}, {1, 1, 0.5f}, {1, 0, 0.5f});
  for (Surface& s : scene.surfaces) s.texcoords[0] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  return scene;
}

TEST(ElementTextures, AConstantTextureActsAsTheFactorOfItsColour) {
  const auto plain =
      testing::solve_scene(lit_floor(false, false), {0.25f, 2}, SolverMethod::southwell,
                           testing::Backend::analytic, 1e-6);
  const auto textured = testing::solve_scene(
      lit_floor(true, true), {0.25f, 2}, SolverMethod::southwell, testing::Backend::analytic, 1e-6);
  ASSERT_EQ(plain.state.radiosity.size(), textured.state.radiosity.size());
  for (std::size_t i = 0; i < plain.state.radiosity.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(textured.state.radiosity[i][c], plain.state.radiosity[i][c],
                  1e-6 * plain.state.radiosity[i][c] + 1e-12)
          << i;
    }
  }
  EXPECT_NEAR(textured.surfaces[0].reflectance.y, srgb_to_linear(90), 1e-6);
}

TEST(ElementTextures, TheExportKeepsTheTextureAndBakesTheIrradiance) {
  const Scene scene = lit_floor(true, false);
  const auto solved = testing::solve_scene(scene, {0.25f, 2}, SolverMethod::southwell,
                                           testing::Backend::analytic, 1e-6);
  const std::vector<BakedSurface> baked =
      baked_surfaces(scene, solved.mesh, solved.state.radiosity);
  ASSERT_EQ(baked.size(), 2u);
  const BakedSurface& floor = baked[0];
  ASSERT_TRUE(floor.textured());
  EXPECT_FALSE(baked[1].textured());  // the light has no texture
  const float c = srgb_to_linear(90);
  for (std::size_t v = 0; v < floor.colors.size(); ++v) {
    // glTF's unlit model: factor × texture × COLOR_0 is the radiance.
    EXPECT_NEAR(floor.albedo_factor.y * c * floor.colors[v].y, floor.radiance[v].y,
                1e-4f * floor.radiance[v].y);
  }
  const std::string path = std::string(RADLAB_TEST_OUTPUT_DIR) + "/textured_export.gltf";
  write_baked_gltf(path, baked, scene.textures);
  std::vector<std::string> warnings;
  const Scene back = load_gltf(path, &warnings);
  ASSERT_EQ(back.textures.size(), 1u);
  EXPECT_EQ(back.textures[0].srgb, scene.textures[0].srgb);
  const Surface& s = back.surfaces.at(0);
  EXPECT_TRUE(back.materials[s.material].base_color_texture.used());
  EXPECT_EQ(s.texcoords[0].size(), s.positions.size());
}

TEST(ElementTextures, ASourcePointsBarycentricsFindItsTriangle) {
  const Scene scene = textured_square(grey_texture(1, 1, {0}, true));
  const Surface& s = scene.surfaces[0];  // triangles (0, 1, 2) and (0, 2, 3)
  const SourcePoint a = locate_on_source(s, {0, 2}, {0.75f, 0.25f, 0.0f});
  EXPECT_EQ(a.triangle, 0u);
  EXPECT_NEAR(a.bary.x, 0.5f, 1e-6f);
  EXPECT_NEAR(a.bary.y, 0.25f, 1e-6f);
  const SourcePoint b = locate_on_source(s, {0, 2}, {0.25f, 0.75f, 0.0f});
  EXPECT_EQ(b.triangle, 1u);
}

}  // namespace
}  // namespace radlab
