// The traced view's irradiance cache as scripts see it: --irradiance-cache and
// --visibility-samples, and the cache --time-limit makes where its passes would be few.

#include <string>

#include <gtest/gtest.h>

#include "app/radlab_process.h"
#include "test_output.h"

namespace radlab {
namespace {

using testing::kCornell;
using testing::run_radlab;

const std::string kFurnished = std::string(RADLAB_ASSETS_DIR) + "/furnished_room.glb";

TEST(IrradianceCacheCli, RefusesTooFewRaysARecordAndTooManyCameraRaysAPixel) {
  const auto dir = testing::fresh_output_dir();
  const std::string common = "render " + kCornell + " --mode raytrace --diffuse gather " +
                             "--size 8x8 -o " + (dir / "x.exr").string();
  for (const char* bad : {" --irradiance-cache 8", " --irradiance-cache 5000",
                          " --visibility-samples 0", " --visibility-samples 65"}) {
    const auto run = run_radlab(common + bad);
    EXPECT_EQ(run.exit_code, 2) << bad << run.output;
  }
}

TEST(IrradianceCacheCli, AskedForItIsMadeBeforeThePasses) {
  const auto dir = testing::fresh_output_dir();
  const auto run = run_radlab("render " + kCornell +
                              " --mode raytrace --diffuse gather --form-factors analytic --steps "
                              "20 --size 16x16 --spp 2 --irradiance-cache 64 "
                              "--visibility-samples 4 -o " +
                              (dir / "x.exr").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("irradiance cache: "), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("records of 64 rays"), std::string::npos) << run.output;
}

// Whether the time limit makes a cache depends on how fast the first pass ran (the decision
// itself is TimeBudget.AnIrradianceCachePays…, apart from the clock): whenever it does, it says
// so with the rays a pixel the passes would have left, under 128, and the passes then take 4
// camera rays a pixel; asked for none, none is made.
TEST(IrradianceCacheCli, TheTimeLimitsCacheSaysWhyAndNoneIsMadeWhereNoneIsAskedFor) {
  const auto dir = testing::fresh_output_dir();
  const std::string out = " --time-limit 0.5 -o " + (dir / "x.exr").string();
  for (const char* size : {" --size 128x128", " --size 16x16"}) {
    const auto run = run_radlab("render " + kFurnished + size + out);
    ASSERT_EQ(run.exit_code, 0) << run.output;
    const std::size_t at = run.output.find("(the passes would have left about ");
    if (at == std::string::npos) continue;
    const double rays = std::stod(run.output.substr(at + 34));
    EXPECT_LT(rays, 128.0) << run.output;
    EXPECT_NE(run.output.find("gather rays a pixel), then 4 camera rays a pixel a pass"),
              std::string::npos)
        << run.output;
  }
  const auto none =
      run_radlab("render " + kFurnished + " --size 128x128 --irradiance-cache 0" + out);
  ASSERT_EQ(none.exit_code, 0) << none.output;
  EXPECT_EQ(none.output.find("irradiance cache: "), std::string::npos) << none.output;
}

}  // namespace
}  // namespace radlab
