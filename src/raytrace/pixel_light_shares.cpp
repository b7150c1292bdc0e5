#include "raytrace/pixel_light_shares.h"

#include <algorithm>
#include <array>

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>
#include <glm/geometric.hpp>

#include "raytrace/lights/direct_light.h"
#include "raytrace/optics.h"
#include "raytrace/sampler.h"

namespace radlab {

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
  constexpr int kTile = 8, kPacket = TraceScene::kPacketSize;
  const int tiles_x = (out.width + kTile - 1) / kTile, tiles_y = (out.height + kTile - 1) / kTile;
  tbb::parallel_for(tbb::blocked_range2d<int>(0, tiles_y, 0, tiles_x), [&](const auto& range) {
    for (int ty = range.rows().begin(); ty != range.rows().end(); ++ty) {
      for (int tx = range.cols().begin(); tx != range.cols().end(); ++tx) {
        // Step 1: the tile's pixel centres, a packet (two rows of 8) at a time.
        std::array<int, kTile * kTile> index;
        std::array<glm::vec3, kTile * kTile> directions;
        int n = 0;
        for (int y = ty * kTile; y < std::min(out.height, (ty + 1) * kTile); ++y) {
          for (int x = tx * kTile; x < std::min(out.width, (tx + 1) * kTile); ++x) {
            index[n] = y * out.width + x;
            directions[n++] =
                camera.direction(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
          }
        }
        for (int first = 0; first < n; first += kPacket) {
          const int count = std::min(kPacket, n - first);
          std::array<glm::vec3, kPacket> origins;
          origins.fill(camera.eye());
          std::array<TraceHit, kPacket> hits;
          std::array<bool, kPacket> found{}, active{};
          scene.intersect_packet(origins.data(), &directions[first], count, hits.data(),
                                 found.data());
          // Step 2: the points that reflect light, facing their ray.
          std::array<ShadingPoint, kPacket> points;
          std::array<const SurfaceResponse*, kPacket> response;
          std::array<Sampler, kPacket> samplers;
          bool any = false;
          for (int i = 0; i < count; ++i) {
            samplers[i] = Sampler(params.seed, static_cast<std::uint32_t>(index[first + i]), 0);
            if (!found[i]) continue;
            bool front = false;
            face_the_ray(hits[i], directions[first + i], &points[i], &front);
            // Drawn back towards the eye a thousandth of the way: a centre's ray into a crease
            // (a floor meeting a wall) may land a rounding error beyond the other surface,
            // which would then shadow it (a dark line along the sphere box's walls).
            points[i].position -= (1e-3f * hits[i].t) * directions[first + i];
            response[i] = &responses[static_cast<std::size_t>(hits[i].surface)];
            active[i] = max_component(response[i]->diffuse) > 0.0f;
            any = any || active[i];
          }
          if (!any) continue;
          // Step 3: their area lights' shadow rays; the share, where any light faces them.
          std::array<DirectLight, kPacket> direct;
          area_light_packet(scene, points.data(), response.data(), active.data(), count,
                            params.light_samples, samplers.data(), direct.data());
          for (int i = 0; i < count; ++i) {
            if (!active[i] || !(max_component(direct[i].area_unoccluded) > 0.0f)) continue;
            glm::vec3 share(1.0f);
            for (int c = 0; c < 3; ++c) {
              if (direct[i].area_unoccluded[c] > 0.0f)
                share[c] =
                    std::min(direct[i].area_irradiance[c] / direct[i].area_unoccluded[c], 1.0f);
            }
            const auto k = static_cast<std::size_t>(index[first + i]);
            out.share[k] = share;
            out.distance[k] = hits[i].t;
          }
        }
      }
    }
  });
  return out;
}

}  // namespace radlab
