// `radlab solve` and `radlab render --mode radiosity` as scripts see them: the JSON report's
// fields (a contract), its numbers against the physics, exit codes.

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/pipeline/time_budget.h"
#include "app/radlab_process.h"
#include "core/image_error.h"
#include "core/image_io.h"
#include "radiosity/howell_view_factors.h"
#include "scene/scene_loader.h"
#include "test_output.h"

namespace radlab {
namespace {

using testing::CommandRun;
using testing::run_radlab;

nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

using testing::kCornell;
const std::string kFurnace = RADLAB_ASSETS_DIR "/furnace.gltf";

TEST(SolveCli, ReportHasEveryContractField) {
  const auto dir = testing::fresh_output_dir();
  const auto report = dir / "r.json";
  const CommandRun run = run_radlab("solve " + kCornell + " --report " + report.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json r = read_json(report);
  for (const char* key :
       {"scene", "method", "form_factors", "hemicube_res", "ambient", "patches", "elements",
        "iterations", "converged", "unshot_fraction", "time_s", "power", "surfaces", "history"}) {
    EXPECT_TRUE(r.contains(key)) << key;
  }
  EXPECT_EQ(r["method"], "southwell");
  EXPECT_EQ(r["form_factors"], "hemicube");  // the default
  EXPECT_EQ(r["hemicube_res"], 256);
  EXPECT_EQ(r["ambient"], true);
  EXPECT_TRUE(r["converged"].get<bool>());
  EXPECT_LE(r["unshot_fraction"].get<double>(), 1e-3);
  for (const char* key : {"load", "mesh", "solve", "total"})
    EXPECT_GE(r["time_s"][key].get<double>(), 0.0);
  for (const char* key : {"emitted", "absorbed", "unshot"}) EXPECT_EQ(r["power"][key].size(), 3u);
  ASSERT_EQ(r["surfaces"].size(), 8u);
  const auto& light = r["surfaces"][0];
  EXPECT_EQ(light["name"], "light");
  for (const char* key : {"area", "emission", "reflectance", "radiosity", "min", "max"}) {
    EXPECT_TRUE(light.contains(key)) << key;
  }
  // Emission is exitance: π × the glTF radiance 18.387.
  EXPECT_NEAR(light["emission"][0].get<double>(), std::numbers::pi * 18.387, 1e-3);
  ASSERT_FALSE(r["history"].empty());
  EXPECT_EQ(r["history"].back()["iteration"], r["iterations"]);
  EXPECT_NEAR(r["history"].back()["unshot_fraction"].get<double>(),
              r["unshot_fraction"].get<double>(), 1e-12);
}

// The paper lampshade (KHR_materials_diffuse_transmission): the room, lit only through the
// paper, is lit; the report's power balance closes per channel; the hierarchical solver, which
// cannot pass light through, hands the solve to Southwell and the report names the one used.
TEST(SolveCli, LampshadeBalancesItsPowerAndNamesTheMethodThatSolvedIt) {
  const auto dir = testing::fresh_output_dir();
  const auto report = dir / "lampshade.json";
  const CommandRun run =
      run_radlab("solve " RADLAB_ASSETS_DIR "/cornell_lampshade.gltf --report " + report.string() +
                 " --method hierarchical --form-factors raycast"
                 " --patch-size 0.2 --tolerance 1e-6");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("note: hierarchical radiosity does not support diffuse transmission"),
            std::string::npos)
      << run.output;
  const nlohmann::json r = read_json(report);
  EXPECT_EQ(r["method"], "southwell");
  const auto& p = r["power"];
  for (int c = 0; c < 3; ++c) {
    const double sum = p["absorbed"][c].get<double>() + p["escaped"][c].get<double>() +
                       p["unshot"][c].get<double>();
    EXPECT_NEAR(sum / p["emitted"][c].get<double>(), 1.0, 1e-9) << "channel " << c;
  }
  for (const auto& s : r["surfaces"]) {
    if (s["name"] == "floor") EXPECT_GT(s["radiosity"][0].get<double>(), 0.05);
  }
}

TEST(SolveCli, FurnaceReportsEmissionOverOneMinusReflectance) {
  // assets/furnace.gltf: ρ = 0.5, emitted radiance 1, so B = π/(1 − 0.5) everywhere.
  const auto dir = testing::fresh_output_dir();
  for (const char* method : {"southwell", "gauss-seidel", "jacobi", "direct", "hierarchical"}) {
    const auto report = dir / (std::string(method) + ".json");
    const bool hierarchical = std::string(method) == "hierarchical";
    // The hierarchical links fine enough to reach the elements (its default threshold leaves
    // the furnace 1 % dark: each curved or coarse receiver gets its links' mean).
    // A 64² hemicube: in a closed box form factors whose rows sum to one give the exact answer
    // (a 64² hemicube's do within 1e-3), and Southwell's shots take a quarter of the time.
    const CommandRun run =
        run_radlab("solve " + kFurnace + " --report " + report.string() + " --method " + method +
                   " --ambient off --tolerance 1e-6" +
                   (hierarchical ? " --hierarchical-threshold 1e-7" : " --hemicube-res 64"));
    ASSERT_EQ(run.exit_code, 0) << run.output;
    const nlohmann::json r = read_json(report);
    EXPECT_EQ(r["method"], method);
    ASSERT_EQ(r["surfaces"].size(), 6u);
    for (const auto& s : r["surfaces"]) {
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(s["radiosity"][c].get<double>() / (2.0 * std::numbers::pi), 1.0, 1e-3)
            << method << " " << s["name"];
      }
    }
    // Closed: nothing escapes, what is emitted is absorbed.
    EXPECT_NEAR(r["power"]["absorbed"][0].get<double>() / r["power"]["emitted"][0].get<double>(),
                1.0, hierarchical ? 1e-3 : 1e-5);
    EXPECT_GT(r["memory"]["peak_rss_bytes"].get<double>(), 0.0);
    if (hierarchical) {
      EXPECT_GT(r["links"].get<int>(), 0);
      EXPECT_GT(r["clusters"].get<int>(), 0);
      EXPECT_EQ(r["hierarchical"]["threshold"].get<double>(), 1e-7);
      EXPECT_EQ(r["hierarchical"]["link_rays"].get<int>(), 16);
      EXPECT_GT(r["hierarchical"]["memory_bytes"].get<double>(), 0.0);
      EXPECT_EQ(r["form_factors"], "raycast");  // its links cast their own rays
    } else {
      EXPECT_FALSE(r.contains("links"));
    }
  }
}

TEST(SolveCli, ParallelPlatesReportRhoTimesEmissionTimesFormFactor) {
  // assets/parallel_plates.gltf: unit squares one apart; Howell C-11 with X = Y = 1.
  const double f = testing::parallel_rectangles(1.0, 1.0, 1.0);
  const auto dir = testing::fresh_output_dir();
  const auto report = dir / "r.json";
  const CommandRun run = run_radlab("solve " RADLAB_ASSETS_DIR "/parallel_plates.gltf --report " +
                                    report.string() + " --ambient off --patch-size 0.125");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json r = read_json(report);
  ASSERT_EQ(r["surfaces"][0]["name"], "receiver");
  const double e = r["surfaces"][1]["emission"][0].get<double>();
  EXPECT_NEAR(e, std::numbers::pi, 1e-5);
  EXPECT_NEAR(r["surfaces"][0]["radiosity"][0].get<double>() / (0.5 * e * f), 1.0, 0.01);
}

TEST(SolveCli, RaycastReportsNoHemicubeResolution) {
  const auto dir = testing::fresh_output_dir();
  const auto report = dir / "r.json";
  ASSERT_EQ(run_radlab("solve " + kFurnace + " --report " + report.string() +
                       " --form-factors raycast --hemicube-res 64")
                .exit_code,
            0);
  const nlohmann::json r = read_json(report);
  EXPECT_EQ(r["form_factors"], "raycast");
  EXPECT_TRUE(r["hemicube_res"].is_null());
}

TEST(SolveCli, AbsurdPatchSizesAreRefusedBeforeMeshing) {
  const auto dir = testing::fresh_output_dir();
  const CommandRun run = run_radlab("solve " + kCornell + " --report " + (dir / "r.json").string() +
                                    " --patch-size 1e-5");
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("over the limit"), std::string::npos) << run.output;
  EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
}

