// A CSG solid's two pictures agree: the tracers hit its exact surface and look the radiosity
// field up there; radiosity and the raster view see its tessellation. Along the same rays,
// the field's value at the exact hit and at the tessellation's hit match.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "app/pipeline/radiosity_field.h"
#include "app/pipeline/radiosity_pipeline.h"
#include "app/pipeline/scene_setup.h"
#include "raytrace/trace_scene.h"
#include "scene/csg/csg_tessellation.h"
#include "scene/csg_builder.h"

namespace radlab {
namespace {

using csg_test::CsgBuilder;

float luminance(const glm::vec3& c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; }

TEST(CsgAgreement, TheExactSurfaceAndItsTessellationShowTheSameRadiosity) {
  // The Cornell box with a 12 cm cube minus a sphere (a dimple in its top) on the floor.
  Scene scene = load_scene_for_command(RADLAB_ASSETS_DIR "/cornell_box.gltf");
  CsgBuilder b;
  const glm::mat4 place =
      glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(0.30f, 0.06f, 0.12f)), glm::vec3(0.06f));
  const int white = 1;  // the floor's material
  ASSERT_TRUE(add_csg_solid(
                  &scene, b.solid(b.subtract({b.box(glm::vec3(-1.0f), glm::vec3(1.0f), white),
                                              b.sphere(glm::vec3(0.0f, 1.0f, 0.0f), 0.6f, white)}),
                                  place, 32)) == CsgAdded::added);
  const int first_csg = static_cast<int>(scene.surfaces.size()) - 1;

  RadiosityOptions options;
  options.form_factors = FormFactorMethod::raycast;
  options.stop.tolerance = 1e-2;
  const RadiosityOutcome solved = solve_radiosity(scene, options, std::chrono::steady_clock::now());
  const DiffuseField field = radiosity_field(solved.mesh, solved.shown);

  // The same scene with the solid as plain triangles: what the raster view draws.
  Scene tessellated = scene;
  for (Surface& s : tessellated.surfaces) s.csg_solid = -1;
  const TraceScene exact(scene, field), mesh(tessellated, field);

  // Rays from above the front of the box at a grid of points over the solid's bounds.
  const glm::vec3 eye(0.278f, 0.40f, -0.25f);
  int compared = 0, close = 0, zero_mesh = 0, zero_exact = 0;
  double sum_exact = 0.0, sum_mesh = 0.0;
  for (int j = 0; j < 40; ++j) {
    for (int i = 0; i < 40; ++i) {
      const glm::vec3 target(0.24f + 0.12f * (i + 0.5f) / 40.0f, 0.0f + 0.13f * (j + 0.5f) / 40.0f,
                             0.12f);
      const glm::vec3 d = glm::normalize(target - eye);
      TraceHit a, m;
      if (!exact.intersect(eye, d, 1e30f, &a) || !mesh.intersect(eye, d, 1e30f, &m)) continue;
      // Only where both see the solid, away from its silhouette.
      if (a.surface < first_csg || m.surface < first_csg || std::abs(a.t - m.t) > 0.003f) continue;
      const float la = luminance(exact.field_radiance(a)), lm = luminance(mesh.field_radiance(m));
      // The plain triangles' own look-up misses a few slivers (the control's flaw, counted);
      // the exact surface's must never miss.
      if (!(lm > 0.0f)) {
        ++zero_mesh;
        continue;
      }
      zero_exact += !(la > 0.0f);
      ++compared;
      close += std::abs(la - lm) <= 0.1f * lm;
      sum_exact += la;
      sum_mesh += lm;
    }
  }
  ASSERT_GT(compared, 400);
  EXPECT_EQ(zero_exact, 0);
  EXPECT_LT(zero_mesh, compared / 30);
  EXPECT_GE(close, compared * 95 / 100) << close << " of " << compared;
  EXPECT_NEAR(sum_exact / sum_mesh, 1.0, 0.02);
}

}  // namespace
}  // namespace radlab
