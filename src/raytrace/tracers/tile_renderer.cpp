#include "raytrace/tracers/tile_renderer.h"

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>
#include <array>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "raytrace/optics.h"

namespace radlab {

PinholeCamera::PinholeCamera(const Camera& camera, int width, int height)
    : eye_(camera.eye), width_(width), height_(height) {
  forward_ = glm::normalize(camera.target - camera.eye);
  right_ = glm::normalize(glm::cross(forward_, camera.up));
  up_ = glm::cross(right_, forward_);
  tan_half_y_ = std::tan(0.5f * camera.yfov);
  aspect_ = static_cast<float>(width) / static_cast<float>(height);
}

glm::vec3 PinholeCamera::direction(float x, float y) const {
  const float sx = (2.0f * x / static_cast<float>(width_) - 1.0f) * tan_half_y_ * aspect_;
  const float sy = (1.0f - 2.0f * y / static_cast<float>(height_)) * tan_half_y_;
  return glm::normalize(forward_ + sx * right_ + sy * up_);
}

void render_pass(const Integrator& integrator, const PinholeCamera& camera, std::uint32_t seed,
                 int sample, Image* sum, RayCounts* counts) {
  constexpr int kTile = 8;
  const int tiles_x = (camera.width() + kTile - 1) / kTile;
  const int tiles_y = (camera.height() + kTile - 1) / kTile;
  std::mutex counts_mutex;
  tbb::parallel_for(tbb::blocked_range2d<int>(0, tiles_y, 0, tiles_x), [&](const auto& range) {
    RayCounts local;
    for (int ty = range.rows().begin(); ty != range.rows().end(); ++ty) {
      for (int tx = range.cols().begin(); tx != range.cols().end(); ++tx) {
        const int y1 = std::min(camera.height(), (ty + 1) * kTile);
        const int x1 = std::min(camera.width(), (tx + 1) * kTile);
        // Step 1: each pixel's sampler and camera ray.
        constexpr int kMax = kTile * kTile;
        std::array<Sampler, kMax> samplers;
        std::array<glm::vec3, kMax> directions;
        std::array<glm::ivec2, kMax> pixels;
        int n = 0;
        for (int y = ty * kTile; y < y1; ++y) {
          for (int x = tx * kTile; x < x1; ++x) {
            const auto pixel = static_cast<std::uint32_t>(y * camera.width() + x);
            samplers[n] = Sampler(seed, pixel, static_cast<std::uint32_t>(sample));
            // The first sample through the pixel's centre (a crisp first frame in the viewer),
            // the others spread over it by Roberts' R2 sequence, shifted per pixel (a box filter
            // in the limit). Stratified for any count, so the coverage of a pixel on the
            // light's edge (radiance 18 against 0.2) converges as 1/N, not 1/√N.
            float jx = 0.5f, jy = 0.5f;
            if (sample > 0) {
              Sampler shift(seed, pixel, 0xffffffffu);
              const double k = static_cast<double>(sample);
              jx = static_cast<float>(std::fmod(shift.uniform() + k * 0.7548776662466927, 1.0));
              jy = static_cast<float>(std::fmod(shift.uniform() + k * 0.5698402909980532, 1.0));
            }
            directions[n] =
                camera.direction(static_cast<float>(x) + jx, static_cast<float>(y) + jy);
            pixels[n] = glm::ivec2(x, y);
            ++n;
          }
        }
        // Step 2: the radiance along each, the camera rays traced in packets where the
        // integrator can shade from a hit.
        const TraceScene* packets = integrator.packet_scene();
        for (int first = 0; first < n; first += TraceScene::kPacketSize) {
          const int count = std::min(TraceScene::kPacketSize, n - first);
          std::array<TraceHit, TraceScene::kPacketSize> hits;
          std::array<bool, TraceScene::kPacketSize> found{};
          std::array<glm::vec3, TraceScene::kPacketSize> origins;
          origins.fill(camera.eye());
          std::array<glm::vec3, TraceScene::kPacketSize> radiance;
          if (packets) {
            packets->intersect_packet(origins.data(), &directions[first], count, hits.data(),
                                      found.data());
            integrator.radiance_from_hits(camera.eye(), &directions[first], hits.data(),
                                          found.data(), count, &samplers[first], &local,
                                          radiance.data());
          } else {
            for (int i = 0; i < count; ++i) {
              radiance[i] = integrator.radiance(camera.eye(), directions[first + i],
                                                samplers[first + i], &local);
            }
          }
          for (int i = 0; i < count; ++i) {
            const int k = first + i;
            glm::vec3 l = radiance[i];
            if (!finite_rgb(l)) {
              l = glm::vec3(0.0f);
              ++local.non_finite;
            }
            sum->at(pixels[k].x, pixels[k].y) += l;
          }
        }
      }
    }
    const std::lock_guard<std::mutex> lock(counts_mutex);
    if (counts) counts->add(local);
  });
}

Image render_image(const Integrator& integrator, const Camera& camera, int width, int height,
                   int spp, std::uint32_t seed, RayCounts* counts) {
  const PinholeCamera pinhole(camera, width, height);
  Image sum(width, height);
  spp = std::max(1, spp);
  for (int s = 0; s < spp; ++s) render_pass(integrator, pinhole, seed, s, &sum, counts);
  const float scale = 1.0f / static_cast<float>(spp);
  for (glm::vec3& p : sum.pixels) p *= scale;
  return sum;
}

}  // namespace radlab
