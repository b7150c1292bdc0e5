// The GPU hemicube back end against exact answers: its delta form factors, the furnace, and
// Howell's view factors through the whole pipeline (looser than the ray-cast back end, as the
// hemicube samples from the patch centre and aliases).

#include "gl/hemicube_form_factors.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "gl_context_fixture.h"

#include "core/error.h"
#include "gl/gl_context.h"
#include "radiosity/howell_view_factors.h"
#include "radiosity/meshing/covered_elements.h"
#include "radiosity/radiosity_result.h"
#include "radiosity/radiosity_test_scenes.h"
#include "radiosity/radiosity_test_support.h"
#include "radiosity/solvers/solve_run.h"
#include "raytrace/embree_ray_queries.h"
#include "scene/gltf/gltf_loader.h"
#include "scene/procedural/procedural_scenes.h"

namespace radlab {
namespace {

using testing::add_closed_box;
using testing::add_disk;
using testing::add_material;
using testing::add_quad;

class HemicubeTest : public testing::GlContextTest {
 protected:
  struct Solved {
    RadiosityMesh mesh;
    SolverState state;
    std::vector<SurfaceRadiosity> surfaces;
  };

  static Solved solve(const Scene& scene, const MeshingParams& meshing, SolverMethod method,
                      int resolution, double tolerance = 1e-6) {
    Solved out;
    out.mesh = build_radiosity_mesh(scene, meshing);
    const auto rays = build_embree_ray_queries(scene);
    const float radius = scene_bounds(scene).radius();
    mark_covered_elements(&out.mesh, *rays, radius);
    auto ff = make_hemicube_form_factors(out.mesh, HemicubeParams{resolution, false, radius});
    SolverParams params;
    params.method = method;
    auto solver = make_solver(out.mesh, *ff, params);
    StopCriteria stop;
    stop.tolerance = tolerance;
    run_solver(*solver, out.mesh, stop, std::chrono::steady_clock::now());
    out.state = solver->state();
    out.surfaces = surface_radiosity(scene, out.mesh, out.state.radiosity);
    return out;
  }

  // The same scene through the ray-cast back end, for comparison.
  static std::vector<SurfaceRadiosity> raycast_surfaces(const Scene& scene,
                                                        const MeshingParams& meshing,
                                                        int shadow_rays, double tolerance) {
    RadiosityMesh mesh = build_radiosity_mesh(scene, meshing);
    const auto rays = build_embree_ray_queries(scene);
    const float radius = scene_bounds(scene).radius();
    mark_covered_elements(&mesh, *rays, radius);
    auto ff = make_raycast_form_factors(mesh, *rays, {shadow_rays, radius});
    auto solver = make_solver(mesh, *ff, SolverParams{});
    StopCriteria stop;
    stop.tolerance = tolerance;
    run_solver(*solver, mesh, stop, std::chrono::steady_clock::now());
    return surface_radiosity(scene, mesh, solver->state().radiosity);
  }

  static double receiver_form_factor(const Scene& scene, SolverMethod method, int resolution) {
    const Solved s = solve(scene, {0.125f, 2}, method, resolution);
    double e = 0.0, b = 0.0;
    for (const auto& r : s.surfaces) {
      if (r.name == "emitter") e = r.emission.x;
      if (r.name == "receiver") b = r.radiosity.x;
    }
    return b / (0.5 * e);
  }

