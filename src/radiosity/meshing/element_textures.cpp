#include "radiosity/meshing/element_textures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>

#include <tbb/parallel_for.h>
#include <glm/geometric.hpp>

namespace radlab {
namespace {

constexpr int kMaxSamplesPerSide = 32;

struct Factors {
  glm::dvec3 albedo{0.0};
  glm::dvec3 emission{0.0};
};

// How many samples along each side of a polygon: two a texel of its longest edge, in whichever
// of its textures is finer.
int samples_per_side(const Scene& scene, const Surface& s, const Material& m, SourceFace source,
                     std::span<const glm::vec3> corners) {
  int n = 1;
  for (const TextureRef* ref : {&m.base_color_texture, &m.emissive_texture}) {
    if (!ref->used()) continue;
    const Texture& t = scene.textures[ref->texture];
    std::array<glm::vec2, 4> uv;
    for (std::size_t c = 0; c < corners.size(); ++c) {
      const SourcePoint sp = locate_on_source(s, source, corners[c]);
      uv[c] = surface_uv(s, *ref, sp.triangle, sp.bary);
    }
    float longest = 0.0f;
    for (std::size_t c = 0; c < corners.size(); ++c) {
      const glm::vec2 d = (uv[(c + 1) % corners.size()] - uv[c]) *
                          glm::vec2(static_cast<float>(t.width), static_cast<float>(t.height));
      longest = std::max(longest, glm::length(d));
    }
    const float wanted = std::ceil(2.0f * std::min(longest, 1e4f) - 1e-3f);
    n = std::max(n, static_cast<int>(std::clamp(wanted, 1.0f, float(kMaxSamplesPerSide))));
  }
  return n;
}

// The mean texture factors over one polygon (a triangle or a quad), and its area.
Factors polygon_mean(const Scene& scene, const Surface& s, const Material& m, SourceFace source,
                     std::span<const glm::vec3> q, double* area) {
  const int n = samples_per_side(scene, s, m, source, q);
  Factors sum;
  double weight = 0.0;
  auto add = [&](glm::vec3 p, double w) {
    const SourcePoint sp = locate_on_source(s, source, p);
    sum.albedo += w * glm::dvec3(albedo_texture_factor(scene, s, sp.triangle, sp.bary));
    sum.emission += w * glm::dvec3(emission_texture_factor(scene, s, sp.triangle, sp.bary));
    weight += w;
  };
  if (q.size() == 4) {
    // Midpoints of an n × n grid in the bilinear parameters, each weighted by the area it stands
    // for (the Jacobian), which is uniform on a parallelogram.
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const float u = (i + 0.5f) / n, v = (j + 0.5f) / n;
        const glm::vec3 p =
            (1 - u) * (1 - v) * q[0] + u * (1 - v) * q[1] + u * v * q[2] + (1 - u) * v * q[3];
        const glm::vec3 du = (1 - v) * (q[1] - q[0]) + v * (q[2] - q[3]);
        const glm::vec3 dv = (1 - u) * (q[3] - q[0]) + u * (q[2] - q[1]);
        add(p, glm::length(glm::cross(du, dv)));
      }
    }
    *area = 0.5 * glm::length(glm::cross(q[2] - q[0], q[3] - q[1]));
  } else {
    // Centroids of the n² equal triangles of an n-fold barycentric grid.
    const glm::vec3 e1 = (q[1] - q[0]) / float(n), e2 = (q[2] - q[0]) / float(n);
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i + j < n; ++i) {
        add(q[0] + (i + 1.0f / 3) * e1 + (j + 1.0f / 3) * e2, 1.0);
        if (i + j + 1 < n) add(q[0] + (i + 2.0f / 3) * e1 + (j + 2.0f / 3) * e2, 1.0);
      }
    }
    *area = 0.5 * glm::length(glm::cross(q[1] - q[0], q[2] - q[0]));
  }
  if (weight > 0.0) {
    sum.albedo /= weight;
    sum.emission /= weight;
  } else {
    sum = Factors{glm::dvec3(1.0), glm::dvec3(1.0)};
  }
  return sum;
}

}  // namespace