TEST(SolveCli, StepsAndTimeLimitStopEarly) {
  const auto dir = testing::fresh_output_dir();
  const auto report = dir / "r.json";
  ASSERT_EQ(
      run_radlab("solve " + kCornell + " --report " + report.string() + " --steps 7").exit_code, 0);
  nlohmann::json r = read_json(report);
  EXPECT_EQ(r["iterations"], 7);
  EXPECT_FALSE(r["converged"].get<bool>());
  EXPECT_EQ(r["stopped_by"], "steps");
  ASSERT_EQ(run_radlab("solve " + kCornell + " --report " + report.string() +
                       " --time-limit 0.05 --tolerance 0")
                .exit_code,
            0);
  r = read_json(report);
  EXPECT_EQ(r["stopped_by"], "time");
  EXPECT_LT(r["time_s"]["total"].get<double>(), 1.0);
}

TEST(SolveCli, SceneWithoutEmitterIsBlackAndExitsZero) {
  // Without the sky that an unlit scene gets by default (tests/app/sky_cli_test.cpp).
  const auto dir = testing::fresh_output_dir();
  const auto report = dir / "r.json";
  const CommandRun run = run_radlab("solve " RADLAB_TEST_DATA_DIR "/Box.gltf --report " +
                                    report.string() + " --sky none");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("no emitter"), std::string::npos) << run.output;
  const nlohmann::json r = read_json(report);
  for (const auto& s : r["surfaces"]) EXPECT_EQ(s["radiosity"][0].get<double>(), 0.0);
}

