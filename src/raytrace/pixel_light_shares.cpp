#include "raytrace/pixel_light_shares.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>
#include <glm/geometric.hpp>

#include "raytrace/lights/direct_light.h"
#include "raytrace/optics.h"
#include "raytrace/sampler.h"

namespace radlab {
namespace {

constexpr int kShareTile = 8, kSharePacket = TraceScene::kPacketSize;

// What one camera ray's point receives from the area lights, shadowed and not (zero where the
// ray met nothing, or a surface that reflects no light, or one no light faces).
struct LitPoint {
  int surface = -1;  // -1: no hit
  float distance = -1.0f;
  glm::vec3 irradiance{0.0f}, unoccluded{0.0f};
};

// The points up to kSharePacket camera rays through pixel positions see, each ray's sampler of its
// own stream (`stream`): the rays, then the area lights' shadow rays at what they hit, in
// packets.
void light_points(const TraceScene& scene, const PinholeCamera& camera,
                  const std::vector<SurfaceResponse>& responses, const PixelShareParams& params,
                  const glm::vec2* positions, const std::uint32_t* stream, int count,
                  LitPoint* out) {
  std::array<glm::vec3, kSharePacket> origins, directions;
  origins.fill(camera.eye());
  for (int i = 0; i < count; ++i) directions[i] = camera.direction(positions[i].x, positions[i].y);
  std::array<TraceHit, kSharePacket> hits;
  std::array<bool, kSharePacket> found{}, active{};
  scene.intersect_packet(origins.data(), directions.data(), count, hits.data(), found.data());
  // The points that reflect light, facing their ray.
  std::array<ShadingPoint, kSharePacket> points;
  std::array<const SurfaceResponse*, kSharePacket> response;
  std::array<Sampler, kSharePacket> samplers;
  bool any = false;
  for (int i = 0; i < count; ++i) {
    out[i] = LitPoint{};
    samplers[i] = Sampler(params.seed, stream[i], 0);
    if (!found[i]) continue;
    out[i].surface = hits[i].surface;
    out[i].distance = hits[i].t;
    bool front = false;
    face_the_ray(hits[i], directions[i], &points[i], &front);
    // Drawn back towards the eye a thousandth of the way: a centre's ray into a crease (a
    // floor meeting a wall) may land a rounding error beyond the other surface, which would
    // then shadow it (a dark line along the sphere box's walls).
    points[i].position -= (1e-3f * hits[i].t) * directions[i];
    response[i] = &responses[static_cast<std::size_t>(hits[i].surface)];
    active[i] = max_component(response[i]->diffuse) > 0.0f;
    any = any || active[i];
  }
  if (!any) return;
  std::array<DirectLight, kSharePacket> direct;
  area_light_packet(scene, points.data(), response.data(), active.data(), count,
                    params.light_samples, samplers.data(), direct.data());
  for (int i = 0; i < count; ++i) {
    if (!active[i]) continue;
    out[i].irradiance = direct[i].area_irradiance;
    out[i].unoccluded = direct[i].area_unoccluded;
  }
}

// The visible share of what a point receives, per channel; false where no light faces it.
bool share_of(const glm::vec3& irradiance, const glm::vec3& unoccluded, glm::vec3* share) {
  if (!(max_component(unoccluded) > 0.0f)) return false;
  *share = visible_share(irradiance, unoccluded);
  return true;
}

}  // namespace

PixelShares pixel_light_shares(const TraceScene& scene, const PinholeCamera& camera,
                               const PixelShareParams& params) {
  PixelShares out;
  out.width = camera.width();
  out.height = camera.height();
  const std::size_t pixels = static_cast<std::size_t>(out.width) * out.height;
  out.share.assign(pixels, glm::vec3(1.0f));
  out.distance.assign(pixels, -1.0f);
  if (scene.area_lights().empty() || pixels == 0) return out;
  // The lights' shadow rays only: a Lambertian response (no highlight, so lights behind a
  // point cost no ray), one a surface.
  std::vector<SurfaceResponse> responses(scene.scene().surfaces.size());
  for (std::size_t s = 0; s < responses.size(); ++s) {
    responses[s] = surface_response(scene.material(static_cast<int>(s)));
    responses[s].phong_exponent = 0.0f;
  }
  // Step 1: every pixel's centre, a packet (two rows of a tile's 8) at a time.
  std::vector<LitPoint> centre(pixels);
  const int tiles_x = (out.width + kShareTile - 1) / kShareTile,
            tiles_y = (out.height + kShareTile - 1) / kShareTile;
  tbb::parallel_for(tbb::blocked_range2d<int>(0, tiles_y, 0, tiles_x), [&](const auto& range) {
    for (int ty = range.rows().begin(); ty != range.rows().end(); ++ty) {
      for (int tx = range.cols().begin(); tx != range.cols().end(); ++tx) {
        std::array<std::uint32_t, kShareTile * kShareTile> index;
        std::array<glm::vec2, kShareTile * kShareTile> positions;
        int n = 0;
        for (int y = ty * kShareTile; y < std::min(out.height, (ty + 1) * kShareTile); ++y) {
          for (int x = tx * kShareTile; x < std::min(out.width, (tx + 1) * kShareTile); ++x) {
            index[n] = static_cast<std::uint32_t>(y * out.width + x);
            positions[n++] = glm::vec2(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
          }
        }
        std::array<LitPoint, kSharePacket> lit;
        for (int first = 0; first < n; first += kSharePacket) {
          const int count = std::min(kSharePacket, n - first);
          light_points(scene, camera, responses, params, &positions[first], &index[first], count,
                       lit.data());
          for (int i = 0; i < count; ++i) centre[index[first + i]] = lit[i];
        }
      }
    }
  });
  for (std::size_t k = 0; k < pixels; ++k) {
    if (share_of(centre[k].irradiance, centre[k].unoccluded, &out.share[k]))
      out.distance[k] = centre[k].distance;
  }

  // Step 2: where a shadow's edge passes (the share steps by more than kEdgeStep to a
  // neighbour's), the share over the pixel rather than at its centre: four more points on a
  // 2 × 2 grid over it, each with the centre's samples, those on the centre's surface pooled
  // with it. At the centre alone, a pixel across the edge took all or nothing of what it
  // straddles (the teapot box's shadow on the floor: rows of pixels 25 % too dark beside rows
  // 10 % too bright). Only there: elsewhere the share is smooth within a pixel, and spread
  // points would only draw noise at contact shadows (the Cornell box at fixed settings, 256
  // samples: 1.83 % at the centres, 1.86 % over 2 × 2 cells everywhere).
  constexpr float kEdgeStep = 0.05f;
  std::vector<std::uint32_t> edges;
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      const std::size_t k = static_cast<std::size_t>(y) * out.width + x;
      if (out.distance[k] < 0.0f) continue;
      bool edge = false;
      for (const glm::ivec2 d :
           {glm::ivec2(1, 0), glm::ivec2(-1, 0), glm::ivec2(0, 1), glm::ivec2(0, -1)}) {
        const int u = x + d.x, v = y + d.y;
        if (u < 0 || v < 0 || u >= out.width || v >= out.height) continue;
        const std::size_t other = static_cast<std::size_t>(v) * out.width + u;
        if (out.distance[other] < 0.0f) continue;
        const glm::vec3 step = glm::abs(out.share[other] - out.share[k]);
        edge = edge || std::max({step.x, step.y, step.z}) > kEdgeStep;
      }
      if (edge) edges.push_back(static_cast<std::uint32_t>(k));
    }
  }
  constexpr int kShareCorners = 4, kSharePixelsAPacket = kSharePacket / kShareCorners;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, edges.size(), 16), [&](const auto& r) {
    for (std::size_t first = r.begin(); first < r.end(); first += kSharePixelsAPacket) {
      const int count =
          static_cast<int>(std::min<std::size_t>(kSharePixelsAPacket, r.end() - first));
      std::array<glm::vec2, kSharePacket> positions;
      std::array<std::uint32_t, kSharePacket> index;
      for (int p = 0; p < count; ++p) {
        const std::uint32_t k = edges[first + p];
        const float x = static_cast<float>(k % static_cast<std::uint32_t>(out.width));
        const float y = static_cast<float>(k / static_cast<std::uint32_t>(out.width));
        for (int c = 0; c < kShareCorners; ++c) {
          positions[p * kShareCorners + c] =
              glm::vec2(x + 0.25f + 0.5f * static_cast<float>(c % 2),
                        y + 0.25f + 0.5f * static_cast<float>(c / 2));
          // A stream of its own for each corner (the pixel's number moved past the image's).
          index[p * kShareCorners + c] = k + static_cast<std::uint32_t>((c + 1) * pixels);
        }
      }
      std::array<LitPoint, kSharePacket> lit;
      light_points(scene, camera, responses, params, positions.data(), index.data(),
                   count * kShareCorners, lit.data());
      for (int p = 0; p < count; ++p) {
        const std::uint32_t k = edges[first + p];
        glm::vec3 irradiance = centre[k].irradiance, unoccluded = centre[k].unoccluded;
        for (int c = 0; c < kShareCorners; ++c) {
          const LitPoint& q = lit[static_cast<std::size_t>(p * kShareCorners + c)];
          if (q.surface != centre[k].surface) continue;
          irradiance += q.irradiance;
          unoccluded += q.unoccluded;
        }
        share_of(irradiance, unoccluded, &out.share[k]);  // the centre's light is in the pool
      }
    }
  });
  return out;
}

}  // namespace radlab
