// The vertex gather's noise filter: it removes noise from the gather's correction to the
// element solution, keeps a consistent correction exactly, and never mixes surfaces.
#include "radiosity/gather_filter.h"

#include <cmath>
#include <cstdint>
#include <random>

#include <gtest/gtest.h>

#include "radiosity/meshing/radiosity_mesh.h"
#include "radiosity_test_scenes.h"
#include "scene/procedural/procedural_scenes.h"

namespace radlab {
namespace {

using testing::add_material;
using testing::add_quad;

// A 1 m floor meshed into 20 × 20 elements and a wall standing on its edge.
RadiosityMesh floor_and_wall() {
  Scene scene;
  const int grey = add_material(&scene, glm::vec3(0.5f));
  add_quad(&scene, "floor", grey, {0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0});
  add_quad(&scene, "wall", grey, {0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1});
  return build_radiosity_mesh(scene, {0.1f, 2});
}

std::vector<std::uint32_t> all_vertices(const RadiosityMesh& mesh) {
  std::vector<std::uint32_t> v(mesh.positions.size());
  for (std::uint32_t i = 0; i < v.size(); ++i) v[i] = i;
  return v;
}

double spread(const std::vector<glm::vec3>& values, const std::vector<glm::vec3>& around) {
  double sum = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double d = values[i].x - around[i].x;
    sum += d * d;
  }
  return std::sqrt(sum / values.size());
}

TEST(GatherFilter, NoiseAroundTheGuideShrinks) {
  const RadiosityMesh mesh = floor_and_wall();
  const std::vector<glm::vec3> guide(mesh.positions.size(), glm::vec3(1.0f));
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0.0f, 0.2f);
  std::vector<glm::vec3> gathered(guide.size());
  for (glm::vec3& g : gathered) g = glm::vec3(1.0f + noise(rng));
  const double before = spread(gathered, guide);
  filter_gathered_indirect(mesh, all_vertices(mesh), guide, &gathered);
  // Each vertex averages about a dozen neighbours: the noise falls by more than half.
  EXPECT_LT(spread(gathered, guide), 0.5 * before);
}

// With each value's noise known (GatherFilterParams::noise), a step in the correction ten
// times the noise (a floor darkening towards what stands on it) stays a step, where the plain
// filter spreads it over its radius; the noise on either side still shrinks, by more.
TEST(GatherFilter, KnownNoiseKeepsAStepTheRaysResolvedAndStillShrinksTheNoise) {
  const RadiosityMesh mesh = floor_and_wall();
  const std::vector<glm::vec3> guide(mesh.positions.size(), glm::vec3(1.0f));
  std::vector<glm::vec3> truth(guide.size()), gathered(guide.size());
  std::mt19937 rng(11);
  constexpr float kNoise = 0.02f;
  std::normal_distribution<float> noise(0.0f, kNoise);
  for (std::size_t i = 0; i < gathered.size(); ++i) {
    truth[i] = glm::vec3(mesh.positions[i].x < 0.5f - 1e-6f ? 1.2f : 1.0f);
    gathered[i] = truth[i] + glm::vec3(noise(rng));
  }
  const std::vector<float> sigma(guide.size(), kNoise);
  GatherFilterParams bilateral;
  bilateral.noise = &sigma;
  bilateral.radius_in_elements = kBilateralRadiusInElements;
  std::vector<glm::vec3> plain = gathered, kept = gathered;
  filter_gathered_indirect(mesh, all_vertices(mesh), guide, &plain);
  filter_gathered_indirect(mesh, all_vertices(mesh), guide, &kept, bilateral);
  // Over the floor, and over its vertices within 10 cm of the step.
  auto floor_error = [&](const std::vector<glm::vec3>& values, float within) {
    double sum = 0.0;
    int count = 0;
    for (std::size_t i = 0; i < values.size(); ++i) {
      const glm::vec3 p = mesh.positions[i];
      if (p.y != 0.0f || std::fabs(p.x - 0.5f) > within) continue;
      const double d = values[i].x - truth[i].x;
      sum += d * d;
      ++count;
    }
    return std::sqrt(sum / count);
  };
  // (0.020 unfiltered, 0.006 and 0.008 with the noise known, 0.019 and 0.047 without.)
  EXPECT_LT(floor_error(kept, 1.0f), 0.5 * floor_error(gathered, 1.0f));
  EXPECT_LT(floor_error(kept, 0.1f), 0.5 * floor_error(gathered, 0.1f));
  // The plain filter's blur of the step costs it far more there than all the noise it removed.
  EXPECT_GT(floor_error(plain, 0.1f), 2.0 * floor_error(gathered, 0.1f));
}