TEST(SolveCli, APointLightAloneIsAnEmitter) {
  // Box.gltf with a point light added and no emissive material: lit, and no warning.
  const auto dir = testing::fresh_output_dir();
  nlohmann::json doc;
  {
    std::ifstream in(RADLAB_TEST_DATA_DIR "/Box.gltf");
    doc = nlohmann::json::parse(in);
  }
  doc["extensionsUsed"] = {"KHR_lights_punctual"};
  doc["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "point"}, {"intensity", 5.0}}};
  doc["nodes"].push_back({{"translation", {0.0, 2.0, 0.0}},
                          {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  doc["scenes"][0]["nodes"].push_back(doc["nodes"].size() - 1);
  const auto scene = dir / "lit_box.gltf";
  std::ofstream(scene) << doc.dump();
  const auto report = dir / "r.json";
  const CommandRun run = run_radlab("solve " + scene.string() + " --report " + report.string() +
                                    " --form-factors raycast");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.output.find("no emitter"), std::string::npos) << run.output;
  const nlohmann::json r = read_json(report);
  // The box's material is glTF's default metal (ρ = 0): it absorbs what reaches it.
  EXPECT_GT(r["power"]["absorbed"][0].get<double>(), 0.0);
  EXPECT_NEAR(r["power"]["emitted"][0].get<double>(), 4 * std::numbers::pi * 5.0, 1e-6);
}

TEST(SolveCli, FullMatrixSolversRefuseAboveTheirMemoryBudget) {
  const auto dir = testing::fresh_output_dir();
  // 20k+ elements: the direct solve would need gigabytes for its dense system.
  const CommandRun run = run_radlab("solve " + kCornell + " --report " + (dir / "r.json").string() +
                                    " --method direct --patch-size 0.01 --elements-per-patch 2");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("budget"), std::string::npos) << run.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "r.json"));
}

TEST(SolveCli, BadOptionsExitTwo) {
  for (const char* args :
       {"solve", "solve --report r.json --method magic", "solve --report r.json --patch-size -1",
        "solve --report r.json --elements-per-patch 0", "solve --report r.json --ambient maybe",
        "solve --report r.json --export out.obj", "solve --report r.json --form-factors voodoo",
        "solve --report r.json --hemicube-res 17", "solve --report r.json --hemicube-res 2048",
        "solve --report r.json --method jacobi --tolerance 0"}) {
    const CommandRun run = run_radlab(args);
    EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.output;
  }
}

