#include "raytrace/tracers/tile_renderer.h"

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>
#include <array>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <vector>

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

namespace {

constexpr int kTile = 8;

// Where sample k of a pixel falls in it: the first through the centre (a crisp first frame in
// the viewer), the others spread over it by Roberts' R2 sequence, shifted per pixel (a box
// filter in the limit). Stratified for any count, so the coverage of a pixel on the light's
// edge (radiance 18 against 0.2) converges as 1/N, not 1/√N.
glm::vec2 pixel_offset(std::uint32_t seed, std::uint32_t pixel, std::uint64_t k) {
  if (k == 0) return glm::vec2(0.5f);
  Sampler shift(seed, pixel, 0xffffffffu);
  const double kd = static_cast<double>(k);
  const float jx = static_cast<float>(std::fmod(shift.uniform() + kd * 0.7548776662466927, 1.0));
  const float jy = static_cast<float>(std::fmod(shift.uniform() + kd * 0.5698402909980532, 1.0));
  return glm::vec2(jx, jy);
}

void add_sample(const glm::vec3& radiance, float weight, glm::vec3* pixel, RayCounts* counts) {
  if (!finite_rgb(radiance)) {
    ++counts->non_finite;
    return;
  }
  *pixel += weight * radiance;
}

// The tile's pixels, one camera sample each (number `sample`), shaded one by one or, where the
// integrator shades from hits, with their camera rays traced in packets.
void render_tile(const Integrator& integrator, const PinholeCamera& camera, std::uint32_t seed,
                 int sample, int x0, int y0, int x1, int y1, Image* sum, RayCounts* counts) {
  // Step 1: each pixel's sampler and camera ray.
  constexpr int kMax = kTile * kTile;
  std::array<Sampler, kMax> samplers;
  std::array<glm::vec3, kMax> directions;
  std::array<glm::ivec2, kMax> pixels;
  int n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const auto pixel = static_cast<std::uint32_t>(y * camera.width() + x);
      samplers[n] = Sampler(seed, pixel, static_cast<std::uint32_t>(sample));
      const glm::vec2 j = pixel_offset(seed, pixel, static_cast<std::uint64_t>(sample));
      directions[n] = camera.direction(static_cast<float>(x) + j.x, static_cast<float>(y) + j.y);
      pixels[n] = glm::ivec2(x, y);
      ++n;
    }
  }
  // Step 2: the radiance along each, the camera rays traced in packets where the integrator
  // can shade from a hit.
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
      integrator.radiance_from_hits(camera.eye(), &directions[first], hits.data(), found.data(),
                                    count, &samplers[first], counts, radiance.data());
    } else {
      for (int i = 0; i < count; ++i) {
        radiance[i] =
            integrator.radiance(camera.eye(), directions[first + i], samplers[first + i], counts);
      }
    }
    for (int i = 0; i < count; ++i) {
      const glm::ivec2 p = pixels[first + i];
      add_sample(radiance[i], 1.0f, &sum->at(p.x, p.y), counts);
    }
  }
}

