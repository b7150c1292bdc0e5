#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "radiosity/form_factors/form_factors.h"
#include "radiosity/meshing/radiosity_mesh.h"
#include "radiosity_test_scenes.h"
#include "radiosity_test_support.h"
#include "raytrace/embree_ray_queries.h"

namespace radlab {
namespace {

using testing::add_material;
using testing::add_quad;

// A small receiver facing up at z = 0, a wall at x = 1 facing it that reaches from z = −1 to
// z = 1 (so the receiver's plane cuts it in two), and a shelf at z = −0.5 under the receiver:
// it hides the wall's lower quarter, which lies behind the receiver's plane anyway.
Scene cut_wall() {
  Scene scene;
  const int grey = add_material(&scene, glm::vec3(0.5f));
  add_quad(&scene, "receiver", grey, {-0.1f, -0.1f, 0}, {0.1f, -0.1f, 0}, {0.1f, 0.1f, 0},
           {-0.1f, 0.1f, 0});
  add_quad(&scene, "wall", grey, {1, -1, -1}, {1, -1, 1}, {1, 1, 1}, {1, 1, -1});
  add_quad(&scene, "shelf", grey, {-1, -1, -0.5f}, {0.99f, -1, -0.5f}, {0.99f, 1, -0.5f},
           {-1, 1, -0.5f});
  return scene;
}

TEST(RaycastFormFactors, APatchCutByTheElementsPlaneIsNotShadowedByWhatLiesBehindIt) {
  const Scene scene = cut_wall();
  const RadiosityMesh mesh = build_radiosity_mesh(scene, {10.0f, 1});  // a patch a surface
  const auto rays = build_embree_ray_queries(scene);
  auto analytic = make_analytic_form_factors(mesh);
  auto raycast = make_raycast_form_factors(mesh, *rays, {64, 2.0f});
  int receiver = -1, wall = -1;
  for (std::size_t i = 0; i < mesh.elements.size(); ++i)
    if (mesh.elements[i].surface == 0) receiver = static_cast<int>(i);
  for (std::size_t p = 0; p < mesh.patches.size(); ++p)
    if (mesh.patches[p].surface == 1) wall = static_cast<int>(p);
  ASSERT_GE(receiver, 0);
  ASSERT_GE(wall, 0);
  std::vector<float> exact(mesh.patches.size()), cast(mesh.patches.size());
  analytic->to_patches(receiver, exact);
  raycast->to_patches(receiver, cast);
  ASSERT_GT(exact[wall], 0.05f);
  // Nothing stands between the receiver and the wall's upper half: the whole factor.
  EXPECT_NEAR(cast[wall], exact[wall], 1e-6f);
}

TEST(RaycastFormFactors, AnOccluderInFrontStillCastsItsShadow) {
  Scene scene = cut_wall();
  const int grey = add_material(&scene, glm::vec3(0.5f));
  // A screen at x = 0.5 over the wall's upper half, above z = 0.01: the receiver sees the
  // wall only through the slit between its plane and the screen.
  add_quad(&scene, "screen", grey, {0.5f, -2, 0.01f}, {0.5f, 2, 0.01f}, {0.5f, 2, 3},
           {0.5f, -2, 3});
  const RadiosityMesh mesh = build_radiosity_mesh(scene, {10.0f, 1});
  const auto rays = build_embree_ray_queries(scene);
  auto analytic = make_analytic_form_factors(mesh);
  auto raycast = make_raycast_form_factors(mesh, *rays, {64, 2.0f});
  std::vector<float> exact(mesh.patches.size()), cast(mesh.patches.size());
  analytic->to_patches(0, exact);
  raycast->to_patches(0, cast);
  int wall = -1;
  for (std::size_t p = 0; p < mesh.patches.size(); ++p)
    if (mesh.patches[p].surface == 1) wall = static_cast<int>(p);
  EXPECT_LT(cast[wall], 0.1f * exact[wall]);
}

TEST(RaycastFormFactors, OneShadowRayKeepsTheFactorOfAPatchTheElementsPlaneCuts) {
  // A floor of receivers facing up at z = 0 and one wall patch facing them at x = 1,
  // from z = −0.5 to 1.5, with nothing between: every factor should be the analytic one. With
  // one point drawn evenly over the wall, a quarter of them fell behind the receivers' plane
  // and dropped their whole factor.
  Scene scene;
  const int grey = add_material(&scene, glm::vec3(0.5f));
  add_quad(&scene, "floor", grey, {-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0.5f, 0.5f, 0},
           {-0.5f, 0.5f, 0});
  add_quad(&scene, "wall", grey, {1, -1, -0.5f}, {1, -1, 1.5f}, {1, 1, 1.5f}, {1, 1, -0.5f});
  const RadiosityMesh mesh = build_radiosity_mesh(scene, {2.0f, 8});
  const auto rays = build_embree_ray_queries(scene);
  auto analytic = make_analytic_form_factors(mesh);
  auto raycast = make_raycast_form_factors(mesh, *rays, {1, 2.0f});
  int wall = -1;
  for (std::size_t p = 0; p < mesh.patches.size(); ++p)
    if (mesh.patches[p].surface == 1) wall = static_cast<int>(p);
  ASSERT_GE(wall, 0);
  std::vector<float> exact(mesh.patches.size()), cast(mesh.patches.size());
  double sum_exact = 0.0, sum_cast = 0.0;
  int receivers = 0;
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    if (mesh.elements[i].surface != 0) continue;
    ++receivers;
    analytic->to_patches(static_cast<int>(i), exact);
    raycast->to_patches(static_cast<int>(i), cast);
    ASSERT_GT(exact[wall], 0.0f);
    // A factor is the whole analytic one or (all its candidate points behind the plane) none.
    if (cast[wall] != 0.0f) {
      EXPECT_NEAR(cast[wall], exact[wall], 1e-6f);
    }
    sum_exact += exact[wall];
    sum_cast += cast[wall];
  }
  EXPECT_GE(receivers, 16);
  // Four candidates, each behind the plane with odds of a quarter: all four for 1/256.
  EXPECT_GT(sum_cast, 0.95 * sum_exact);
}

TEST(RaycastFormFactors, AnOpenScenesColumnsKeepTheLightThatEscapes) {
  // Two parallel unit plates one apart: most of each plate's light escapes between them. The
  // columns as sampled are right (nothing occludes), and the probe's share agrees with them
  // within its noise: no column is scaled.
  Scene scene;
  const int grey = add_material(&scene, glm::vec3(0.5f));
  add_quad(&scene, "low", grey, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0});
  add_quad(&scene, "high", grey, {0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1});
  const RadiosityMesh mesh = build_radiosity_mesh(scene, {0.5f, 2});
  const auto rays = build_embree_ray_queries(scene);
  auto conserving = make_raycast_form_factors(mesh, *rays, {4, 1.0f});
  auto sampled = make_raycast_form_factors(mesh, *rays, {4, 1.0f, false});
  for (std::size_t p = 0; p < mesh.patches.size(); ++p) {
    const double share = testing::delivered_share(mesh, *sampled, static_cast<int>(p));
    EXPECT_GT(share, 0.05);
    EXPECT_LT(share, 0.5);
    EXPECT_DOUBLE_EQ(testing::delivered_share(mesh, *conserving, static_cast<int>(p)), share) << p;
  }
}

}  // namespace
}  // namespace radlab