TEST(SolveCli, ExportWritesGltfThatRadlabReadsBack) {
  const auto dir = testing::fresh_output_dir();
  for (const char* name : {"baked.glb", "baked.gltf"}) {
    const auto out = dir / name;
    const CommandRun run =
        run_radlab("solve " + kCornell + " --report " + (dir / "r.json").string() + " --export " +
                   out.string() + " --steps 50");  // the file's form, not the solution
    ASSERT_EQ(run.exit_code, 0) << run.output;
    // It loads again, with the same surfaces.
    const CommandRun again = run_radlab("render " + out.string() + " --mode albedo -o " +
                                        (dir / "again.png").string() + " --size 32x32");
    EXPECT_EQ(again.exit_code, 0) << again.output;
    std::ifstream in(out, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    EXPECT_NE(bytes.find("COLOR_0"), std::string::npos);
    EXPECT_NE(bytes.find("KHR_materials_unlit"), std::string::npos);
  }
}

TEST(RenderRadiosity, IsTheDefaultModeAndShowsTheLightAtItsRadiance) {
  const auto dir = testing::fresh_output_dir();
  const auto out = dir / "cornell.exr";
  const CommandRun run = run_radlab("render " + kCornell + " -o " + out.string() + " --size 64x64");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("radiosity"), std::string::npos);
  const Image image = read_linear_image(out.string());
  float brightest = 0.0f;
  for (const glm::vec3& p : image.pixels) brightest = std::max(brightest, p.x);
  // The light shows B/π = (E + ρH)/π: its emitted radiance 18.387 plus a little reflected.
  EXPECT_GT(brightest, 18.387f);
  EXPECT_LT(brightest, 18.387f * 1.1f);
}

TEST(RenderRadiosity, TheRoomHasNoHoles) {
  // Covered elements (the floor under the blocks) must still be drawn: dropping them leaves
  // background showing through where their squares reach past a block's footprint.
  const auto dir = testing::fresh_output_dir();
  const auto out = dir / "cornell.exr";
  ASSERT_EQ(run_radlab("render " + kCornell + " -o " + out.string() + " --size 256x256").exit_code,
            0);
  const Image image = read_linear_image(out.string());
  int holes = 0;
  for (int y = 13; y < 243; ++y) {
    for (int x = 13; x < 243; ++x) holes += image.at(x, y) == glm::vec3(0.0f);
  }
  EXPECT_EQ(holes, 0);
}

TEST(RenderRadiosity, CornellBoxMatchesGoldenThroughCompare) {
  // The screenshot test as a user's CI would run it: `render --compare`, exit 0 or 3.
  const auto dir = testing::fresh_output_dir();
  const std::string golden = RADLAB_GOLDEN_DIR "/cornell_box_radiosity_128.png";
  const std::string out = (dir / "cornell.png").string();
  if (std::getenv("RADLAB_UPDATE_GOLDEN")) {
    ASSERT_EQ(run_radlab("render " + kCornell + " -o " + golden + " --size 128x128").exit_code, 0);
    GTEST_SKIP() << "wrote " << golden;
  }
  const CommandRun run =
      run_radlab("render " + kCornell + " -o " + out + " --size 128x128 --compare " + golden);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  // And a different solution (one shot only) is caught.
  const CommandRun early =
      run_radlab("render " + kCornell + " -o " + out +
                 " --size 128x128 --steps 1 --ambient off --compare " + golden);
  EXPECT_EQ(early.exit_code, 3) << early.output;
}

