// The `radlab` command as scripts see it: exit codes, one-line errors, headless output files.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>

#include <gtest/gtest.h>

#include "app/radlab_process.h"
#include "core/image_io.h"
#include "test_output.h"

namespace radlab {
namespace {

using testing::CommandRun;
using testing::run_radlab;

using testing::kCornell;

// What these tests check is the command line, not the solution: a short solve (50 shots) draws
// a deterministic picture in a fraction of the converged solve's time.
const std::string kQuick = " --steps 50";

TEST(Cli, HelpAndVersionExitZero) {
  const CommandRun help = run_radlab("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("render"), std::string::npos);
  const CommandRun render_help = run_radlab("render --help");
  EXPECT_EQ(render_help.exit_code, 0);
  EXPECT_NE(render_help.output.find("--compare"), std::string::npos);
  const CommandRun version = run_radlab("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_TRUE(std::regex_search(version.output, std::regex("^radlab [0-9]+\\.[0-9]+")));
}

TEST(Cli, BadUsageExitsTwo) {
  for (const char* args :
       {"render", "render -o x.jpg", "render -o x.png --size 0x4", "render -o x.png --size big",
        "render -o x.png --size 9000x10", "render -o x.png --eye 1,2,3",
        "render -o x.png --mode fancy", "render -o x.png --no-such-flag",
        "render -o x.png --compare-threshold 2", "render -o x.png --tone-map aces",
        "render -o x.png --gather-passes 0", "render -o x.png --gather-passes 9",
        "render -o x.png --split-across-geometry --adaptive", "frobnicate a b"}) {
    const CommandRun run = run_radlab(args);
    EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.output;
    EXPECT_EQ(run.output.rfind("error: ", 0), 0u) << args << "\n" << run.output;
  }
}

TEST(Cli, RenderWritesPngExrAndPfmHeadless) {
  const auto dir = testing::fresh_output_dir();
  for (const char* name : {"a.png", "a.exr", "a.pfm"}) {
    const std::string out = (dir / name).string();
    const CommandRun run =
        run_radlab("render " + kCornell + " -o " + out + " --size 64x48" + kQuick);
    ASSERT_EQ(run.exit_code, 0) << run.output;
    ASSERT_TRUE(std::filesystem::exists(out)) << name;
  }
  const Image8 png = read_png((dir / "a.png").string());
  EXPECT_EQ(png.width, 64);
  EXPECT_EQ(png.height, 48);
  const Image exr = read_linear_image((dir / "a.exr").string());
  const Image pfm = read_linear_image((dir / "a.pfm").string());
  EXPECT_EQ(exr.pixels, pfm.pixels);
  // The Cornell light's radiance is visible unclipped in the linear image: 18.387 in red.
  float brightest = 0.0f;
  for (const glm::vec3& p : exr.pixels) brightest = std::max(brightest, p.x);
  EXPECT_NEAR(brightest, 18.387f + 0.78f, 0.8f);
}

TEST(Cli, DefaultSceneIsTheCornellBox) {
  const auto dir = testing::fresh_output_dir();
  const std::string a = (dir / "default.png").string();
  const std::string b = (dir / "explicit.png").string();
  ASSERT_EQ(run_radlab("render -o " + a + " --size 32x32" + kQuick).exit_code, 0);
  ASSERT_EQ(run_radlab("render " + kCornell + " -o " + b + " --size 32x32" + kQuick).exit_code, 0);
  EXPECT_EQ(read_png(a).rgb, read_png(b).rgb);
}

TEST(Cli, BadScenesGiveOneLineErrorsAndExitOne) {
  const auto dir = testing::fresh_output_dir();
  const std::string empty = (dir / "empty.gltf").string();
  std::ofstream(empty).flush();
  const std::string text = (dir / "notes.gltf").string();
  std::ofstream(text) << "hello, this is not glTF\n";
  for (const std::string& scene : {(dir / "missing.gltf").string(), empty, text}) {
    const CommandRun run = run_radlab("render " + scene + " -o " + (dir / "x.png").string());
    EXPECT_EQ(run.exit_code, 1) << scene;
    EXPECT_EQ(run.output.rfind("error: " + scene + ": ", 0), 0u) << run.output;
    EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
  }
}

TEST(Cli, UnknownCameraIsARuntimeError) {
  const auto dir = testing::fresh_output_dir();
  const CommandRun run =
      run_radlab("render " + kCornell + " --camera nope -o " + (dir / "x.png").string());
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("no camera named 'nope' (cameras: camera)"), std::string::npos)
      << run.output;
}

TEST(Cli, CompareExitsZeroOnMatchAndThreeWithADiffImageOtherwise) {
  const auto dir = testing::fresh_output_dir();
  const std::string ref = (dir / "ref.png").string();
  ASSERT_EQ(run_radlab("render " + kCornell + " -o " + ref + " --size 64x64" + kQuick).exit_code,
            0);

  const std::string same = (dir / "same.png").string();
  const CommandRun match = run_radlab("render " + kCornell + " -o " + same + " --size 64x64" +
                                      kQuick + " --compare " + ref);
  EXPECT_EQ(match.exit_code, 0) << match.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "same-diff.png"));

