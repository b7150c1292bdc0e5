#include "raytrace/lights/area_lights.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <tuple>

#include <glm/geometric.hpp>

#include "raytrace/lights/direct_light.h"

namespace radlab {
namespace {

// Positions as map keys: the outline is found by exact vertex equality (the triangles of a
// surface share indexed vertices, so shared edges have identical end points).
using Key = std::tuple<float, float, float>;
Key key(const glm::vec3& v) { return {v.x, v.y, v.z}; }

bool same_plane(const EmitterTriangle& a, const EmitterTriangle& b) {
  if (glm::dot(a.normal, b.normal) < 0.99999f) return false;
  const float scale = std::sqrt(std::max(a.area, b.area));
  for (const glm::vec3& v : {b.a, b.b, b.c}) {
    if (std::fabs(glm::dot(v - a.a, a.normal)) > 1e-5f * scale) return false;
  }
  return a.radiance == b.radiance;
}

void finish(AreaLight* light, const std::vector<EmitterTriangle>& emitters) {
  // Directed edges: an edge whose reverse is also there is shared, and cancels.
  std::map<std::pair<Key, Key>, int> edges;
  double area = 0.0;
  for (int t : light->triangles) {
    const EmitterTriangle& e = emitters[t];
    const glm::vec3 v[3] = {e.a, e.b, e.c};
    for (int i = 0; i < 3; ++i) ++edges[{key(v[i]), key(v[(i + 1) % 3])}];
    area += e.area;
    light->cdf.push_back(static_cast<float>(area));
  }
  for (float& c : light->cdf) c = static_cast<float>(c / area);
  light->cdf.back() = 1.0f;
  light->area = static_cast<float>(area);
  // Chain the outline edges into a loop; keep it only if one loop takes them all.
  std::map<Key, glm::vec3> next;
  std::size_t outline_edges = 0;
  for (int t : light->triangles) {
    const EmitterTriangle& e = emitters[t];
    const glm::vec3 v[3] = {e.a, e.b, e.c};
    for (int i = 0; i < 3; ++i) {
      const glm::vec3 &from = v[i], &to = v[(i + 1) % 3];
      if (edges.count({key(to), key(from)}) > 0) continue;
      if (!next.emplace(key(from), to).second) return;  // a vertex where the outline branches
      ++outline_edges;
    }
  }
  if (next.empty()) return;
  glm::vec3 v = next.begin()->second;
  const Key start = key(v);
  do {
    light->outline.push_back(v);
    const auto it = next.find(key(v));
    if (it == next.end() || light->outline.size() > outline_edges) {
      light->outline.clear();
      return;
    }
    v = it->second;
  } while (key(v) != start);
  if (light->outline.size() != outline_edges) light->outline.clear();
}

// atan2(y, x) for y ≥ 0, in [0, π]: Abramowitz & Stegun 4.4.49's polynomial for atan on [0, 1]
// (error below 2·10⁻⁸), folded out by symmetry. About three times cheaper than the library's,
// and the contour sum below takes one per outline edge for every lit point.
float angle(float y, float x) {
  const float ax = std::fabs(x);
  const float big = std::max(ax, y), small = std::min(ax, y);
  if (!(big > 0.0f)) return 0.0f;
  const float t = small / big, t2 = t * t;
  float r = 0.0028662257f;
  for (float a : {-0.0161657367f, 0.0429096138f, -0.0752896400f, 0.1065626393f, -0.1420889944f,
                  0.1999355085f, -0.3333314528f, 1.0f})
    r = r * t2 + a;
  r *= t;
  constexpr float kHalfPi = 1.57079632679f, kPi = 3.14159265359f;
  if (y > ax) r = kHalfPi - r;
  return x < 0.0f ? kPi - r : r;
}

}  // namespace

std::vector<AreaLight> group_area_lights(const std::vector<EmitterTriangle>& emitters,
                                         const std::vector<int>& surface_of) {
  std::vector<AreaLight> lights;
  std::vector<int> surface_of_light;
  for (std::size_t t = 0; t < emitters.size(); ++t) {
    const EmitterTriangle& e = emitters[t];
    AreaLight* home = nullptr;
    for (std::size_t l = 0; l < lights.size() && !home; ++l) {
      if (surface_of_light[l] == surface_of[t] &&
          same_plane(emitters[lights[l].triangles.front()], e))
        home = &lights[l];
    }
    if (!home) {
      lights.emplace_back();
      surface_of_light.push_back(surface_of[t]);
      home = &lights.back();
      home->normal = e.normal;
      home->radiance = e.radiance;
    }
    home->triangles.push_back(static_cast<int>(t));
  }
  for (AreaLight& light : lights) finish(&light, emitters);
  return lights;
}

glm::vec3 polygon_irradiance(std::span<const glm::vec3> outline, const glm::vec3& light_normal,
                             const glm::vec3& radiance, const glm::vec3& point,
                             const glm::vec3& normal) {
  // Step 1: the light must face the point.
  const std::size_t n = outline.size();
  if (n < 3 || glm::dot(point - outline[0], light_normal) <= 0.0f) return glm::vec3(0.0f);
  // Step 2: clip the outline to the half-space in front of the point (Sutherland–Hodgman),
  // then E = L · ½ |Σ β_i (n · γ_i)| over the clipped loop, γ_i the unit normal of the plane
  // through the point and edge i, β_i the angle the edge subtends. Each corner's offset and
  // height above the horizon once, shared by its two edges.
  constexpr std::size_t kInline = 32;
  std::array<glm::vec3, kInline / 2> inline_offset;
  std::array<float, kInline / 2> inline_height;
  std::array<glm::vec3, kInline> inline_clipped;
  std::vector<glm::vec3> heap_offset, heap_clipped;
  std::vector<float> heap_height;
  glm::vec3* offset = inline_offset.data();
  float* height = inline_height.data();
  glm::vec3* clipped = inline_clipped.data();
  if (2 * n > kInline) {
    heap_offset.resize(n);
    heap_height.resize(n);
    heap_clipped.resize(2 * n);
    offset = heap_offset.data();
    height = heap_height.data();
    clipped = heap_clipped.data();
  }
  for (std::size_t i = 0; i < n; ++i) {
    offset[i] = outline[i] - point;
    height[i] = glm::dot(offset[i], normal);
  }
  std::size_t m = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = i + 1 == n ? 0 : i + 1;
    const glm::vec3 &a = offset[i], &b = offset[j];
    const float da = height[i], db = height[j];
    if (da > 0.0f) clipped[m++] = glm::normalize(a);
    if ((da > 0.0f) != (db > 0.0f)) clipped[m++] = glm::normalize(a + (da / (da - db)) * (b - a));
  }
  if (m < 3) return glm::vec3(0.0f);
  float sum = 0.0f;
  for (std::size_t i = 0; i < m; ++i) {
    const glm::vec3& a = clipped[i];
    const glm::vec3& b = clipped[i + 1 == m ? 0 : i + 1];
    const glm::vec3 c = glm::cross(a, b);
    const float len = glm::length(c);
    if (!(len > 0.0f)) continue;
    sum += angle(len, glm::dot(a, b)) * glm::dot(c, normal) / len;
  }
  return radiance * (0.5f * std::fabs(sum));
}