// --time-limit alone lets render choose what to spend the time on; any quality option given
// leaves the choice to the user.
TEST(RenderTimeLimit, ChoosesAConfigurationOnlyWhenTheQualityIsLeftAlone) {
  const auto dir = testing::fresh_output_dir();
  const std::string out = (dir / "t.exr").string();
  const CommandRun chosen =
      run_radlab("render " + kCornell + " --time-limit 0.5 --size 16x16 -o " + out);
  ASSERT_EQ(chosen.exit_code, 0) << chosen.output;
  EXPECT_NE(chosen.output.find("time limit 0.5 s: 3x3 elements, to 5 %"), std::string::npos)
      << chosen.output;
  const CommandRun longer =
      run_radlab("render " + kCornell + " --time-limit 20 --size 16x16 --steps 5 -o " + out);
  ASSERT_EQ(longer.exit_code, 0) << longer.output;
  EXPECT_EQ(longer.output.find("time limit"), std::string::npos) << longer.output;
}

// With --time-limit alone the view is chosen too: the Gouraud view of the Cornell box's light,
// the ray-traced one looking down from under it (no light in view), and neither where --mode,
// an option of one view alone or --compare says which.
TEST(RenderTimeLimit, ChoosesTheViewOnlyWhereNoneWasAskedFor) {
  const auto dir = testing::fresh_output_dir();
  const std::string out = (dir / "t.exr").string();
  const std::string common = "render " + kCornell + " --time-limit 0.3 --size 16x16 -o " + out;
  const std::string away = " --eye 0.278,0.4,0.278 --target 0.28,0,0.27";
  auto mode_of = [&](const std::string& extra) {
    const CommandRun run = run_radlab(common + extra);
    EXPECT_TRUE(run.exit_code == 0 || run.exit_code == 3) << run.output;  // 3: --compare differs
    for (const char* mode : {"radiosity", "raytrace"})
      if (run.output.find(std::string(", ") + mode + ", camera") != std::string::npos) return mode;
    return "none";
  };
  EXPECT_STREQ(mode_of(""), "radiosity");
  EXPECT_STREQ(mode_of(away), "raytrace");
  EXPECT_STREQ(mode_of(away + " --mode radiosity"), "radiosity");
  EXPECT_STREQ(mode_of(away + " --supersample 2"), "radiosity");
  EXPECT_STREQ(mode_of(away + " --emitter-edge-samples 8"), "radiosity");
  EXPECT_STREQ(mode_of(" --mode raytrace"), "raytrace");
  // A screenshot test keeps the view its reference was made with.
  const std::string reference = (dir / "reference.exr").string();
  std::filesystem::copy_file(out, reference);
  EXPECT_STREQ(mode_of(away + " --compare " + reference), "radiosity");
  const CommandRun traced = run_radlab(common + away);
  EXPECT_NE(traced.output.find("time limit 0.3 s: the ray-traced view (no emitter in view), "),
            std::string::npos)
      << traced.output;
  // The passes run until the time is up by design: no warning that they were cut.
  EXPECT_EQ(traced.errors.find("warning"), std::string::npos) << traced.errors;
}

// Final gathering at the vertices (--vertex-gather) replaces element averages by point values
// with exact direct light: against Mitsuba's reference the Gouraud view's error falls a lot.
TEST(RenderVertexGather, BringsTheGouraudViewCloserToTheReference) {
  const auto dir = testing::fresh_output_dir();
  const std::string plain = (dir / "plain.exr").string(),
                    gathered = (dir / "gathered.exr").string();
  const std::string common = "render " + kCornell +
                             " --size 128x128 --supersample 8 --form-factors raycast"
                             " --shadow-rays 1 --elements-per-patch 4 --tolerance 0.05 ";
  ASSERT_EQ(run_radlab(common + "-o " + plain).exit_code, 0);
  const CommandRun run = run_radlab(common + "--vertex-gather 64 -o " + gathered);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("vertex gather: "), std::string::npos) << run.output;
  const Image reference =
      read_linear_image(std::string(RADLAB_ASSETS_DIR) + "/cornell_box.ref-128.exr");
  const double before = image_error(read_linear_image(plain), reference).display_relative_rmse;
  const double after = image_error(read_linear_image(gathered), reference).display_relative_rmse;
  EXPECT_LT(after, 0.7 * before) << before << " -> " << after;
  EXPECT_EQ(run_radlab(common + "--vertex-gather -1 -o " + gathered).exit_code, 2);
  EXPECT_EQ(run_radlab("render " + kCornell +
                       " --mode raytrace --diffuse gather --gather-rays 0 -o " + gathered)
                .exit_code,
            2);
}

