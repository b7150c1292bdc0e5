// Resource limits as scripts see them: each refusal is one line, "error: FILE: ...", exit 1,
// before the work it would take; --time-limit bounds every render mode.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "app/radlab_process.h"
#include "test_output.h"

namespace radlab {
namespace {

using testing::CommandRun;
using testing::run_radlab;

using testing::kCornell;

void expect_one_line_error(const CommandRun& run, const std::string& fragment) {
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_EQ(run.errors.rfind("error: " + kCornell + ": ", 0), 0u) << run.errors;
  EXPECT_EQ(std::count(run.errors.begin(), run.errors.end(), '\n'), 1) << run.errors;
  EXPECT_NE(run.errors.find(fragment), std::string::npos) << run.errors;
}

TEST(LimitsCli, TriangleCapRefusesTheSceneOnEveryCommandThatLoads) {
  const auto dir = testing::fresh_output_dir();
  const std::string out = (dir / "x.png").string();
  // The Cornell box has 36 triangles.
  expect_one_line_error(run_radlab("solve " + kCornell + " --report " + (dir / "r.json").string() +
                                   " --max-triangles 30"),
                        "more than 30 triangles");
  for (const char* mode : {"albedo", "radiosity", "raytrace", "pathtrace"}) {
    SCOPED_TRACE(mode);
    expect_one_line_error(
        run_radlab("render " + kCornell + " -o " + out + " --mode " + mode + " --max-triangles 30"),
        "more than 30 triangles");
  }
  expect_one_line_error(
      run_radlab("bench " + kCornell + " --out " + (dir / "b").string() + " --max-triangles 30"),
      "more than 30 triangles");
  EXPECT_FALSE(std::filesystem::exists(out));
  // At the cap it loads.
  EXPECT_EQ(run_radlab("render " + kCornell + " -o " + out + " --mode albedo --size 16x16 " +
                       "--max-triangles 36")
                .exit_code,
            0);
}

TEST(LimitsCli, ElementCapAndMatrixBudgetAreOneLineErrors) {
  const auto dir = testing::fresh_output_dir();
  const std::string report = " --report " + (dir / "r.json").string();
  expect_one_line_error(run_radlab("solve " + kCornell + report + " --max-elements 100"),
                        "elements, over the limit of 100");
  expect_one_line_error(
      run_radlab("render " + kCornell + " -o " + (dir / "x.png").string() + " --max-elements 100"),
      "elements, over the limit of 100");
  for (const char* method : {"direct", "jacobi", "gauss-seidel"}) {
    SCOPED_TRACE(method);
    expect_one_line_error(run_radlab("solve " + kCornell + report + " --method " + method +
                                     " --max-matrix-gib 0.0001"),
                          "budget");
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "r.json"));
}

TEST(LimitsCli, BadLimitsAreUsageErrors) {
  for (const char* args :
       {"solve --report r.json --max-triangles 0", "solve --report r.json --max-elements 0",
        "solve --report r.json --max-matrix-gib -1", "render -o x.png --max-triangles lots"}) {
    const CommandRun run = run_radlab(args);
    EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.output;
  }
}

TEST(LimitsCli, TimeLimitBoundsTracedRenders) {
  const auto dir = testing::fresh_output_dir();
  const std::string out = (dir / "x.png").string();
  // A million samples a pixel would take hours; the limit stops adding them.
  for (const char* mode : {"pathtrace", "raytrace --diffuse direct", "raytrace"}) {
    SCOPED_TRACE(mode);
    const CommandRun run =
        run_radlab("render " + kCornell + " -o " + out + " --size 32x32 " +
                   "--spp 1000000 --time-limit 1 --form-factors raycast " + "--mode " + mode);
    EXPECT_EQ(run.exit_code, 0) << run.output;
    EXPECT_NE(run.errors.find("--time-limit reached after"), std::string::npos) << run.errors;
    EXPECT_LT(run.seconds, 20.0) << "one pass more than the limit at most, plus start-up";
    EXPECT_TRUE(std::filesystem::exists(out));
  }
}

}  // namespace
}  // namespace radlab
