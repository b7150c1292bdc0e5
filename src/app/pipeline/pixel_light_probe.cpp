#include "app/pipeline/pixel_light_probe.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <glm/geometric.hpp>

#include "gl/pixel_lights.h"
#include "raytrace/lights/area_lights.h"
#include "raytrace/lights/direct_light.h"
#include "raytrace/optics.h"
#include "raytrace/sampler.h"

namespace radlab {
namespace {

// Whether the planar loop turns the same way at every corner about `normal`: scene.frag's
// clipping assumes a convex light.
bool convex(const std::vector<glm::vec3>& loop, const glm::vec3& normal) {
  const std::size_t n = loop.size();
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec3 e0 = loop[(i + 1) % n] - loop[i], e1 = loop[(i + 2) % n] - loop[(i + 1) % n];
    if (glm::dot(glm::cross(e0, e1), normal) < 0.0f) return false;
  }
  return true;
}

// One probed polygon's centre, and the means of its vertices' values there.
struct Probe {
  glm::vec3 centre{0.0f}, normal{0.0f, 0.0f, 1.0f};
  float area = 0.0f;  // a quad's, or twice a triangle's: a weight
  glm::vec3 weight{0.0f}, direct{0.0f}, albedo{0.0f}, shown{0.0f};
  glm::vec3 exact{0.0f};  // the area lights' unoccluded irradiance at the centre
  glm::vec3 share{1.0f};  // their visible share there, traced
};

}  // namespace

std::vector<DisplayMesh::Light> display_lights(const TraceScene& scene) {
  std::vector<DisplayMesh::Light> lights;
  for (const AreaLight& a : scene.area_lights()) {
    if (!a.outline.empty() && a.outline.size() <= PixelLights::kMostVertices &&
        convex(a.outline, a.normal)) {
      lights.push_back({a.outline, a.normal, a.radiance});
      continue;
    }
    for (int t : a.triangles) {
      const EmitterTriangle& e = scene.emitters()[t];
      lights.push_back({{e.a, e.b, e.c}, e.normal, e.radiance});
    }
  }
  return lights;
}

LightCorrectionProbe probe_light_correction(const RadiosityMesh& mesh, const TraceScene& scene,
                                            const GatheredVertices& v, int light_samples) {
  LightCorrectionProbe out;
  if (scene.area_lights().empty() || mesh.elements.empty()) return out;
  // Step 1: the probes, one element in `stride`; emitters show their emission, which the
  // correction leaves alone (and would drown).
  constexpr std::size_t kMostProbes = 4000;
  const std::size_t stride = std::max<std::size_t>(1, mesh.elements.size() / kMostProbes);
  std::vector<Probe> probes;
  for (std::size_t k = 0; k < mesh.elements.size(); k += stride) {
    const Element& e = mesh.elements[k];
    if (e.covered || max_component(mesh.emission(e)) > 0.0f) continue;
    for_each_polygon(mesh, e, [&](std::span<const std::uint32_t> corners) {
      Probe p;
      for (std::uint32_t i : corners) {
        p.centre += mesh.positions[i];
        p.weight += v.area_weight[i];
        p.direct += v.area_direct[i];
        p.albedo += v.area_albedo[i];
        p.shown += v.total[i] - v.emission[i];
      }
      const glm::vec3 a = mesh.positions[corners[1]] - mesh.positions[corners[0]];
      const glm::vec3 b = mesh.positions[corners[corners.size() - 1]] - mesh.positions[corners[0]];
      const glm::vec3 cross = glm::cross(a, b);
      p.area = glm::length(cross);
      if (!(p.area > 0.0f)) return;
      const float n = static_cast<float>(corners.size());
      p.centre /= n, p.weight /= n, p.direct /= n, p.albedo /= n, p.shown /= n;
      p.normal = cross / p.area;
      probes.push_back(p);
    });
  }
  // Step 2: at each centre, the exact unoccluded irradiance and the traced share, in packets
  // of neighbouring probes.
  std::vector<SurfaceResponse> lambert(1);
  lambert[0].diffuse = glm::vec3(1.0f);
  constexpr int kN = TraceScene::kPacketSize;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, probes.size(), kN), [&](const auto& r) {
    for (std::size_t first = r.begin(); first < r.end(); first += kN) {
      const int count = static_cast<int>(std::min<std::size_t>(kN, r.end() - first));
      std::array<ShadingPoint, kN> points;
      std::array<const SurfaceResponse*, kN> responses;
      std::array<bool, kN> active;
      std::array<Sampler, kN> samplers;
      for (int i = 0; i < count; ++i) {
        Probe& p = probes[first + i];
        for (const AreaLight& l : scene.area_lights())
          p.exact += area_light_irradiance(l, scene.emitters(), p.centre, p.normal);
        points[i].position = p.centre;
        points[i].normal = points[i].offset_normal = points[i].to_viewer = p.normal;
        responses[i] = &lambert[0];
        active[i] = max_component(p.exact) > 0.0f;
        samplers[i] = Sampler(0x5eedu, static_cast<std::uint32_t>(first + i), 0);
      }
      std::array<DirectLight, kN> direct;
      area_light_packet(scene, points.data(), responses.data(), active.data(), count, light_samples,
                        samplers.data(), direct.data());
      for (int i = 0; i < count; ++i) probes[first + i].share = visible_share(direct[i]);
    }
  });
  // Step 3: the two corrections' RMS over the shown radiance's.
  double falloff = 0.0, shadows = 0.0, shown = 0.0;
  for (const Probe& p : probes) {
    const glm::vec3 c = p.weight * p.exact - p.direct;
    const glm::vec3 s = p.albedo * p.share * p.exact - p.direct;
    falloff += p.area * glm::dot(c, c);
    shadows += p.area * glm::dot(s, s);
    shown += p.area * glm::dot(p.shown, p.shown);
  }
  if (shown > 0.0) {
    out.falloff = std::sqrt(falloff / shown);
    out.with_shadows = std::sqrt(shadows / shown);
  }
  return out;
}

}  // namespace radlab