// The chooser's rows were measured on the Cornell box; a scene of many small triangles (each
// its own patch) must not be meshed into millions of elements, and the gather must fit S.
TEST(RenderTimeLimit, StaysModestOnASceneOfManySmallTriangles) {
  Scene scene;
  Material grey;
  grey.reflectance = glm::vec3(0.5f);
  scene.materials.push_back(grey);
  Surface floor;
  floor.name = "floor";
  const int n = 100;  // 20 000 triangles
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      floor.positions.emplace_back(i / float(n), 0.0f, j / float(n));
      floor.normals.emplace_back(0.0f, 1.0f, 0.0f);
    }
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const unsigned a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      floor.triangles.emplace_back(a, c, b);
      floor.triangles.emplace_back(b, c, d);
    }
  }
  scene.surfaces.push_back(floor);
  for (double seconds : {0.2, 1.0, 8.0, 60.0}) {
    RadiosityOptions radiosity;
    TraceParams trace;
    choose_for_time_limit(scene, RenderMode::radiosity, seconds, &radiosity, &trace);
    const double elements = estimate_element_count(scene, radiosity.meshing);
    EXPECT_LE(elements, 150000.0) << seconds;
    // The gather fits its share of S (a third, at 4.5 M rays a second), all its passes
    // together, or is left out.
    const int rays = radiosity.vertex_gather_rays;
    const int passes = radiosity.vertex_gather_passes;
    EXPECT_TRUE(rays == 0 || rays >= 4) << seconds;
    EXPECT_TRUE(passes == 1 || passes == 2) << seconds;
    if (rays > 0) {
      EXPECT_LE((2 * rays * passes + radiosity.vertex_gather_light_samples) * elements,
                0.3 * seconds * 4.5e6)
          << seconds;
    }
    EXPECT_LT(radiosity.stop.time_limit_s, seconds) << seconds;
  }
  // The Gouraud view's antialiasing shrinks with the triangles and grows with S.
  const double drawn = drawn_triangles_estimate(scene, MeshingParams{});
  EXPECT_GE(drawn, static_cast<double>(triangle_count(scene)));
  const int ss_small = supersample_for_time_limit(drawn, 0.25, 128, 128);
  const int ss_large = supersample_for_time_limit(drawn, 16.0, 128, 128);
  EXPECT_GE(ss_small, 1);
  EXPECT_LT(ss_small, ss_large);
  EXPECT_EQ(ss_large, 16);
  EXPECT_LE(supersample_for_time_limit(drawn, 16.0, 2048, 2048), 4);  // GL's 8192² at most
  // Above 3 samples, only the shifted grids (multiples of 4), at any budget.
  for (double left = 0.01; left < 1.0; left *= 1.1) {
    const int ss = supersample_within(drawn, left, 128, 128, 16);
    EXPECT_TRUE(ss < 4 || ss % 4 == 0) << left << " s: " << ss;
  }
}

// Raytrace's diffuse term under --time-limit: the chooser's only where no --diffuse was given,
// a final gather a sample once S leaves passes enough for its noise to average out.
TEST(RenderTimeLimit, RaytraceGathersPerPixelFromThreeSeconds) {
  const Scene scene = load_scene(kCornell, nullptr);
  auto chosen = [&](RenderMode mode, double seconds, bool choose) {
    RadiosityOptions radiosity;
    TraceParams trace;
    trace.diffuse = DiffuseMode::radiosity;
    choose_for_time_limit(scene, mode, seconds, &radiosity, &trace, choose);
    return trace.diffuse;
  };
  EXPECT_EQ(chosen(RenderMode::raytrace, 2.0, true), DiffuseMode::radiosity);
  EXPECT_EQ(chosen(RenderMode::raytrace, 3.0, true), DiffuseMode::gather);
  EXPECT_EQ(chosen(RenderMode::raytrace, 30.0, true), DiffuseMode::gather);
  EXPECT_EQ(chosen(RenderMode::raytrace, 30.0, false), DiffuseMode::radiosity);  // --diffuse
  EXPECT_EQ(chosen(RenderMode::pathtrace, 30.0, true), DiffuseMode::radiosity);
  EXPECT_EQ(chosen(RenderMode::radiosity, 30.0, true), DiffuseMode::radiosity);
}