  static Scene two_surfaces() {
    Scene scene;
    add_material(&scene, glm::vec3(0.0f), glm::vec3(1.0f));
    add_material(&scene, glm::vec3(0.5f));
    return scene;
  }
};

TEST(HemicubeWeights, SumToOneWithTheTopFaceHoldingItsExactShare) {
  // The top face is a 2 × 2 square at distance 1: F = 4 · F_corner(1, 1, 1) (Howell B-3).
  const double corner =
      2.0 * (1 / std::sqrt(2.0)) * std::atan(1 / std::sqrt(2.0)) / (2 * std::numbers::pi);
  for (int n : {64, 512}) {
    const std::vector<double> w = hemicube_delta_form_factors(n);
    ASSERT_EQ(w.size(), static_cast<std::size_t>(3 * n * n));
    double total = 0.0, top = 0.0;
    for (std::size_t i = 0; i < w.size(); ++i) {
      total += w[i];
      if (i < static_cast<std::size_t>(n * n)) top += w[i];
    }
    EXPECT_NEAR(total, 1.0, 1e-12);
    EXPECT_NEAR(top, 4 * corner, n == 512 ? 1e-5 : 2e-4) << n;
  }
}

TEST_F(HemicubeTest, FurnaceWithinHalfAPercent) {
  Scene scene;
  const float rho = 0.6f;
  const int m = add_material(&scene, glm::vec3(rho), glm::vec3(1.0f));
  add_closed_box(&scene, m, 1.0f);
  const double expected = std::numbers::pi / (1.0 - rho);
  // Gathering: a hemicube at each element's centre sees the whole closed box, so every
  // element's row sums to 1 and every element is right.
  const Solved gathered = solve(scene, {0.5f, 2}, SolverMethod::gauss_seidel, 512);
  for (std::size_t i = 0; i < gathered.mesh.elements.size(); ++i) {
    EXPECT_NEAR(gathered.state.radiosity[i].x / expected, 1.0, 0.005) << "element " << i;
  }
  // Shooting: F(i → p) comes from the patch's hemicube by reciprocity, which conserves the
  // energy (each surface's mean is right) but not each element next to a corner, where the
  // point-sampling assumption fails (near-field error, see the closing note of issue 4).
  const Solved shot = solve(scene, {0.5f, 2}, SolverMethod::southwell, 512);
  for (const SurfaceRadiosity& s : shot.surfaces) {
    EXPECT_NEAR(s.radiosity.x / expected, 1.0, 0.005) << s.name;
  }
}

TEST_F(HemicubeTest, ParallelOpposedRectanglesWithinTwoPercent) {
  const double a = 1.0, b = 0.5, c = 0.4;
  const double f = testing::parallel_rectangles(a, b, c);
  Scene scene = two_surfaces();
  add_quad(&scene, "receiver", 1, {0, 0, 0}, {1, 0, 0}, {1, 0.5f, 0}, {0, 0.5f, 0});
  add_quad(&scene, "emitter", 0, {0, 0, 0.4f}, {0, 0.5f, 0.4f}, {1, 0.5f, 0.4f}, {1, 0, 0.4f});
  for (SolverMethod method : {SolverMethod::southwell, SolverMethod::gauss_seidel}) {
    EXPECT_NEAR(receiver_form_factor(scene, method, 512) / f, 1.0, 0.02)
        << solver_method_name(method);
  }
}

TEST_F(HemicubeTest, PerpendicularRectanglesWithinTwoPercent) {
  const double f = testing::perpendicular_rectangles(1.0, 0.6, 0.8);
  Scene scene = two_surfaces();
  add_quad(&scene, "receiver", 1, {0, 0, 0}, {1, 0, 0}, {1, 0.6f, 0}, {0, 0.6f, 0});
  add_quad(&scene, "emitter", 0, {0, 0, 0}, {0, 0, 0.8f}, {1, 0, 0.8f}, {1, 0, 0});
  EXPECT_NEAR(receiver_form_factor(scene, SolverMethod::southwell, 512) / f, 1.0, 0.02);
}

TEST_F(HemicubeTest, CoaxialDisksWithinTwoPercent) {
  const double r1 = 0.5, r2 = 0.3, h = 0.4;
  const double f = testing::coaxial_disks(r1, r2, h);
  Scene scene = two_surfaces();
  add_disk(&scene, "receiver", 1, {0, 0, 0}, r1, true, 48);
  add_disk(&scene, "emitter", 0, {0, 0, static_cast<float>(h)}, r2, false, 48);
  EXPECT_NEAR(receiver_form_factor(scene, SolverMethod::southwell, 512) / f, 1.0, 0.02);
}

TEST_F(HemicubeTest, AgreesWithRaycastOnTheCornellBox) {
  // Occlusion included: the two back ends see the same shadows (within the hemicube's own
  // sampling error) on every surface's mean.
  Scene scene;
  const int white = add_material(&scene, glm::vec3(0.7f));
  const int lamp = add_material(&scene, glm::vec3(0.5f), glm::vec3(5.0f));
  add_closed_box(&scene, white, 1.0f, lamp);
  add_quad(&scene, "panel", white, {0.3f, 0.5f, 0.3f}, {0.3f, 0.5f, 0.7f}, {0.7f, 0.5f, 0.7f},
           {0.7f, 0.5f, 0.3f});
  const Solved hemi = solve(scene, {0.25f, 2}, SolverMethod::southwell, 256, 1e-4);
  const auto ray = raycast_surfaces(scene, {0.25f, 2}, 64, 1e-4);
  for (std::size_t s = 0; s < ray.size(); ++s) {
    EXPECT_NEAR(hemi.surfaces[s].radiosity.x / ray[s].radiosity.x, 1.0, 0.03) << ray[s].name;
  }
}

TEST_F(HemicubeTest, ShootingAndGatheringAgreeWhereCoveredElementsSharePatches) {
  // The Cornell box on coarse patches: the ceiling's patches around the light and the floor's
  // around the blocks are partly covered. The hemicube's columns scale by the whole patch's
  // area, so Southwell must spread a patch's power over the whole patch too (ray-cast columns,
  // which never see covered parts, spread it over the uncovered part); spread the other way,
  // the covered share of each shot came back as extra light.
  std::vector<std::string> warnings;
  const Scene scene = load_gltf(RADLAB_ASSETS_DIR "/cornell_box.gltf", &warnings);
  const MeshingParams meshing{0.2f, 2};
  const Solved shot = solve(scene, meshing, SolverMethod::southwell, 128, 1e-4);
  const Solved gathered = solve(scene, meshing, SolverMethod::jacobi, 128, 1e-4);
  // Shooting from one point a patch sees a little less of what is near it than gathering from
  // every element does (1–4 % here), never more; spread over the uncovered part only, the
  // shots came out 1–11 % brighter than gathering.
  for (std::size_t s = 0; s < shot.surfaces.size(); ++s) {
    if (shot.surfaces[s].name == "light") continue;
    const double ratio = shot.surfaces[s].radiosity.x / gathered.surfaces[s].radiosity.x;
    EXPECT_LT(ratio, 1.01) << shot.surfaces[s].name;
    EXPECT_GT(ratio, 0.94) << shot.surfaces[s].name;
  }
}

TEST_F(HemicubeTest, ExactCoplanarCornellLightNeitherSpecklesNorLeaks) {
  // The official Cornell light lies in the ceiling's plane. Z-fighting in the id buffer would
  // scatter outliers over the light and the ceiling around it; a leak would let the ceiling
  // see through the light. Compared with the light lowered by 0.1 mm, every element changes
  // alike (the two scenes differ by about 1 % in total, for both back ends: the lowered light
  // hides the part of the ceiling patches above it), and the surface means agree with the
  // ray-cast back end on the same exact scene.
  std::vector<std::string> warnings;
  Scene lowered = load_gltf(RADLAB_ASSETS_DIR "/cornell_box.gltf", &warnings);
  Scene exact = lowered;
  for (Surface& s : exact.surfaces) {
    if (s.name != "light") continue;
    for (glm::vec3& p : s.positions) p.y = 0.5488f;
  }
  const Solved a = solve(lowered, {0.1f, 2}, SolverMethod::southwell, 128, 1e-3);
  const Solved b = solve(exact, {0.1f, 2}, SolverMethod::southwell, 128, 1e-3);
  ASSERT_EQ(a.mesh.elements.size(), b.mesh.elements.size());
  // Speckle would show on the light and the ceiling around it; elsewhere the hemicube's own
  // aliasing at resolution 128 moves small elements by a few per cent when the light moves.
  std::vector<double> ratios;
  std::vector<bool> near_light;
  for (std::size_t i = 0; i < a.mesh.elements.size(); ++i) {
    if (a.mesh.elements[i].covered || b.mesh.elements[i].covered) continue;
    ratios.push_back(b.state.radiosity[i].x / a.state.radiosity[i].x);
    const std::string& name = lowered.surfaces[a.mesh.elements[i].surface].name;
    near_light.push_back(name == "light" || name == "ceiling");
  }
  std::vector<double> sorted = ratios;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  EXPECT_NEAR(median, 1.0, 0.03);
  for (std::size_t k = 0; k < ratios.size(); ++k) {
    EXPECT_NEAR(ratios[k], median, near_light[k] ? 0.04 : 0.1) << "an outlier: element " << k;
  }

  const auto ray = raycast_surfaces(exact, {0.1f, 2}, 16, 1e-3);
  for (std::size_t s = 0; s < ray.size(); ++s) {
    // A leak would light the ceiling directly, far beyond the near-field error allowed here.
    // The hemicube sits 2–6 % under the ray-cast back end on this mesh at resolution 128, the
    // blocks lowest: a hemicube at the centre of a floor patch beside a block sees up to a
    // third more of its faces than the exact form factors give, and what passes their total
    // by over a quarter is dropped (see HemicubeColumnCorrection::correct).
    EXPECT_NEAR(b.surfaces[s].radiosity.x / ray[s].radiosity.x, 1.0, 0.065) << ray[s].name;
  }
}

// A model of many small triangles is shot from grouped patches with no polygon of their own:
// each looks out from its own surface, not from its centroid (inside the teapot, where the
// floor came out 9 % dark). The ray-cast back end is the comparison.
TEST_F(HemicubeTest, GroupedPatchesOfACurvedModelShootFromTheirSurface) {
  const Scene scene = make_teapot_box(4);
  const Solved hemicube = solve(scene, {}, SolverMethod::southwell, 256, 1e-3);
  std::size_t grouped = 0;
  for (const Patch& p : hemicube.mesh.patches) grouped += p.is_grouped() ? 1 : 0;
  ASSERT_GT(grouped, 10u);
  const auto ray = raycast_surfaces(scene, {}, 16, 1e-3);
  for (std::size_t k = 0; k < ray.size(); ++k) {
    if (ray[k].radiosity.x < 1e-3) continue;
    EXPECT_NEAR(hemicube.surfaces[k].radiosity.x / ray[k].radiosity.x, 1.0, 0.04) << ray[k].name;
  }
}

TEST_F(HemicubeTest, PointLightsShootWithAFullCube) {
  // B = ρ I cos θ / r² under a point light, from the six faces' solid angles.
  Scene scene;
  const int m = add_material(&scene, glm::vec3(0.5f));
  add_quad(&scene, "floor", m, {-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0});
  Light light;
  light.position = glm::vec3(0.1f, -0.2f, 0.7f);
  light.intensity = 2.0f;
  scene.lights.push_back(light);
  // Each element is a raster of cube cells: at resolution 256 its edge cells alias by up to
  // ±9 % on these 0.125 m elements, the mean stays exact; at 1024 every element is close.
  for (int resolution : {256, 1024}) {
    const Solved s = solve(scene, {0.25f, 2}, SolverMethod::southwell, resolution);
    double got = 0.0, want = 0.0;
    for (std::size_t i = 0; i < s.mesh.elements.size(); ++i) {
      const glm::vec3 to_light = light.position - s.mesh.elements[i].center;
      const double r = glm::length(to_light);
      const double expected = 0.5 * 2.0 * (to_light.z / r) / (r * r);
      got += s.state.radiosity[i].x * s.mesh.elements[i].area;
      want += expected * s.mesh.elements[i].area;
      EXPECT_NEAR(s.state.radiosity[i].x / expected, 1.0, resolution == 1024 ? 0.03 : 0.12)
          << "element " << i << " at resolution " << resolution;
    }
    EXPECT_NEAR(got / want, 1.0, 0.005) << resolution;
  }
}

TEST_F(HemicubeTest, EveryCellIsSummedAtAnyEvenResolution) {
  // 130 is not a multiple of the reduction's 128-cell tiles: the last columns must count too,
  // or the rows of a closed box would sum to less than 1.
  Scene scene;
  const int m = add_material(&scene, glm::vec3(0.6f), glm::vec3(1.0f));
  add_closed_box(&scene, m, 1.0f);
  const Solved s = solve(scene, {0.5f, 1}, SolverMethod::gauss_seidel, 130);
  for (std::size_t i = 0; i < s.mesh.elements.size(); ++i) {
    EXPECT_NEAR(s.state.radiosity[i].x / (std::numbers::pi / 0.4), 1.0, 0.005) << "element " << i;
  }
}

TEST_F(HemicubeTest, ALightFarOutsideTheSurfacesStillReachesThem) {
  Scene scene;
  const int m = add_material(&scene, glm::vec3(0.5f));
  add_quad(&scene, "floor", m, {-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0.5f, 0.5f, 0},
           {-0.5f, 0.5f, 0});
  Light light;
  light.position = glm::vec3(0.0f, 0.0f, 4.0f);  // about 6 bounding radii away
  light.intensity = 16.0f;
  scene.lights.push_back(light);
  const Solved s = solve(scene, {0.5f, 1}, SolverMethod::southwell, 256);
  double got = 0.0, want = 0.0;
  for (std::size_t i = 0; i < s.mesh.elements.size(); ++i) {
    const glm::vec3 to_light = light.position - s.mesh.elements[i].center;
    const double r = glm::length(to_light);
    got += s.state.radiosity[i].x;
    want += 0.5 * 16.0 * (to_light.z / r) / (r * r);
  }
  EXPECT_NEAR(got / want, 1.0, 0.02);
}

TEST_F(HemicubeTest, APatchWhoseUncoveredCentroidLiesUnderABoxStillShootsItsLight) {
  // A closed unit box whose floor is one patch of 3 × 3 elements, a block standing on the
  // floor's middle: the centre element is covered, the eight around it are not (the block
  // covers at most 40 % of each), and their centroid, the patch's middle, lies under the
  // block. From there the hemicube saw the block's inside and the floor's light was lost; from
  // the nearest uncovered element's centre it reaches the room.
  Scene scene;
  const int white = testing::add_material(&scene, glm::vec3(0.5f));
  testing::add_closed_box(&scene, white, 1.0f);
  scene.surfaces.push_back(make_box("block", white, {0.2f, 0.0f, 0.2f}, {0.8f, 0.3f, 0.8f}));
  RadiosityMesh mesh = build_radiosity_mesh(scene, {1.0f, 3});
  const auto rays = build_embree_ray_queries(scene);
  mark_covered_elements(&mesh, *rays, 1.0f);
  int floor = -1;
  for (std::size_t p = 0; p < mesh.patches.size(); ++p)
    if (scene.surfaces[mesh.patches[p].surface].name == "floor") floor = static_cast<int>(p);
  ASSERT_GE(floor, 0);
  const Patch& patch = mesh.patches[floor];
  ASSERT_EQ(patch.element_count, 9u);
  int covered = 0;
  for (std::uint32_t i = patch.first_element; i < patch.first_element + 9; ++i)
    covered += mesh.elements[i].covered ? 1 : 0;
  ASSERT_EQ(covered, 1) << "the block no longer covers the centre element alone";
  auto ff = make_hemicube_form_factors(mesh, HemicubeParams{256, false, 1.0f});
  // Delivered over the uncovered area: the block's sides and the walls take it all but what
  // the hemicube's covered-area accounting keeps (the patch shoots over its whole area).
  EXPECT_GT(testing::delivered_share(mesh, *ff, floor), 0.5);
}

}  // namespace
}  // namespace radlab
