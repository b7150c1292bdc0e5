// emitter_pixel_rects: where a scene's emitters lie on the image, the pixels Renderer::refine
// draws again. Checked through a view-projection whose clip coordinates are the points' own
// (x, y), so that every rectangle is known exactly.

#include <ostream>
#include <vector>

#include <gtest/gtest.h>
#include <glm/mat4x4.hpp>

#include "scene/emitter_footprint.h"

namespace radlab {

// Found by gtest through PixelRect's namespace.
void PrintTo(const PixelRect& r, std::ostream* os) {
  *os << "{" << r.x << ", " << r.y << ", " << r.width << " x " << r.height << "}";
}

namespace {

// A quad of two triangles from (x0, y0) to (x1, y1) in the plane z, of material `material`.
void add_quad(Scene* scene, int material, float x0, float y0, float x1, float y1, float z = 0.0f) {
  Surface s;
  s.material = material;
  s.positions = {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
  s.normals.assign(4, glm::vec3(0.0f, 0.0f, 1.0f));
  s.triangles = {{0, 1, 2}, {0, 2, 3}};
  scene->surfaces.push_back(s);
}

Scene two_materials() {
  Scene scene;
  scene.materials.resize(2);
  scene.materials[1].emission = glm::vec3(5.0f);  // material 0 does not emit
  return scene;
}

const glm::mat4 kIdentity(1.0f);  // NDC = (x, y): pixel x = (x + 1) W / 2, row (1 − y) H / 2

TEST(EmitterPixelRects, BoundTheEmittersPixelsGrownByThePadding) {
  Scene scene = two_materials();
  add_quad(&scene, 0, -1.0f, -1.0f, 1.0f, 1.0f);      // a wall behind: not an emitter
  add_quad(&scene, 1, -0.49f, 0.18f, -0.09f, 0.58f);  // x 25.5 … 45.5 of 100, rows 10.5 … 20.5
  const std::vector<PixelRect> rects = emitter_pixel_rects(scene, kIdentity, 100, 50, 1);
  // Its two triangles' rectangles overlap: one. Columns 25 − 1 to 45 + 1, rows 10 − 1 to 20 + 1.
  ASSERT_EQ(rects.size(), 1u);
  EXPECT_EQ(rects[0], (PixelRect{24, 9, 23, 13}));
  const std::vector<PixelRect> unpadded = emitter_pixel_rects(scene, kIdentity, 100, 50, 0);
  ASSERT_EQ(unpadded.size(), 1u);
  EXPECT_EQ(unpadded[0], (PixelRect{25, 10, 21, 11}));
}

TEST(EmitterPixelRects, KeepApartWhatDoesNotOverlapAndMergeWhatDoes) {
  Scene scene = two_materials();
  add_quad(&scene, 1, -0.89f, -0.91f, -0.69f, -0.71f);  // pixels 5.5 … 15.5, rows 85.5 … 95.5
  add_quad(&scene, 1, 0.51f, 0.49f, 0.71f, 0.69f);      // pixels 75.5 … 85.5, rows 15.5 … 25.5
  add_quad(&scene, 1, 0.69f, 0.67f, 0.91f, 0.91f);  // 84.5 … 95.5, rows 4.5 … 16.5: meets it
  const std::vector<PixelRect> rects = emitter_pixel_rects(scene, kIdentity, 100, 100, 1);
  ASSERT_EQ(rects.size(), 2u);                      // sorted by row
  EXPECT_EQ(rects[0], (PixelRect{74, 3, 23, 24}));  // columns 74 … 96, rows 3 … 26
  EXPECT_EQ(rects[1], (PixelRect{4, 84, 13, 13}));
  for (std::size_t i = 0; i < rects.size(); ++i) {
    for (std::size_t j = i + 1; j < rects.size(); ++j) {
      const PixelRect &a = rects[i], &b = rects[j];
      EXPECT_FALSE(a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height &&
                   b.y < a.y + a.height);
    }
  }
}

TEST(EmitterPixelRects, ClipToTheImageAndSkipWhatLiesOutside) {
  Scene scene = two_materials();
  add_quad(&scene, 1, 0.81f, -0.21f, 1.6f, 0.19f);  // pixels 90.5 … 130, rows 40.5 … 60.5
  add_quad(&scene, 1, 1.2f, 1.2f, 1.5f, 1.5f);      // wholly outside
  const std::vector<PixelRect> rects = emitter_pixel_rects(scene, kIdentity, 100, 100, 1);
  ASSERT_EQ(rects.size(), 1u);
  EXPECT_EQ(rects[0], (PixelRect{89, 39, 11, 23}));
}

TEST(EmitterPixelRects, AnEmitterPartlyBehindTheCameraHasNoBoundedFootprint) {
  // w = −z, as a perspective projection's: points at z < 0 are in front of the camera.
  glm::mat4 perspective(1.0f);
  perspective[3][3] = 0.0f;
  perspective[2][3] = -1.0f;
  Scene scene = two_materials();
  add_quad(&scene, 1, -0.2f, -0.2f, 0.2f, 0.2f, -1.0f);  // in front: pixels 40 … 60
  add_quad(&scene, 1, -0.2f, -0.2f, 0.2f, 0.2f, 2.0f);   // wholly behind: not in view
  ASSERT_EQ(emitter_pixel_rects(scene, perspective, 100, 100, 1).size(), 1u);
  Surface crossing = scene.surfaces[0];
  crossing.positions[2].z = 1.0f;  // one corner behind the eye
  scene.surfaces.push_back(crossing);
  EXPECT_TRUE(emitter_pixel_rects(scene, perspective, 100, 100, 1).empty());
}

TEST(EmitterPixelRects, NoneWhenTheEmittersCoverMuchOfTheImage) {
  Scene scene = two_materials();
  add_quad(&scene, 1, -0.5f, -0.5f, 0.5f, 0.5f);  // a quarter of the image, and the padding
  EXPECT_TRUE(emitter_pixel_rects(scene, kIdentity, 100, 100, 1, 0.25).empty());
  EXPECT_EQ(emitter_pixel_rects(scene, kIdentity, 100, 100, 1, 0.3).size(), 1u);
}

// Whether a light shows at all decides render --time-limit's view: any emitting triangle that
// meets the image counts, one partly behind the camera too; one wholly behind or off the image,
// or a wall that does not emit, does not.
TEST(EmitterInView, IsAnyEmittingTriangleThatMeetsTheImage) {
  glm::mat4 perspective(1.0f);  // w = −z: points at z < 0 are in front of the camera
  perspective[3][3] = 0.0f;
  perspective[2][3] = -1.0f;
  Scene scene = two_materials();
  add_quad(&scene, 0, -0.5f, -0.5f, 0.5f, 0.5f, -1.0f);  // a wall in the middle of the image
  EXPECT_FALSE(emitter_in_view(scene, perspective));
  add_quad(&scene, 1, 1.2f, 1.2f, 1.5f, 1.5f, -1.0f);   // a light off the image
  add_quad(&scene, 1, -0.2f, -0.2f, 0.2f, 0.2f, 2.0f);  // and one behind the camera
  EXPECT_FALSE(emitter_in_view(scene, perspective));
  Scene corner = scene;
  add_quad(&corner, 1, 0.9f, 0.9f, 1.5f, 1.5f, -1.0f);  // its corner on the image
  EXPECT_TRUE(emitter_in_view(corner, perspective));
  Scene crossing = scene;
  add_quad(&crossing, 1, 3.0f, 3.0f, 4.0f, 4.0f, -1.0f);
  crossing.surfaces.back().positions[2].z = 1.0f;  // off the image, but reaching behind the eye
  EXPECT_TRUE(emitter_in_view(crossing, perspective));
}

}  // namespace
}  // namespace radlab