// --supersample N renders N × N samples a pixel and box-filters them (on the GPU): the large
// render averaged down.
TEST(RenderSupersample, IsTheLargeRenderBoxFiltered) {
  const auto dir = testing::fresh_output_dir();
  const std::string small = (dir / "small.exr").string(), large = (dir / "large.exr").string();
  const std::string common = "render " + kCornell + " --form-factors analytic --steps 20 ";
  // 3 × 3 is a plain grid (multiples of 4 shift their grids; the headless renderer's tests
  // check those), so it must be exactly the 3x larger render, box-filtered.
  ASSERT_EQ(run_radlab(common + "--size 24x16 --supersample 3 -o " + small).exit_code, 0);
  ASSERT_EQ(run_radlab(common + "--size 72x48 -o " + large).exit_code, 0);
  const Image expected = box_downsample(read_linear_image(large), 3);
  const Image got = read_linear_image(small);
  ASSERT_EQ(got.width, 24);
  ASSERT_EQ(got.height, 16);
  for (std::size_t i = 0; i < got.pixels.size(); ++i) {
    // The GPU sums in float, box_downsample in double: equal to float rounding.
    for (int c = 0; c < 3; ++c) {
      const float e = expected.pixels[i][c];
      EXPECT_NEAR(got.pixels[i][c], e, 1e-6f * std::max(1.0f, std::fabs(e)));
    }
  }
  EXPECT_EQ(run_radlab(common + "--size 2048x16 --supersample 16 -o " + small).exit_code, 2);
}