  // Two stops brighter is a real difference.
  const std::string bright = (dir / "bright.png").string();
  const CommandRun differ = run_radlab("render " + kCornell + " -o " + bright + " --size 64x64" +
                                       kQuick + " --exposure 2 --compare " + ref);
  EXPECT_EQ(differ.exit_code, 3) << differ.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "bright-diff.png"));
  // ... unless the threshold lets every pixel differ.
  const CommandRun lenient =
      run_radlab("render " + kCornell + " -o " + bright + " --size 64x64" + kQuick +
                 " --exposure 2 --compare " + ref + " --compare-threshold 1");
  EXPECT_EQ(lenient.exit_code, 0) << lenient.output;

  // A linear reference is compared after the same display transform.
  const std::string exr = (dir / "ref.exr").string();
  ASSERT_EQ(run_radlab("render " + kCornell + " -o " + exr + " --size 64x64" + kQuick).exit_code,
            0);
  EXPECT_EQ(run_radlab("render " + kCornell + " -o " + same + " --size 64x64" + kQuick +
                       " --compare " + exr)
                .exit_code,
            0);

  const CommandRun wrong_size = run_radlab("render " + kCornell + " -o " + same + " --size 32x64" +
                                           kQuick + " --compare " + ref);
  EXPECT_EQ(wrong_size.exit_code, 3);

  const CommandRun missing = run_radlab("render " + kCornell + " -o " + same + kQuick +
                                        " --compare " + (dir / "none.png").string());
  EXPECT_EQ(missing.exit_code, 1);
}

TEST(Cli, EyeTargetAndFovOverrideTheCamera) {
  const auto dir = testing::fresh_output_dir();
  const std::string a = (dir / "a.png").string();
  const std::string b = (dir / "b.png").string();
  ASSERT_EQ(run_radlab("render " + kCornell + " -o " + a + " --size 32x32" + kQuick).exit_code, 0);
  // The glTF camera, spelled out, gives the same picture.
  ASSERT_EQ(run_radlab("render " + kCornell + " -o " + b +
                       " --size 32x32 --eye 0.278,0.273,-0.8 --target 0.278,0.273,0 --fov 39.3077" +
                       kQuick)
                .exit_code,
            0);
  const Image8 ia = read_png(a), ib = read_png(b);
  int differing = 0;
  for (std::size_t i = 0; i < ia.rgb.size(); ++i) differing += std::abs(ia.rgb[i] - ib.rgb[i]) > 12;
  EXPECT_LE(differing, 8);
}

}  // namespace
}  // namespace radlab
