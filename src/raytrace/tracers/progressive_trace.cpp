#include "raytrace/tracers/progressive_trace.h"

#include <chrono>

namespace radlab {

ProgressiveTrace::ProgressiveTrace(const Integrator& integrator, std::uint32_t seed)
    : integrator_(integrator), seed_(seed) {}

void ProgressiveTrace::restart(const Camera& camera, int width, int height) {
  camera_ = PinholeCamera(camera, width, height);
  sum_ = Image(width, height);
  image_ = Image(width, height);
  samples_ = 0;
  counts_ = RayCounts{};
}

int ProgressiveTrace::refine(double budget_seconds) {
  if (sum_.pixels.empty()) return 0;
  const auto start = std::chrono::steady_clock::now();
  int passes = 0;
  do {
    render_pass(integrator_, camera_, seed_, samples_, &sum_, &counts_);
    ++samples_;
    ++passes;
  } while (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() <
           budget_seconds);
  const float scale = 1.0f / static_cast<float>(samples_);
  for (std::size_t i = 0; i < sum_.pixels.size(); ++i) image_.pixels[i] = sum_.pixels[i] * scale;
  return passes;
}

}  // namespace radlab
