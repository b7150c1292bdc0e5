// The viewer's frame logic without a window: which option changes re-solve how much, edit and
// continue, the step comparison strip, and which events the panels take.

#include <gtest/gtest.h>

#include <cmath>

#include "app/viewer/progressive_session.h"
#include "app/viewer/solve_invalidation.h"
#include "app/viewer/step_comparison.h"
#include "app/viewer/viewer_controls.h"
#include "core/error.h"
#include "scene/gltf/gltf_loader.h"

namespace radlab {
namespace {

Scene load_asset(const char* name) {
  std::vector<std::string> warnings;
  return load_gltf(std::string(RADLAB_ASSETS_DIR "/") + name, &warnings);
}

// Analytic (unoccluded, exact polygon) form factors keep these tests fast and free of GL.
RadiosityOptions analytic_options(SolverMethod method = SolverMethod::southwell) {
  RadiosityOptions o;
  o.form_factors = FormFactorMethod::analytic;
  o.solver.method = method;
  o.stop.tolerance = 1e-9;
  return o;
}

void run_to_convergence(ProgressiveSession* session) {
  for (int i = 0; i < 100000 && !session->converged(); ++i) session->advance(1.0, 1000);
  ASSERT_TRUE(session->converged());
}

// Largest difference of the per-surface mean radiosity, relative to the largest radiosity.
double table_difference(const std::vector<SurfaceRadiosity>& a,
                        const std::vector<SurfaceRadiosity>& b) {
  double largest = 0.0, diff = 0.0;
  for (std::size_t s = 0; s < a.size(); ++s) {
    for (int c = 0; c < 3; ++c) {
      largest = std::max(largest, std::abs(b[s].radiosity[c]));
      diff = std::max(diff, std::abs(a[s].radiosity[c] - b[s].radiosity[c]));
    }
  }
  return diff / largest;
}

TEST(SolveInvalidation, EachOptionInvalidatesAsMuchAsItMust) {
  const RadiosityOptions base;
  RadiosityOptions o = base;
  EXPECT_EQ(invalidation_between(base, o), Invalidation::none);
  o.stop.tolerance = 0.5;
  EXPECT_EQ(invalidation_between(base, o), Invalidation::none);
  o = base;
  o.ambient = !base.ambient;
  EXPECT_EQ(invalidation_between(base, o), Invalidation::recolor);
  o = base;
  o.solver.method = SolverMethod::gauss_seidel;
  EXPECT_EQ(invalidation_between(base, o), Invalidation::restart);
  o = base;
  o.solver.overshooting = true;
  EXPECT_EQ(invalidation_between(base, o), Invalidation::restart);
  o = base;
  o.hemicube_resolution = 128;
  EXPECT_EQ(invalidation_between(base, o), Invalidation::form_factors);
  o = base;
  o.form_factors = FormFactorMethod::raycast;
  EXPECT_EQ(invalidation_between(base, o), Invalidation::form_factors);
  o = base;
  o.meshing.elements_per_patch = 3;
  EXPECT_EQ(invalidation_between(base, o), Invalidation::remesh);
  o = base;
  o.meshing.patch_size = 0.1f;
  o.solver.method = SolverMethod::jacobi;  // the costliest change wins
  EXPECT_EQ(invalidation_between(base, o), Invalidation::remesh);
}

TEST(ProgressiveSessionOptions, RedoesOnlyWhatTheChangeInvalidates) {
  const Scene scene = load_asset("cornell_box.gltf");
  ProgressiveSession session(scene, analytic_options());
  session.advance(10.0, 20);
  const std::size_t elements = session.element_count();
  const std::vector<glm::vec3> shown = session.vertex_radiance();

  RadiosityOptions o = session.options();
  o.ambient = !o.ambient;
  EXPECT_EQ(session.apply_options(o), Invalidation::recolor);
  EXPECT_EQ(session.steps(), 20) << "a display-side change keeps the solution";
  EXPECT_NE(session.vertex_radiance(), shown);

  o.solver.method = SolverMethod::gauss_seidel;
  EXPECT_EQ(session.apply_options(o), Invalidation::restart);
  EXPECT_EQ(session.steps(), 0);
  EXPECT_FALSE(session.shooting());
  EXPECT_EQ(session.element_count(), elements);

  o.meshing.elements_per_patch = 3;
  EXPECT_EQ(session.apply_options(o), Invalidation::remesh);
  EXPECT_GT(session.element_count(), elements);
  EXPECT_EQ(session.display_mesh().positions.size(), session.vertex_radiance().size());
}

TEST(ProgressiveSessionOptions, ARefusedRemeshLeavesTheSessionAsItWas) {
  const Scene scene = load_asset("cornell_box.gltf");
  ProgressiveSession session(scene, analytic_options());
  session.advance(10.0, 5);
  const std::size_t elements = session.element_count();
  RadiosityOptions o = session.options();
  o.meshing.patch_size = 1e-4f;  // billions of elements
  EXPECT_THROW(session.apply_options(o), Error);
  EXPECT_EQ(session.element_count(), elements);
  EXPECT_EQ(session.steps(), 5);
  session.advance(10.0, 5);
  EXPECT_EQ(session.steps(), 10) << "it still runs";
}

// Edit and continue must land where a fresh solve of the edited scene lands, for a brighter
// and a darker change (negative unshot power), and sooner than starting over.
class EditAndContinue : public ::testing::TestWithParam<SolverMethod> {};

TEST_P(EditAndContinue, ContinuingReachesTheFreshSolutionOfTheEditedScene) {
  const Scene scene = load_asset("cornell_box.gltf");
  RadiosityOptions o = analytic_options(GetParam());
  o.stop.tolerance = GetParam() == SolverMethod::southwell ? 1e-9 : 1e-7;
  ProgressiveSession edited(scene, o);
  run_to_convergence(&edited);
  const int floor = 1, light = 0;
  ASSERT_EQ(edited.surface_table()[floor].name.find("floor"), 0u);
  ASSERT_GT(edited.surface_material(light).emission.x, 0.0f);

  // Brighter floor (more interreflection), dimmer light (light to take back).
  SurfaceEdit floor_edit = edited.surface_material(floor);
  floor_edit.reflectance = glm::vec3(0.2f, 0.9f, 0.3f);
  SurfaceEdit light_edit = edited.surface_material(light);
  light_edit.emission *= 0.5f;
  const int steps_before = edited.steps();
  edited.edit_surface(floor, floor_edit);
  edited.edit_surface(light, light_edit);
  EXPECT_FALSE(edited.converged()) << "the edit left work to do";
  run_to_convergence(&edited);
  const int continued_steps = edited.steps() - steps_before;  // about as many: half the light
                                                              // is taken back everywhere

  ProgressiveSession fresh(scene, o);
  fresh.edit_surface(floor, floor_edit);
  fresh.edit_surface(light, light_edit);
  fresh.reset();
  run_to_convergence(&fresh);
  EXPECT_LT(table_difference(edited.surface_table(), fresh.surface_table()), 1e-5);
  EXPECT_NEAR(edited.surface_table()[floor].reflectance.y, 0.9, 1e-6);
  EXPECT_GT(continued_steps, 0);
}

TEST(EditAndContinueCost, ASmallEditCostsFewShotsWhereStartingOverCostsThemAll) {
  const Scene scene = load_asset("cornell_box.gltf");
  RadiosityOptions o = analytic_options();
  o.stop.tolerance = 1e-3;  // the viewer's default
  ProgressiveSession session(scene, o);
  run_to_convergence(&session);
  const int red_wall = 5;
  SurfaceEdit edit = session.surface_material(red_wall);
  edit.reflectance *= 0.9f;
  const int before = session.steps();
  session.edit_surface(red_wall, edit);
  run_to_convergence(&session);
  const int continued = session.steps() - before;
  session.reset();
  run_to_convergence(&session);
  EXPECT_LT(continued * 2, session.steps())
      << continued << " shots to continue, " << session.steps() << " to start over";
}

INSTANTIATE_TEST_SUITE_P(Solvers, EditAndContinue,
                         ::testing::Values(SolverMethod::southwell, SolverMethod::gauss_seidel,
                                           SolverMethod::jacobi));

TEST(ProgressiveSessionEdits, SurviveARemesh) {
  const Scene scene = load_asset("cornell_box.gltf");
  ProgressiveSession session(scene, analytic_options());
  SurfaceEdit edit = session.surface_material(2);
  edit.reflectance = glm::vec3(0.1f);
  session.edit_surface(2, edit);
  RadiosityOptions o = session.options();
  o.meshing.elements_per_patch = 1;
  ASSERT_EQ(session.apply_options(o), Invalidation::remesh);
  EXPECT_EQ(session.surface_material(2).reflectance, glm::vec3(0.1f));
}

TEST(ProgressiveSessionHistory, RecordsEveryAdvanceAgainstStepsAndTime) {
  const Scene scene = load_asset("cornell_box.gltf");
  ProgressiveSession session(scene, analytic_options());
  ASSERT_EQ(session.history().size(), 1u);
  EXPECT_DOUBLE_EQ(session.history()[0].value, session.unshot_fraction());
  for (int i = 0; i < 10; ++i) session.advance(10.0, 3);
  ASSERT_EQ(session.history().size(), 11u);
  for (std::size_t i = 1; i < session.history().size(); ++i) {
    EXPECT_EQ(session.history()[i].steps, 3 * static_cast<int>(i));
    EXPECT_GE(session.history()[i].seconds, session.history()[i - 1].seconds);
  }
  EXPECT_LT(session.history().back().value, session.history().front().value);
  session.reset();
  EXPECT_EQ(session.history().size(), 1u);
}

TEST(ProgressiveSessionFalseColor, BrightestWhereTheUnshotPowerIs) {
  const Scene scene = load_asset("cornell_box.gltf");
  ProgressiveSession session(scene, analytic_options());
  // Before any shot, all the unshot power is on the light: its vertices get the top colour.
  const std::vector<glm::vec3> colors = session.unshot_false_color();
  const RadiosityMesh& mesh = session.mesh();
  glm::vec3 light_color(0.0f), floor_color(0.0f);
  for (const Element& e : mesh.elements) {
    if (e.surface == 0) light_color = colors[e.vertices[0]];
    if (e.surface == 1 && !e.covered) floor_color = colors[e.vertices[0]];
  }
  EXPECT_GT(light_color.x, 0.9f);
  EXPECT_LT(floor_color.x, 0.1f);
  for (const glm::vec3& c : colors) {
    EXPECT_GE(c.x, 0.0f);
    EXPECT_LE(c.x, 1.0f);
  }
}

// The viewer's "final gather at the vertices": computed once per solution and kept, it puts
// the blocks' shadows on the floor (traced) even where the solution has none (analytic form
// factors see through the blocks), and an edit of the floor's ρ redoes it.
TEST(ProgressiveSessionGather, TracesTheShadowsOnceASolutionAndRedoesThemAfterAnEdit) {
  const Scene scene = load_asset("cornell_box.gltf");
  RadiosityOptions o = analytic_options();
  o.stop.tolerance = 1e-3;
  ProgressiveSession session(scene, o);
  run_to_convergence(&session);
  const std::vector<glm::vec3> averaged = session.vertex_radiance();
  const std::vector<glm::vec3>* first = &session.gathered_vertex_radiance(32);
  const std::vector<glm::vec3> gathered = *first;
  ASSERT_EQ(gathered.size(), averaged.size());
  EXPECT_EQ(&session.gathered_vertex_radiance(32), first);  // kept, not redone
  EXPECT_EQ(session.gathered_vertex_radiance(32), gathered);
  const RadiosityMesh& mesh = session.mesh();
  const int floor = 1;
  int shadowed = 0;
  for (const Element& e : mesh.elements) {
    if (e.surface != floor || e.covered) continue;
    for (int v = 0; v < e.vertex_count; ++v) {
      const std::uint32_t i = e.vertices[v];
      if (gathered[i].x < 0.7f * averaged[i].x) ++shadowed;
    }
  }
  EXPECT_GT(shadowed, 10);
  // What the window's per-pixel direct light needs comes with it: the light's quad, and a
  // visible share below 1 at the floor's shadowed vertices.
  const GatheredVertices& whole = session.gathered(32);
  EXPECT_EQ(&whole.total, first);
  EXPECT_EQ(whole.lights.size(), 1u);
  ASSERT_EQ(whole.area_weight.size(), gathered.size());
  ASSERT_EQ(whole.area_direct.size(), gathered.size());
  int partly_hidden = 0;
  for (const Element& e : mesh.elements) {
    if (e.surface != floor || e.covered) continue;
    for (int v = 0; v < e.vertex_count; ++v) {
      const std::uint32_t i = e.vertices[v];
      if (whole.area_direct[i].x < 0.7f * averaged[i].x) {
        const float rho_over_pi = mesh.surface_reflectance[floor].x / 3.14159265f;
        partly_hidden += whole.area_weight[i].x < 0.99f * rho_over_pi;
      }
    }
  }
  EXPECT_GT(partly_hidden, 10);

  SurfaceEdit darker = session.surface_material(floor);
  darker.reflectance *= 0.5f;
  session.edit_surface(floor, darker);
  const std::vector<glm::vec3>& again = session.gathered_vertex_radiance(32);
  double before = 0.0, after = 0.0;
  for (const Element& e : mesh.elements) {
    if (e.surface != floor || e.covered) continue;
    before += gathered[e.vertices[0]].x;
    after += again[e.vertices[0]].x;
  }
  // Direct light halves with ρ; the indirect part a little more (the floor lights itself less).
  EXPECT_LT(after, 0.52 * before);
  EXPECT_GT(after, 0.40 * before);
}

TEST(StepComparisonTest, GaussSeidelLightsARowAStepWhileShootingLightsTheRoom) {
  const Scene scene = load_asset("cornell_box.gltf");
  ProgressiveSession session(scene, analytic_options());
  StepComparison strip(session.mesh(), session.form_factors(), false, {1, 2, 24});
  while (!strip.advance(1.0)) {
  }
  ASSERT_EQ(strip.snapshots().size(), 6u);
  EXPECT_DOUBLE_EQ(strip.progress(), 1.0);
  const std::vector<int> expected_steps = {1, 2, 24, 1, 2, 24};
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(strip.snapshots()[i].steps, expected_steps[i]);
    EXPECT_EQ(strip.snapshots()[i].method, i < 3 ? "Southwell" : "Gauss-Seidel");
  }
  // Lit vertices (any channel above a thousandth of the light's radiance) after one step.
  auto lit_share = [](const std::vector<glm::vec3>& v) {
    std::size_t lit = 0;
    for (const glm::vec3& c : v) lit += (c.x + c.y + c.z) > 1e-3f ? 1 : 0;
    return static_cast<double>(lit) / v.size();
  };
  const double shooting = lit_share(strip.snapshots()[0].vertex_radiance);
  const double gathering = lit_share(strip.snapshots()[3].vertex_radiance);
  EXPECT_GT(shooting, 0.5) << "one shot from the light reaches most of the room";
  EXPECT_LT(gathering, 0.1) << "one gathered row lights one patch (and the light)";
  EXPECT_LT(strip.snapshots()[2].unshot_fraction, strip.snapshots()[0].unshot_fraction);
}

TEST(GuiEvents, PanelsTakePressesAndKeysOnlyWhenTheyAskForThem) {
  InputEvent press;
  press.type = InputEvent::Type::mouse_button;
  press.pressed = true;
  InputEvent release = press;
  release.pressed = false;
  InputEvent key;
  key.type = InputEvent::Type::key;
  InputEvent move;
  move.type = InputEvent::Type::mouse_move;
  InputEvent scroll;
  scroll.type = InputEvent::Type::scroll;
  EXPECT_TRUE(gui_takes_event(press, true, false));
  EXPECT_FALSE(gui_takes_event(press, false, true));
  EXPECT_FALSE(gui_takes_event(release, true, true)) << "a drag always ends";
  EXPECT_FALSE(gui_takes_event(move, true, true));
  EXPECT_TRUE(gui_takes_event(scroll, true, false));
  EXPECT_TRUE(gui_takes_event(key, false, true));
  EXPECT_FALSE(gui_takes_event(key, true, false));

  ViewerControls controls;
  key.key = InputEvent::key_tab;
  key.pressed = true;
  handle_input(&controls, key, 100);
  EXPECT_TRUE(controls.toggle_panels);
}

}  // namespace
}  // namespace radlab
