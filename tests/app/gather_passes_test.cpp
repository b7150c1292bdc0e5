// The vertex gather's further passes (--gather-passes): each gathers the indirect light again
// over the last pass's vertex totals, so an error in the solve's element values reaches the
// vertices one more bounce away, shrunk by ρ.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <string>

#include "app/pipeline/radiosity_field.h"
#include "app/pipeline/radiosity_pipeline.h"
#include "radiosity/radiosity_result.h"
#include "radiosity/radiosity_test_scenes.h"
#include "scene/procedural/procedural_scenes.h"

namespace radlab {
namespace {

using testing::add_material;
using testing::add_quad;
using testing::partitioned_box;

// The vertex gather over the solve, without the noise filter (16 light samples).
GatheredVertices gather_unfiltered(const Scene& scene, const RadiosityOptions& options,
                                   const RadiosityOutcome& solved, int rays, int passes) {
  VertexGatherParams params;
  params.gather_rays = rays;
  params.light_samples = 16;
  params.filter = false;
  return gather_vertices(scene, solved.mesh, solved.shown, element_indirect(scene, options, solved),
                         params, passes);
}

// The furnace: a closed unit cube whose six faces, facing in, each emit L_e = 1 and reflect
// ρ = 1/2. Every point's radiance is L_e / (1 − ρ) = 2, whatever the mesh.
Scene furnace_cube() {
  Scene scene;
  const int m = add_material(&scene, glm::vec3(0.5f), glm::vec3(1.0f));
  add_quad(&scene, "floor", m, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0});
  add_quad(&scene, "ceiling", m, {0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1});
  add_quad(&scene, "wall_y0", m, {0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0});
  add_quad(&scene, "wall_y1", m, {0, 1, 0}, {1, 1, 0}, {1, 1, 1}, {0, 1, 1});
  add_quad(&scene, "wall_x0", m, {0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1});
  add_quad(&scene, "wall_x1", m, {1, 0, 0}, {1, 0, 1}, {1, 1, 1}, {1, 1, 0});
  return scene;
}

// The furnace's solve stopped after two shots (no ambient term): element values far too dark.
RadiosityOptions two_shot_furnace_options() {
  RadiosityOptions options;
  options.form_factors = FormFactorMethod::raycast;
  options.meshing.patch_size = 0.5f;
  options.meshing.elements_per_patch = 2;
  options.stop.max_steps = 2;
  options.ambient = false;
  return options;
}

// Mean |L − 2| over the vertices.
double mean_error_from_two(const GatheredVertices& g) {
  double sum = 0.0;
  for (const glm::vec3& l : g.total) sum += std::abs(l.x - 2.0);
  return sum / static_cast<double>(g.total.size());
}

// Mean |L − 2| over the gathered vertices after `passes` passes, over the two-shot solve.
double furnace_vertex_error(int passes, std::size_t* gathered = nullptr) {
  const Scene scene = furnace_cube();
  const RadiosityOptions options = two_shot_furnace_options();
  const RadiosityOutcome solved = solve_radiosity(scene, options, std::chrono::steady_clock::now());
  const GatheredVertices g = gather_unfiltered(scene, options, solved, 1024, passes);
  EXPECT_EQ(g.passes, passes);
  if (gathered) *gathered = g.gathered;
  // Nothing is ever brighter than the answer: every pass only adds light that is there.
  for (const glm::vec3& l : g.total) EXPECT_LT(l.x, 2.0 + 0.05);
  return mean_error_from_two(g);
}

TEST(GatherPasses, EachPassShrinksTheSolvesErrorByRho) {
  std::size_t gathered = 0;
  const double one = furnace_vertex_error(1, &gathered);
  EXPECT_EQ(gathered, 6u * 25u);  // every vertex of the six 5 × 5 grids
  const double two = furnace_vertex_error(2);
  const double three = furnace_vertex_error(3);
  // Two shots are the emitters' own first shot: the solve's indirect part is still 0, where
  // it should be ρ(L − L_e) = 1/2. Pass 1 has the direct light (ρ·L_e = 1/2) exactly and,
  // where its rays land, the direct light but not that 1/2, so it misses ρ × 1/2; each pass
  // after it reads the last one's totals and misses ρ times less: 1/4, 1/8, 1/16 (the
  // furnace's hemisphere is all emitter, so the shadow rays carry no noise here).
  EXPECT_NEAR(one, 0.25, 0.01);
  EXPECT_NEAR(two, 0.125, 0.01);
  EXPECT_NEAR(three, 0.0625, 0.01);
}

// testing::partitioned_box on 0.25 m elements, ray-cast.
RadiosityOptions partitioned_box_options() {
  RadiosityOptions options;
  options.form_factors = FormFactorMethod::raycast;
  options.meshing.patch_size = 0.25f;
  options.meshing.elements_per_patch = 1;
  return options;
}

// Mean total radiance over the vertices of the dark room (x ≥ 0.5), which no light reaches:
// whatever is there came under the partition.
double dark_room_radiance(int passes) {
  const Scene scene = partitioned_box();
  const RadiosityOptions options = partitioned_box_options();
  const RadiosityOutcome solved = solve_radiosity(scene, options, std::chrono::steady_clock::now());
  const GatheredVertices g = gather_unfiltered(scene, options, solved, 512, passes);
  double sum = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < g.total.size(); ++i) {
    if (solved.mesh.positions[i].x < 0.5f) continue;
    sum += g.total[i].x;
    ++count;
  }
  EXPECT_GT(count, 0);
  return sum / std::max(count, 1);
}

