#pragma once
// Wall-clock seconds for the reports, the time limits and the bench: one steady clock.
#include <chrono>

namespace radlab {

using Clock = std::chrono::steady_clock;

// Seconds from t to now.
inline double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

}  // namespace radlab