SourcePoint locate_on_source(const Surface& surface, SourceFace source, glm::vec3 point) {
  SourcePoint best{source.first, glm::vec2(0.0f)};
  double best_outside = std::numeric_limits<double>::max();
  for (std::uint32_t k = 0; k < source.count; ++k) {
    const std::size_t t = source.first + k;
    if (t >= surface.triangles.size()) break;
    const glm::uvec3 tri = surface.triangles[t];
    const glm::dvec3 a(surface.positions[tri.x]);
    const glm::dvec3 e1 = glm::dvec3(surface.positions[tri.y]) - a;
    const glm::dvec3 e2 = glm::dvec3(surface.positions[tri.z]) - a;
    const glm::dvec3 d = glm::dvec3(point) - a;
    const double d00 = glm::dot(e1, e1), d01 = glm::dot(e1, e2), d11 = glm::dot(e2, e2);
    const double d20 = glm::dot(d, e1), d21 = glm::dot(d, e2);
    const double den = d00 * d11 - d01 * d01;
    if (!(den > 0.0)) continue;
    double b1 = (d11 * d20 - d01 * d21) / den, b2 = (d00 * d21 - d01 * d20) / den;
    const double outside = std::max({0.0, -b1, -b2, b1 + b2 - 1.0});
    if (outside >= best_outside) continue;
    best_outside = outside;
    b1 = std::max(b1, 0.0);
    b2 = std::max(b2, 0.0);
    if (b1 + b2 > 1.0) {
      const double sum = b1 + b2;
      b1 /= sum;
      b2 /= sum;
    }
    best = SourcePoint{t, glm::vec2(static_cast<float>(b1), static_cast<float>(b2))};
  }
  return best;
}

void apply_element_textures(const Scene& scene, RadiosityMesh* mesh) {
  mesh->element_albedo_scale.clear();
  mesh->element_emission_scale.clear();
  bool any = false;
  for (const Surface& s : scene.surfaces) any = any || scene.materials[s.material].textured();
  if (!any) return;
  const std::size_t n = mesh->elements.size();
  mesh->element_albedo_scale.assign(n, glm::vec3(1.0f));
  mesh->element_emission_scale.assign(n, glm::vec3(1.0f));
  // Elements are independent: spread over TBB's threads.
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) {
    const Element& e = mesh->elements[i];
    if (e.surface < 0 || static_cast<std::size_t>(e.surface) >= scene.surfaces.size()) return;
    const Surface& s = scene.surfaces[e.surface];
    const Material& m = scene.materials[s.material];
    if (!m.textured()) return;
    Factors sum;
    double area = 0.0;
    auto polygon = [&](std::span<const std::uint32_t> v, SourceFace source) {
      if (source.count == 0) return;
      std::array<glm::vec3, 4> corners;
      for (std::size_t c = 0; c < v.size(); ++c) corners[c] = mesh->positions[v[c]];
      double a = 0.0;
      const Factors f = polygon_mean(scene, s, m, source,
                                     std::span<const glm::vec3>(corners.data(), v.size()), &a);
      sum.albedo += a * f.albedo;
      sum.emission += a * f.emission;
      area += a;
    };
    if (e.is_grouped()) {
      for (std::uint32_t t = e.first_triangle; t < e.first_triangle + e.triangle_count; ++t) {
        const glm::uvec3& tri = mesh->grouped_triangles[t];
        const std::array<std::uint32_t, 3> v{tri.x, tri.y, tri.z};
        polygon(v, t < mesh->grouped_sources.size() ? mesh->grouped_sources[t] : SourceFace{});
      }
    } else {
      polygon(std::span<const std::uint32_t>(e.vertices.data(),
                                             static_cast<std::size_t>(e.vertex_count)),
              e.source);
    }
    if (area > 0.0) {
      mesh->element_albedo_scale[i] = glm::vec3(sum.albedo / area);
      mesh->element_emission_scale[i] = glm::vec3(sum.emission / area);
    }
  });
}

}  // namespace radlab
