// --sky, --sky-radiance, --sun and --sky-rays: parsed, checked, settled per scene (an unlit
// scene opens lit, with a note), and reported by `solve`.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/cli_options.h"
#include "app/radlab_process.h"
#include "app/sky_options.h"
#include "radiosity/radiosity_test_scenes.h"
#include "test_output.h"

namespace radlab {
namespace {

ParsedCommandLine parse(std::vector<const char*> args) {
  args.insert(args.begin(), "radlab");
  return parse_command_line(static_cast<int>(args.size()), args.data());
}

TEST(SkyCli, OptionsAreParsedForSolveRenderAndView) {
  const ParsedCommandLine solve =
      parse({"solve", "s.gltf", "--report", "r.json", "--sky", "overcast", "--sky-radiance", "0.5",
             "--sun", "30,45,2", "--sky-rays", "100"});
  const auto& s = std::get<SolveOptions>(solve.command);
  ASSERT_TRUE(s.sky.model.has_value());
  EXPECT_EQ(*s.sky.model, SkyModel::overcast);
  EXPECT_EQ(s.sky.zenith_radiance, 0.5f);
  EXPECT_TRUE(s.sky.sun.on);
  EXPECT_EQ(s.sky.sun.azimuth_deg, 30.0f);
  EXPECT_EQ(s.sky.sun.elevation_deg, 45.0f);
  EXPECT_EQ(s.sky.sun.irradiance, 2.0f);
  EXPECT_EQ(s.radiosity.solver.sky_rays, 100);

  const ParsedCommandLine render = parse({"render", "s.gltf", "-o", "x.png", "--sun", "-90,10"});
  const auto& r = std::get<RenderOptions>(render.command);
  EXPECT_FALSE(r.sky.model.has_value());  // the scene decides
  EXPECT_EQ(r.sky.sun.irradiance, 1.0f);
  const ParsedCommandLine view = parse({"view", "s.gltf", "--sky", "none"});
  EXPECT_EQ(*std::get<ViewOptions>(view.command).sky.model, SkyModel::none);

  for (std::vector<const char*> bad : {std::vector<const char*>{"--sky", "cloudy"},
                                       {"--sun", "10"},
                                       {"--sun", "10,95"},
                                       {"--sun", "10,-5"},
                                       {"--sun", "10,45,-1"},
                                       {"--sun", "1,2,3,4"},
                                       {"--sun", "a,b"},
                                       {"--sky-radiance", "0"},
                                       {"--sky-rays", "0"}}) {
    std::vector<const char*> args = {"solve", "s.gltf", "--report", "r.json"};
    args.insert(args.end(), bad.begin(), bad.end());
    const ParsedCommandLine p = parse(args);
    EXPECT_EQ(p.exit_code, 2) << bad[0] << " " << bad[1];
    EXPECT_TRUE(std::holds_alternative<std::monostate>(p.command)) << bad[0] << " " << bad[1];
  }
}

TEST(SkyCli, AnUnlitSceneGetsAUniformSkyAndALitOneNone) {
  Scene scene;
  const int grey = testing::add_material(&scene, glm::vec3(0.5f));
  testing::add_quad(&scene, "floor", grey, {0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0});
  std::string note;
  Sky sky = resolve_sky(scene, SkyOptions{}, &note);
  EXPECT_EQ(sky.model, SkyModel::uniform);
  EXPECT_NE(note.find("uniform sky"), std::string::npos);
  SkyOptions none;
  none.model = SkyModel::none;
  EXPECT_FALSE(resolve_sky(scene, none, &note).lights());
  EXPECT_TRUE(note.empty());

  Scene lit = scene;
  lit.lights.push_back(Light{});
  EXPECT_EQ(resolve_sky(lit, SkyOptions{}, &note).model, SkyModel::none);
  EXPECT_TRUE(note.empty());
  Scene emitting = scene;
  emitting.surfaces[0].material = testing::add_material(&emitting, glm::vec3(0.5f), glm::vec3(1));
  EXPECT_EQ(resolve_sky(emitting, SkyOptions{}, &note).model, SkyModel::none);
  SkyOptions overcast;
  overcast.model = SkyModel::overcast;
  overcast.sun.on = true;
  sky = resolve_sky(emitting, overcast, &note);  // asked for: lit scenes get it too
  EXPECT_EQ(sky.model, SkyModel::overcast);
  EXPECT_TRUE(sky.sun.on);
  EXPECT_TRUE(note.empty());
}

using testing::CommandRun;
using testing::run_radlab;

// Box.gltf has no emitter and no light: solve (with the default hemicubes) lights it with the
// uniform sky, says so on stdout, and reports the sky and the power it brought (all of the
// emitted power).
TEST(SkyCli, SolveOpensAnUnlitFileLitAndReportsTheSky) {
  const auto dir = testing::fresh_output_dir();
  const auto report = dir / "r.json";
  const CommandRun run = run_radlab("solve " RADLAB_TEST_DATA_DIR "/Box.gltf --report " +
                                    report.string() + " --sun 0,60,2");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("note: "), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("lit by a uniform sky"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("no emitter; the radiosity is black"), std::string::npos);
  std::ifstream in(report);
  const nlohmann::json r = nlohmann::json::parse(in);
  EXPECT_EQ(r["sky"]["model"], "uniform");
  EXPECT_NEAR(r["sky"]["zenith_radiance"].get<double>(), std::numbers::inv_pi, 1e-6);
  EXPECT_EQ(r["sky"]["rays"], 64);
  EXPECT_EQ(r["sky"]["sun"]["elevation_deg"], 60.0);
  EXPECT_EQ(r["sky"]["sun"]["irradiance"], 2.0);
  const double sky_power = r["power"]["sky"][0].get<double>();
  EXPECT_GT(sky_power, 0.0);
  EXPECT_NEAR(r["power"]["emitted"][0].get<double>(), sky_power, 1e-9 * sky_power);
  const double balance = r["power"]["absorbed"][0].get<double>() +
                         r["power"]["escaped"][0].get<double>() +
                         r["power"]["unshot"][0].get<double>();
  EXPECT_NEAR(balance / sky_power, 1.0, 1e-6);
}

}  // namespace
}  // namespace radlab
