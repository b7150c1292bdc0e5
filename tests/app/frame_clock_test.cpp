// The viewer's frame clock: how often a large model's picture may be drawn again while it
// solves, from what picture frames cost beyond the others.

#include "app/viewer/frame_clock.h"

#include <gtest/gtest.h>

namespace radlab {
namespace {

using std::chrono::milliseconds;

// Feeds the clock frames of the given lengths; picture frames where `picture` says so.
void run(FrameClock* clock, std::chrono::steady_clock::time_point* t, int frames, int ms,
         bool picture) {
  for (int i = 0; i < frames; ++i) {
    *t += milliseconds(ms);
    clock->tick(picture, *t);
  }
}

TEST(FrameClock, CheapPicturesComeAtTwentyHertz) {
  FrameClock clock;
  auto t = std::chrono::steady_clock::time_point{};
  clock.tick(false, t);
  run(&clock, &t, 20, 12, false);
  run(&clock, &t, 20, 15, true);  // 3 ms a picture
  EXPECT_DOUBLE_EQ(clock.picture_interval(), kPictureRefreshSeconds);
  EXPECT_EQ(clock.pictures(), 20);
}

// 100 000 triangles on llvmpipe: 40 ms a picture beyond a 20 ms frame, so a picture at most
// every 120 ms keeps pictures to a third of the time.
TEST(FrameClock, CostlyPicturesTakeAThirdOfTheTime) {
  FrameClock clock;
  auto t = std::chrono::steady_clock::time_point{};
  clock.tick(false, t);
  run(&clock, &t, 30, 20, false);
  run(&clock, &t, 30, 60, true);
  EXPECT_NEAR(clock.picture_interval(), 0.040 / kPictureShareOfTime, 1e-6);
}

// A loaded machine whose every frame drew a picture has no plain frame to compare with: the
// whole frame counts, which makes room for plain frames to be timed.
TEST(FrameClock, WithoutAPlainFrameTheWholeFrameCounts) {
  FrameClock clock;
  auto t = std::chrono::steady_clock::time_point{};
  clock.tick(true, t);
  run(&clock, &t, 10, 58, true);
  EXPECT_NEAR(clock.picture_interval(), 0.058 / kPictureShareOfTime, 1e-6);
  EXPECT_GT(clock.picture_interval(), 0.058);  // the next frames draw none
}

TEST(FrameClock, TheSolverGetsWhatTheFrameLeaves) {
  FrameClock clock;
  auto t = std::chrono::steady_clock::time_point{};
  clock.tick(false, t);
  for (int i = 0; i < 50; ++i) {
    clock.solved(milliseconds(4));
    t += milliseconds(14);  // 10 ms besides the solve
    clock.tick(false, t);
  }
  EXPECT_NEAR(clock.solve_budget(), kTargetFrameSeconds - 0.010, 1e-4);
  EXPECT_NEAR(clock.overall_mean_ms(), 14.0, 1e-9);
  EXPECT_NEAR(clock.overall_solve_ms(), 4.0, 1e-9);
}

}  // namespace
}  // namespace radlab