// As render_tile, with `visibility` camera rays a pixel (its samples sample·V … sample·V + V − 1),
// traced in packets and shaded once for each group of them that sees the same thing
// (same_thing_seen): at the group's first ray, weighted by its share of the V. A pixel's edges (a
// book's spine against the next, a chair's leg against the floor) then converge with the camera
// rays, where the shading (shadow rays, a gather or a cache look-up) is paid once a pass for
// each thing the pixel shows. Decoupled shading, as MSAA does it: a group's value is one
// point's, each pass another's.
void render_tile_decoupled(const Integrator& integrator, const PinholeCamera& camera,
                           std::uint32_t seed, int sample, int visibility, int x0, int y0, int x1,
                           int y1, Image* sum, RayCounts* counts) {
  const TraceScene& scene = *integrator.packet_scene();
  const int v_count = visibility;
  const int n = (x1 - x0) * (y1 - y0);
  const int rays = n * v_count;
  std::vector<glm::vec3> directions(static_cast<std::size_t>(rays));
  std::vector<TraceHit> hits(static_cast<std::size_t>(rays));
  std::vector<char> found(static_cast<std::size_t>(rays), 0);
  // Step 1: every pixel's V camera rays, in packets.
  {
    int r = 0;
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        const auto pixel = static_cast<std::uint32_t>(y * camera.width() + x);
        for (int v = 0; v < v_count; ++v, ++r) {
          const auto k = static_cast<std::uint64_t>(sample) * static_cast<std::uint64_t>(v_count) +
                         static_cast<std::uint64_t>(v);
          const glm::vec2 j = pixel_offset(seed, pixel, k);
          directions[r] =
              camera.direction(static_cast<float>(x) + j.x, static_cast<float>(y) + j.y);
        }
      }
    }
    std::array<glm::vec3, TraceScene::kPacketSize> origins;
    origins.fill(camera.eye());
    std::array<bool, TraceScene::kPacketSize> packet_found{};
    for (int first = 0; first < rays; first += TraceScene::kPacketSize) {
      const int count = std::min(TraceScene::kPacketSize, rays - first);
      scene.intersect_packet(origins.data(), &directions[first], count, &hits[first],
                             packet_found.data());
      for (int i = 0; i < count; ++i) found[first + i] = packet_found[i] ? 1 : 0;
    }
  }
  // Step 2: each pixel's rays in groups that see the same thing; a group's first ray is the one
  // shaded. A pixel's second group and on draw from samplers of their own (the pixel's number
  // moved past the image's), so that two things in one pixel do not share their random
  // numbers; all keep the pass's number, by which the gather stratifies its rays.
  struct Shaded {
    int ray;
    glm::ivec2 pixel;
    float weight;
    Sampler sampler;
  };
  std::vector<Shaded> shaded;
  shaded.reserve(static_cast<std::size_t>(n) * 2);
  const auto image_pixels = static_cast<std::uint32_t>(camera.width() * camera.height());
  {
    int r = 0;
    std::vector<int> first_ray, members;
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x, r += v_count) {
        first_ray.clear();
        members.clear();
        for (int v = 0; v < v_count; ++v) {
          const int ray = r + v;
          std::size_t g = 0;
          while (g < first_ray.size() &&
                 !same_thing_seen(found[first_ray[g]], hits[first_ray[g]], found[ray], hits[ray]))
            ++g;
          if (g == first_ray.size()) first_ray.push_back(ray), members.push_back(0);
          ++members[g];
        }
        const auto pixel = static_cast<std::uint32_t>(y * camera.width() + x);
        for (std::size_t g = 0; g < first_ray.size(); ++g) {
          const auto stream = pixel + static_cast<std::uint32_t>(g) * image_pixels;
          shaded.push_back({first_ray[g], glm::ivec2(x, y),
                            static_cast<float>(members[g]) / static_cast<float>(v_count),
                            Sampler(seed, stream, static_cast<std::uint32_t>(sample))});
        }
        // The rays not shaded are camera rays traced all the same.
        counts->camera += static_cast<std::uint64_t>(v_count) - first_ray.size();
      }
    }
  }
  // Step 3: the groups' radiance, in packets (the integrator shares the shadow rays' work).
  const int groups = static_cast<int>(shaded.size());
  for (int first = 0; first < groups; first += TraceScene::kPacketSize) {
    const int count = std::min(TraceScene::kPacketSize, groups - first);
    std::array<glm::vec3, TraceScene::kPacketSize> packet_directions, radiance;
    std::array<TraceHit, TraceScene::kPacketSize> packet_hits;
    std::array<bool, TraceScene::kPacketSize> packet_found{};
    std::array<Sampler, TraceScene::kPacketSize> packet_samplers;
    for (int i = 0; i < count; ++i) {
      const Shaded& s = shaded[first + i];
      packet_directions[i] = directions[s.ray];
      packet_hits[i] = hits[s.ray];
      packet_found[i] = found[s.ray] != 0;
      packet_samplers[i] = s.sampler;
    }
    integrator.radiance_from_hits(camera.eye(), packet_directions.data(), packet_hits.data(),
                                  packet_found.data(), count, packet_samplers.data(), counts,
                                  radiance.data());
    for (int i = 0; i < count; ++i) {
      const Shaded& s = shaded[first + i];
      add_sample(radiance[i], s.weight, &sum->at(s.pixel.x, s.pixel.y), counts);
    }
  }
}

}  // namespace

bool same_thing_seen(bool found_a, const TraceHit& a, bool found_b, const TraceHit& b) {
  if (found_a != found_b) return false;
  if (!found_a) return true;
  return a.surface == b.surface && glm::dot(a.geometric_normal, b.geometric_normal) > 0.9f &&
         std::fabs(a.t - b.t) <= 0.1f * std::max(a.t, b.t);
}

void render_pass(const Integrator& integrator, const PinholeCamera& camera, std::uint32_t seed,
                 int sample, Image* sum, RayCounts* counts, int visibility_samples) {
  const int tiles_x = (camera.width() + kTile - 1) / kTile;
  const int tiles_y = (camera.height() + kTile - 1) / kTile;
  const bool decoupled = visibility_samples > 1 && integrator.packet_scene() != nullptr;
  std::mutex counts_mutex;
  tbb::parallel_for(tbb::blocked_range2d<int>(0, tiles_y, 0, tiles_x), [&](const auto& range) {
    RayCounts local;
    for (int ty = range.rows().begin(); ty != range.rows().end(); ++ty) {
      for (int tx = range.cols().begin(); tx != range.cols().end(); ++tx) {
        const int x0 = tx * kTile, y0 = ty * kTile;
        const int x1 = std::min(camera.width(), x0 + kTile);
        const int y1 = std::min(camera.height(), y0 + kTile);
        if (decoupled) {
          render_tile_decoupled(integrator, camera, seed, sample, visibility_samples, x0, y0, x1,
                                y1, sum, &local);
        } else {
          render_tile(integrator, camera, seed, sample, x0, y0, x1, y1, sum, &local);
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
