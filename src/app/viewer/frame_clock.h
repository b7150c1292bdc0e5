#pragma once
// The viewer's frame times, as running means: for the Stats panel, the exit line, the solver's
// budget a frame, and how often a large model's picture may be drawn again while it solves.

#include <algorithm>
#include <chrono>

#include "app/viewer/viewer_panels.h"

namespace radlab {

// The frame period the viewer aims at (30 fps with a little slack). The solver gets what
// drawing and the panels leave of it, between these bounds: at least one step a frame, so
// even a slow machine converges, and never so much that input lags.
constexpr double kTargetFrameSeconds = 0.026;
constexpr double kMinSolveBudgetSeconds = 0.002;
constexpr double kMaxSolveBudgetSeconds = 0.025;
// While the solve runs, new colours reach the picture at most this often (20 Hz), and no more
// often than keeps redrawing it to a third of the frame time: on a large model (100 000
// triangles cost llvmpipe about 40 ms a picture) the window keeps its rate and the picture
// follows the solve a few times a second.
constexpr double kPictureRefreshSeconds = 0.05;
constexpr double kPictureShareOfTime = 1.0 / 3.0;

// Frame times, as running means: for the Stats panel, the exit line, and the solver's budget
// (what the frame leaves after drawing, input and the panels).
class FrameClock {
 public:
  void solved(std::chrono::steady_clock::duration d) {
    solve_ms_ = std::chrono::duration<double, std::milli>(d).count();
    if (frames_ > 0) total_solve_ms_ += solve_ms_;
  }
  double overall_solve_ms() const { return frames_ > 1 ? total_solve_ms_ / (frames_ - 1) : 0.0; }
  // drew_picture: this frame drew the scene again (new colours or a new view), which llvmpipe
  // finishes by the swap; the difference from the other frames is what a picture costs.
  void tick(bool drew_picture,
            std::chrono::steady_clock::time_point now = std::chrono::steady_clock::now()) {
    if (frames_ > 0) {
      const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
      mean_ms_ = frames_ == 1 ? ms : 0.9 * mean_ms_ + 0.1 * ms;
      double& kind = drew_picture ? picture_frame_ms_ : plain_frame_ms_;
      kind = kind == 0.0 ? ms : 0.8 * kind + 0.2 * ms;
      pictures_ += drew_picture;
      const double other = std::max(0.0, ms - solve_ms_);
      other_ms_ = frames_ == 1 ? other : 0.9 * other_ms_ + 0.1 * other;
      total_ms_ += ms;
    }
    last_ = now;
    ++frames_;
  }
  // How often new colours may reach the picture while the solve runs (seconds).
  double picture_interval() const {
    // Until a frame without a picture has been timed, the whole picture frame counts (else a
    // slow machine that draws every frame would never time one).
    const double cost_ms = plain_frame_ms_ > 0.0
                               ? std::max(0.0, picture_frame_ms_ - plain_frame_ms_)
                               : picture_frame_ms_;
    return std::max(kPictureRefreshSeconds, cost_ms / 1000.0 / kPictureShareOfTime);
  }
  int pictures() const { return pictures_; }
  double solve_budget() const {
    return std::clamp(kTargetFrameSeconds - other_ms_ / 1000.0, kMinSolveBudgetSeconds,
                      kMaxSolveBudgetSeconds);
  }
  FrameStats stats() const {
    return {mean_ms_, mean_ms_ > 0.0 ? 1000.0 / mean_ms_ : 0.0, solve_ms_, other_ms_};
  }
  double overall_mean_ms() const { return frames_ > 1 ? total_ms_ / (frames_ - 1) : 0.0; }
  int frames() const { return frames_; }

 private:
  std::chrono::steady_clock::time_point last_;
  int frames_ = 0, pictures_ = 0;
  double picture_frame_ms_ = 0.0, plain_frame_ms_ = 0.0;
  double mean_ms_ = 0.0, total_ms_ = 0.0, solve_ms_ = 0.0, other_ms_ = 0.0, total_solve_ms_ = 0.0;
};

}  // namespace radlab
