// The viewer's frame logic without a window: budgeted stepping, pause, single steps, reset.

#include "app/viewer/progressive_session.h"

#include <gtest/gtest.h>

#include "radiosity/radiosity_test_scenes.h"
#include "radiosity/solvers/solve_run.h"
#include "scene/gltf/gltf_loader.h"

namespace radlab {
namespace {

class ProgressiveSessionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::vector<std::string> warnings;
    scene_ = load_gltf(RADLAB_ASSETS_DIR "/cornell_box.gltf", &warnings);
  }
  Scene scene_;
};

TEST_F(ProgressiveSessionTest, AdvanceStopsAtItsBudgetAndEventuallyConverges) {
  ProgressiveSession session(scene_, RadiosityOptions{});
  EXPECT_EQ(session.steps(), 0);
  // A zero budget still makes progress: one step a frame at least.
  EXPECT_EQ(session.advance(0.0), 1);
  EXPECT_EQ(session.advance(0.0, 5), 1);
  EXPECT_EQ(session.advance(10.0, 5), 5);
  EXPECT_EQ(session.steps(), 7);
  const double early = session.unshot_fraction();
  int frames = 0;
  while (!session.converged() && frames < 100000) {
    session.advance(0.005);
    ++frames;
  }
  EXPECT_TRUE(session.converged());
  EXPECT_LT(session.unshot_fraction(), early);
  EXPECT_LE(session.unshot_fraction(), 1e-3);
  EXPECT_EQ(session.advance(1.0), 0) << "nothing left to do once converged";
}

TEST_F(ProgressiveSessionTest, PauseStepAndReset) {
  ProgressiveSession session(scene_, RadiosityOptions{});
  session.set_running(false);
  EXPECT_EQ(session.advance(1.0), 0);
  session.step_once();
  EXPECT_EQ(session.steps(), 1);
  const std::vector<glm::vec3> after_one = session.vertex_radiance();
  session.set_running(true);
  session.advance(10.0, 50);
  EXPECT_NE(session.vertex_radiance(), after_one);
  session.reset();
  EXPECT_EQ(session.steps(), 0);
  EXPECT_EQ(session.display_mesh().colors.size(), after_one.size());
}

// The viewer's Sky and sun panel: the scene's sky changes, and the restarted solve is lit by it.
// Unoccluded analytic factors sum past 1 among stacked shelves: the unshot light grows at
// every shot. The session stops stepping once it has passed twice the emitted (and a headless
// `view --until-converged` stops waiting), where it used to run for ever.
TEST(ProgressiveSessionDiverging, StopsSteppingOnceTheUnshotLightPassesTwiceTheEmitted) {
  RadiosityOptions options;
  options.form_factors = FormFactorMethod::analytic;
  options.meshing.patch_size = 0.25f;
  options.meshing.elements_per_patch = 1;
  ProgressiveSession session(testing::stacked_shelves(), options);
  int frames = 0;
  while (!session.diverged() && frames < 1000) {
    session.advance(0.01);
    ++frames;
  }
  EXPECT_TRUE(session.diverged());
  EXPECT_FALSE(session.converged());
  EXPECT_GT(session.unshot_fraction(), kDivergedUnshotFraction);
  const int steps = session.steps();
  EXPECT_EQ(session.advance(1.0), 0);
  EXPECT_EQ(session.steps(), steps);
}

TEST(ProgressiveSessionSky, AResetSolvesUnderTheSceneSkyAsItIsNow) {
  Scene scene;
  const int grey = testing::add_material(&scene, glm::vec3(0.5f));
  testing::add_quad(&scene, "floor", grey, {0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0});
  RadiosityOptions options;
  options.form_factors = FormFactorMethod::raycast;
  options.ambient = false;  // B as solved, however far the shots are
  ProgressiveSession session(scene, options);
  session.advance(1.0, 10);
  EXPECT_EQ(session.surface_table()[0].radiosity.x, 0.0);
  scene.sky.model = SkyModel::uniform;
  scene.sky.sun = Sun{true, 0.0f, 30.0f, 2.0f};
  EXPECT_EQ(session.lighting().sky, scene.sky);
  session.reset();
  session.advance(1.0, 10);
  // ρ (π L + E_sun cos 60°) with the default L = 1/π: 0.5 × (1 + 1).
  EXPECT_NEAR(session.surface_table()[0].radiosity.x, 1.0, 1e-5);
}

}  // namespace
}  // namespace radlab