// The furnace's solve of two shots, gathered under a budget (as render --time-limit does)
// with one pass planned and up to `most_passes`, from 16 rays up to `most_rays` where the
// budget's pilot finds time for them.
GatheredVertices furnace_under_budget(int most_passes, int most_rays, double* error) {
  const Scene scene = furnace_cube();
  const RadiosityOptions options = two_shot_furnace_options();
  const RadiosityOutcome solved = solve_radiosity(scene, options, std::chrono::steady_clock::now());
  VertexGatherParams params;
  params.gather_rays = 16;
  params.most_gather_rays = most_rays;
  params.light_samples = 16;
  params.filter = false;
  params.budget_seconds = 5.0;  // far more than 150 vertices' rays take, sanitized or not
  const GatheredVertices g =
      gather_vertices(scene, solved.mesh, solved.shown, element_indirect(scene, options, solved),
                      params, 1, nullptr, most_passes);
  *error = mean_error_from_two(g);
  return g;
}

TEST(GatherPasses, ASecondPassComesBackWhereTheBudgetHasRaysForBoth) {
  // The pilot finds time for the most rays, 256, in one pass: two passes of the nearest
  // square to half of them (121) take it instead, and the solve's error is halved again
  // (1/8, as two passes planned give: EachPassShrinksTheSolvesErrorByRho).
  double error = 0.0;
  const GatheredVertices two = furnace_under_budget(2, 256, &error);
  EXPECT_EQ(two.passes, 2);
  EXPECT_EQ(two.gather_rays, 121);
  EXPECT_NEAR(error, 0.125, 0.01);
  // Where 36 are found, two passes of 16 (the nearest square to 18, the fewest a pass);
  // not where that would leave a pass fewer (at most 16 in all: 9 a pass), nor where no
  // further pass was allowed.
  const GatheredVertices some = furnace_under_budget(2, 36, &error);
  EXPECT_EQ(some.passes, 2);
  EXPECT_EQ(some.gather_rays, 16);
  EXPECT_NEAR(error, 0.125, 0.01);
  const GatheredVertices few = furnace_under_budget(2, 16, &error);
  EXPECT_EQ(few.passes, 1);
  EXPECT_NEAR(error, 0.25, 0.01);
  EXPECT_EQ(furnace_under_budget(0, 256, &error).passes, 1);
  EXPECT_NEAR(error, 0.25, 0.01);
}

TEST(GatherPasses, AFurtherPassCarriesNoLightUnderAWall) {
  // The first pass's rays read the elements that straddle the partition at their solved
  // value (whatever of the lit side their samples saw); a further pass's rays read vertex
  // values, and between a lit vertex and a dark one they would bring the lit room's light
  // into the dark one. They read the element value there too: no more light than before.
  const double one = dark_room_radiance(1);
  const double two = dark_room_radiance(2);
  EXPECT_LE(two, 1.1 * one + 1e-4) << "one pass " << one << ", two " << two;
}