// A strip of covered elements across the floor (the foot of a partition, cut into the mesh
// by radiosity/meshing/contact_cuts.h) parts it into two rooms: one room's correction never
// reaches the other's vertices, however near.
TEST(GatherFilter, NeverMixesTheTwoSidesOfACoveredStrip) {
  RadiosityMesh mesh = floor_and_wall();
  for (Element& e : mesh.elements)
    if (e.surface == 0 && e.center.x > 0.5f && e.center.x < 0.55f) e.covered = true;
  const std::vector<glm::vec3> guide(mesh.positions.size(), glm::vec3(1.0f));
  std::vector<glm::vec3> gathered(guide.size());
  for (std::size_t i = 0; i < gathered.size(); ++i)
    gathered[i] = glm::vec3(mesh.positions[i].x <= 0.5f + 1e-6f ? 2.0f : 1.0f);
  filter_gathered_indirect(mesh, all_vertices(mesh), guide, &gathered);
  for (std::size_t i = 0; i < gathered.size(); ++i) {
    const glm::vec3 p = mesh.positions[i];
    if (p.y != 0.0f) continue;  // the floor's
    if (p.x >= 0.55f - 1e-6f) EXPECT_FLOAT_EQ(gathered[i].x, 1.0f) << p.x;
    if (p.x <= 0.5f + 1e-6f && p.x > 0.0f) EXPECT_FLOAT_EQ(gathered[i].x, 2.0f) << p.x;
  }
}

// A model's vertices are spaced by its triangles, not by the elements that group them: the
// filter reaches three of its triangles' sizes around a vertex of the sphere (its triangles
// about 1.6 cm across, its grouped elements 10 cm), so a correction at one vertex leaves every
// vertex 10 cm away as it was.
TEST(GatherFilter, AModelsVerticesReachAsFarAsTheirTrianglesNotTheirGroups) {
  const Scene scene = make_sphere_box(96);
  const RadiosityMesh mesh = build_radiosity_mesh(scene, {0.2f, 2});
  std::uint32_t middle = 0;
  bool found = false;
  for (const Element& e : mesh.elements) {
    if (!e.is_grouped()) continue;
    middle = mesh.grouped_triangles[e.first_triangle].x;
    found = true;
    break;
  }
  ASSERT_TRUE(found);
  const std::vector<glm::vec3> guide(mesh.positions.size(), glm::vec3(0.0f));
  std::vector<glm::vec3> gathered(guide.size(), glm::vec3(0.0f));
  gathered[middle] = glm::vec3(1.0f);
  filter_gathered_indirect(mesh, all_vertices(mesh), guide, &gathered);
  int far = 0;
  for (std::size_t i = 0; i < gathered.size(); ++i) {
    if (glm::length(mesh.positions[i] - mesh.positions[middle]) < 0.1f) continue;
    ++far;
    EXPECT_EQ(gathered[i].x, 0.0f) << i;
  }
  EXPECT_GT(far, 0);
  EXPECT_GT(gathered[middle].x, 0.0f);
}

TEST(GatherFilter, AConsistentCorrectionAndTheGuidesShapeSurviveExactly) {
  const RadiosityMesh mesh = floor_and_wall();
  // The guide varies (a gradient across the floor); the gather says 10 % more everywhere.
  std::vector<glm::vec3> guide(mesh.positions.size()), gathered(mesh.positions.size());
  for (std::size_t i = 0; i < guide.size(); ++i) {
    guide[i] = glm::vec3(0.2f + mesh.positions[i].z);
    gathered[i] = guide[i] + glm::vec3(0.1f);
  }
  const std::vector<glm::vec3> expected = gathered;
  filter_gathered_indirect(mesh, all_vertices(mesh), guide, &gathered);
  for (std::size_t i = 0; i < guide.size(); ++i) EXPECT_NEAR(gathered[i].x, expected[i].x, 1e-5f);
}

TEST(GatherFilter, SurfacesDoNotMix) {
  const RadiosityMesh mesh = floor_and_wall();
  const std::vector<glm::vec3> guide(mesh.positions.size(), glm::vec3(0.0f));
  std::vector<glm::vec3> gathered(mesh.positions.size());
  // The wall's gather found 1 more, the floor's nothing: near their shared edge neither takes
  // any of the other's (vertices are never shared between surfaces).
  int wall_vertices = 0;
  for (const Element& e : mesh.elements) {
    for_each_polygon(mesh, e, [&](std::span<const std::uint32_t> v) {
      for (std::uint32_t k : v) gathered[k] = glm::vec3(e.surface == 1 ? 1.0f : 0.0f);
    });
  }
  filter_gathered_indirect(mesh, all_vertices(mesh), guide, &gathered);
  for (const Element& e : mesh.elements) {
    for_each_polygon(mesh, e, [&](std::span<const std::uint32_t> v) {
      for (std::uint32_t k : v) {
        EXPECT_FLOAT_EQ(gathered[k].x, e.surface == 1 ? 1.0f : 0.0f);
        wall_vertices += e.surface == 1;
      }
    });
  }
  EXPECT_GT(wall_vertices, 0);
}

}  // namespace
}  // namespace radlab