glm::vec3 area_light_irradiance(const AreaLight& light,
                                const std::vector<EmitterTriangle>& emitters,
                                const glm::vec3& point, const glm::vec3& normal) {
  if (light.outline.size() >= 3)
    return polygon_irradiance(light.outline, light.normal, light.radiance, point, normal);
  // No single outline: each triangle clipped on its own.
  const EmitterTriangle& first = emitters[light.triangles.front()];
  if (glm::dot(point - first.a, light.normal) <= 0.0f) return glm::vec3(0.0f);
  glm::vec3 e(0.0f);
  for (int t : light.triangles) e += triangle_irradiance(emitters[t], point, normal);
  return e;
}

glm::vec3 area_light_point(const AreaLight& light, const std::vector<EmitterTriangle>& emitters,
                           float u1, float u2) {
  const std::size_t k = static_cast<std::size_t>(
      std::lower_bound(light.cdf.begin(), light.cdf.end(), u1) - light.cdf.begin());
  const std::size_t i = std::min(k, light.cdf.size() - 1);
  const float low = i > 0 ? light.cdf[i - 1] : 0.0f;
  const float width = light.cdf[i] - low;
  const float u = width > 0.0f ? std::clamp((u1 - low) / width, 0.0f, 1.0f) : 0.5f;
  const EmitterTriangle& e = emitters[light.triangles[i]];
  const float s = std::sqrt(u);
  return (1.0f - s) * e.a + (s * (1.0f - u2)) * e.b + (s * u2) * e.c;
}

}  // namespace radlab