TEST(GatherPasses, ACurvedModelsVerticesGatherFromOutsideIt) {
  // A coarse ball (radius 0.1, 16 segments) floating in the furnace, emitting and reflecting as
  // its walls: every point's radiance is 2. Its vertices' gather points lie on the facets
  // around them, not under them: moved towards the facets' centres alone they sank 1e-4 into
  // the ball, deeper than the rays' offset, and their rays met its back faces (taken as
  // shut in: 210 of its 242 vertices).
  Scene scene = furnace_cube();
  scene.surfaces.push_back(make_uv_sphere("ball", 0, {0.5f, 0.5f, 0.5f}, 0.1f, 16));
  RadiosityOptions options;
  options.form_factors = FormFactorMethod::raycast;
  options.meshing.patch_size = 0.5f;
  options.meshing.elements_per_patch = 2;
  const RadiosityOutcome solved = solve_radiosity(scene, options, std::chrono::steady_clock::now());
  const GatheredVertices g = gather_unfiltered(scene, options, solved, 64, 1);
  EXPECT_EQ(g.gathered, solved.mesh.positions.size());
  const int ball = static_cast<int>(scene.surfaces.size()) - 1;
  std::vector<char> on_ball(solved.mesh.positions.size(), 0);
  for (const Element& e : solved.mesh.elements) {
    if (e.surface != ball) continue;
    for_each_corner(solved.mesh, e,
                    [&](std::uint32_t i, float, glm::vec3, glm::vec3) { on_ball[i] = 1; });
  }
  int ball_vertices = 0;
  for (std::size_t i = 0; i < on_ball.size(); ++i) {
    if (!on_ball[i]) continue;
    ++ball_vertices;
    EXPECT_NEAR(g.total[i].x, 2.0f, 0.1f) << i;
  }
  EXPECT_GT(ball_vertices, 100);
}

TEST(GatherPasses, APressedBooksVisibleFacesAreGatheredThoughItIsCovered) {
  // Three small books (boxes of the furnace's material) pressed together on its floor. The
  // middle one is one grouped element whose side faces, most of its area, lie against its
  // neighbours: covered, by a majority verdict, though its top, front and back show. Every
  // vertex must still read 2 where it shows: ungathered, they kept the unlit covered element's
  // value, and a final gather's rays read that wherever they landed on them.
  Scene scene = furnace_cube();
  for (int k = 0; k < 3; ++k) {
    const float x = 0.40f + 0.02f * static_cast<float>(k);
    scene.surfaces.push_back(
        make_box("book_" + std::to_string(k + 1), 0, {x, 0.45f, 0.0f}, {x + 0.02f, 0.55f, 0.15f}));
  }
  RadiosityOptions options;
  options.form_factors = FormFactorMethod::raycast;
  options.meshing.patch_size = 0.5f;
  options.meshing.elements_per_patch = 2;
  const RadiosityOutcome solved = solve_radiosity(scene, options, std::chrono::steady_clock::now());
  const int middle = static_cast<int>(scene.surfaces.size()) - 2;
  bool covered = false;
  std::vector<char> on_middle(solved.mesh.positions.size(), 0);
  for (const Element& e : solved.mesh.elements) {
    if (e.surface != middle) continue;
    covered = covered || e.covered;
    for_each_corner(solved.mesh, e, [&](std::uint32_t i, float, glm::vec3, glm::vec3 c) {
      // Its visible faces: the top (z = 0.15) and the ends (y = 0.45, 0.55).
      if (c.z > 0.149f || c.y < 0.451f || c.y > 0.549f) on_middle[i] = 1;
    });
  }
  ASSERT_TRUE(covered) << "the scene no longer makes the middle book covered";
  const GatheredVertices g = gather_unfiltered(scene, options, solved, 256, 1);
  int shown = 0;
  for (std::size_t i = 0; i < on_middle.size(); ++i) {
    if (!on_middle[i]) continue;
    ++shown;
    EXPECT_NEAR(g.total[i].x, 2.0f, 0.15f) << i;
  }
  EXPECT_GT(shown, 0);
}

}  // namespace
}  // namespace radlab