// One quick bench (each of its suites on its quick grid; the whole bench is the slowest thing
// CI runs under the sanitizers, so once): the hemicube's tables, `render --time-limit` against
// the front, the error-against-time suite with the analytic scene against its closed form and
// the Cornell box against a reference the path tracer makes (and caches in the output folder).
TEST(BenchCli, QuickRunWritesEveryTableTheReportAndThePlot) {
  const auto dir = testing::fresh_output_dir() / "bench";
  const std::string plates = std::string(RADLAB_ASSETS_DIR) + "/parallel_plates.gltf";
  const CommandRun run =
      run_radlab("bench " + kCornell + " " + plates +
                 " --quick --size 24 --reference-spp 8 --shots 1 --out " + dir.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run_radlab("bench").exit_code, 2);  // --out is required
  std::string header;
  {
    std::ifstream hemicube(dir / "hemicube.csv");
    std::getline(hemicube, header);
    EXPECT_EQ(header, "scene,elements,patches,resolution,shots_per_s,bare_loop_per_s,ratio");
    int cornell = 0;
    for (std::string line; std::getline(hemicube, line);)
      cornell += line.find("cornell_box.gltf") != std::string::npos;
    EXPECT_EQ(cornell, 6);  // about 5k and 20k elements, resolutions 128, 256, 512
  }
  {
    // `render --time-limit 0.25` as a user runs it, against the front: one row a scene with a
    // reference (--quick), which ran, with an error measured against the 24² reference.
    std::ifstream limits(dir / "time_limit.csv");
    std::getline(limits, header);
    EXPECT_EQ(header, "scene,limit_s,wall_s,display_error,front_error,ok");
    std::vector<std::string> cornell;
    for (std::string line; std::getline(limits, line);)
      if (line.find("cornell_box.gltf") != std::string::npos) cornell.push_back(line);
    ASSERT_EQ(cornell.size(), 1u);
    EXPECT_NE(cornell[0].find("cornell_box.gltf,0.25,"), std::string::npos) << cornell[0];
    EXPECT_EQ(cornell[0].back(), '1') << cornell[0];
    EXPECT_EQ(cornell[0].find("nan"), std::string::npos) << cornell[0];
  }
  std::ifstream csv(dir / "results.csv");
  std::getline(csv, header);
  for (const char* column :
       {"scene", "config", "kind", "method", "form_factors", "elements", "steps", "seconds",
        "memory_bytes", "display_error", "unclamped_error", "surface_error"}) {
    EXPECT_NE(header.find(column), std::string::npos) << column;
  }
  // Columns by name: later issues append columns, never move them.
  auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream in(line);
    for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
    return cells;
  };
  const std::vector<std::string> columns = split(header);
  const auto surface_column =
      std::find(columns.begin(), columns.end(), "surface_error") - columns.begin();
  int cornell_rows = 0;
  std::vector<double> plate_errors;  // checkpoint by checkpoint, tolerance 0.1 then 0.01
  for (std::string line; std::getline(csv, line);) {
    if (line.find("cornell_box.gltf") != std::string::npos) ++cornell_rows;
    if (line.find("parallel_plates.gltf") == std::string::npos) continue;
    // The plates' error is the analytic surface error.
    plate_errors.push_back(std::stod(split(line).at(surface_column)));
  }
  EXPECT_GE(cornell_rows, 3);  // radiosity checkpoints, two-pass, path tracing
  ASSERT_GE(plate_errors.size(), 2u);
  // Solved further, closer to the closed form; converged on the default mesh, within a few
  // percent of it.
  EXPECT_LT(plate_errors[1], plate_errors[0]);
  EXPECT_LT(plate_errors[1], 0.05);
  EXPECT_TRUE(std::filesystem::exists(dir / "cornell_box.ref-24.exr"));
  EXPECT_TRUE(std::filesystem::exists(dir / "cornell_box.ref-24.json"));
  std::ifstream report(dir / "report.md");
  const std::string md((std::istreambuf_iterator<char>(report)), std::istreambuf_iterator<char>());
  EXPECT_NE(md.find("Pareto front"), std::string::npos);
  EXPECT_NE(md.find("## parallel_plates.gltf"), std::string::npos);
  EXPECT_NE(md.find("Goals"), std::string::npos);
  EXPECT_NE(md.find("# Ray tracer speed"), std::string::npos);
  // The Whitted view timed with the Cornell box's light as a point light too: the scene written
  // for the process has the point light and nothing emitting, and the process ran.
  const Scene point_lit = load_scene((dir / "cornell_box-point-lights.glb").string(), nullptr);
  ASSERT_EQ(point_lit.lights.size(), 1u);
  EXPECT_EQ(point_lit.lights[0].type, Light::Type::point);
  EXPECT_GT(point_lit.lights[0].position.y, 0.54f);  // just under the ceiling's light
  for (const Material& m : point_lit.materials) EXPECT_EQ(m.emission, glm::vec3(0.0f));
  const std::size_t point_row =
      md.find("| cornell_box-point-lights.glb | emitters as point lights |");
  ASSERT_NE(point_row, std::string::npos) << md;
  std::vector<std::string> cells;
  std::stringstream row_text(md.substr(point_row, md.find('\n', point_row) - point_row));
  for (std::string cell; std::getline(row_text, cell, '|');) cells.push_back(cell);
  ASSERT_GE(cells.size(), 9u);
  EXPECT_NE(cells[8], " - ") << "the radlab render process failed on the point-lit scene";
  EXPECT_NE(md.find("# Skipping what a scene does not need"), std::string::npos);
  EXPECT_NE(md.find("hidden inside the tall block"), std::string::npos);
  EXPECT_NE(md.find("A material edit"), std::string::npos);
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0)
    EXPECT_TRUE(std::filesystem::exists(dir / "error_vs_time.png"));
  // A reference of the wrong size is refused, in one line.
  const CommandRun wrong =
      run_radlab("bench " + kCornell + " --quick --size 16 --reference " +
                 (dir / "cornell_box.ref-24.exr").string() + " --out " + dir.string());
  EXPECT_EQ(wrong.exit_code, 1);
  EXPECT_NE(wrong.output.find("reference is 24x24"), std::string::npos) << wrong.output;
}

}  // namespace
}  // namespace radlab
