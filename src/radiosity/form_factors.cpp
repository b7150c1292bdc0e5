#include "radiosity/form_factors.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include <tbb/parallel_for.h>
#include <glm/geometric.hpp>

#include "radiosity/polygon_form_factor.h"

namespace radlab {
namespace {

// The exact unoccluded F(element → patch).
double analytic(const RadiosityMesh& mesh, const Element& e, const Patch& p) {
  if (e.covered || e.patch == &p - mesh.patches.data()) return 0.0;
  glm::dvec3 polygon[4];
  for (int c = 0; c < p.corner_count; ++c) polygon[c] = glm::dvec3(p.corners[c]);
  return point_to_polygon_form_factor(glm::dvec3(e.center), glm::dvec3(e.normal),
                                      std::span<const glm::dvec3>(polygon, p.corner_count),
                                      glm::dvec3(p.normal));
}

class AnalyticFormFactors : public FormFactors {
 public:
  explicit AnalyticFormFactors(const RadiosityMesh& mesh) : mesh_(mesh) {}

  void from_patch(int patch, std::span<float> out) override {
    assert(out.size() == mesh_.elements.size());
    const Patch& p = mesh_.patches[patch];
    tbb::parallel_for(std::size_t{0}, out.size(), [&](std::size_t i) {
      out[i] = static_cast<float>(factor(mesh_.elements[i], p));
    });
  }

  void to_patches(int element, std::span<float> out) override {
    assert(out.size() == mesh_.patches.size());
    const Element& e = mesh_.elements[element];
    for (std::size_t p = 0; p < out.size(); ++p) {
      out[p] = static_cast<float>(factor(e, mesh_.patches[p]));
    }
  }

  const char* name() const override { return "analytic"; }

  void from_point(const glm::vec3& position, std::span<float> out) override {
    assert(out.size() == mesh_.elements.size());
    tbb::parallel_for(std::size_t{0}, out.size(), [&](std::size_t i) {
      const Element& e = mesh_.elements[i];
      const glm::vec3 to_light = position - e.center;
      const float d2 = glm::dot(to_light, to_light);
      const float cosine = glm::dot(e.normal, to_light) / std::sqrt(d2);
      out[i] = (e.covered || cosine <= 0.0f || d2 <= 0.0f)
                   ? 0.0f
                   : cosine / d2 * point_visibility(e, position);
    });
  }

 protected:
  virtual double factor(const Element& e, const Patch& p) const { return analytic(mesh_, e, p); }
  virtual float point_visibility(const Element&, const glm::vec3&) const { return 1.0f; }
  const RadiosityMesh& mesh_;
};

// A small counter-based generator (SplitMix64): the same pair always gets the same jitter,
// whatever the thread or the order of shots.
struct SplitMix {
  std::uint64_t state;
  float next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<float>(z >> 40) * (1.0f / 16777216.0f);
  }
};

class RaycastFormFactors final : public AnalyticFormFactors {
 public:
  RaycastFormFactors(const RadiosityMesh& mesh, const RayQueries& rays, const RaycastParams& params)
      : AnalyticFormFactors(mesh), rays_(rays), params_(params) {
    side_ = std::max(1, static_cast<int>(std::lround(std::sqrt(params.shadow_rays))));
  }

  const char* name() const override { return "raycast"; }
  bool columns_include_covered_parts() const override { return false; }

 private:
  // One shadow ray: a point source casts hard shadows.
  float point_visibility(const Element& e, const glm::vec3& position) const override {
    const glm::vec3 origin = e.center + params_.scene_radius * 1e-5f * e.normal;
    return rays_.occluded(origin, position - origin, 0.0f, 0.9999f) ? 0.0f : 1.0f;
  }

  double factor(const Element& e, const Patch& p) const override {
    const double unoccluded = analytic(mesh_, e, p);
    if (unoccluded == 0.0) return 0.0;
    return unoccluded * visible_fraction(e, p);
  }

  // Stratified samples over the patch: a side × side grid in its parametrisation (bilinear for
  // quads, the square folded onto the triangle for triangles), jittered within each cell.
  // Each visible sample counts with the form factor's integrand cos θ cos θ' / r², the share
  // it stands for: unweighted, the part of a patch behind the element's plane (which the
  // analytic factor has already clipped away) would count as shadow, and a box's faces would
  // lose the light of every wall their plane cuts.
  double visible_fraction(const Element& e, const Patch& p) const {
    const float offset = params_.scene_radius * 1e-5f;
    const glm::vec3 origin = e.center + offset * e.normal;
    SplitMix rng{(static_cast<std::uint64_t>(&p - mesh_.patches.data()) << 32) ^
                 static_cast<std::uint64_t>(&e - mesh_.elements.data())};
    double weight = 0.0, visible = 0.0;
    const int n = side_ * side_;
    for (int s = 0; s < n; ++s) {
      const float u = (s % side_ + rng.next()) / side_;
      const float v = (s / side_ + rng.next()) / side_;
      glm::vec3 target;
      const auto& c = p.corners;
      if (p.corner_count == 4) {
        target = (1 - u) * (1 - v) * c[0] + u * (1 - v) * c[1] + u * v * c[2] + (1 - u) * v * c[3];
      } else {
        const bool fold = u + v > 1.0f;
        const float a = fold ? 1.0f - u : u, b = fold ? 1.0f - v : v;
        target = c[0] + a * (c[1] - c[0]) + b * (c[2] - c[0]);
      }
      const glm::vec3 d = target - e.center;
      const float r2 = glm::dot(d, d);
      const float f = std::max(0.0f, glm::dot(d, e.normal)) *
                      std::max(0.0f, -glm::dot(d, p.normal)) / (r2 * r2);
      if (!(f > 0.0f)) continue;
      weight += f;
      target += offset * p.normal;
      // Stop just short of the target: the patch's own surface is not an occluder.
      if (!rays_.occluded(origin, target - origin, 0.0f, 0.9999f)) visible += f;
    }
    // No sample in front (a sliver the grid missed): no evidence of a way through, and light
    // leaking into closed boxes is worse than a sliver's worth of light lost.
    return weight > 0.0 ? visible / weight : 0.0;
  }

  const RayQueries& rays_;
  RaycastParams params_;
  int side_ = 4;
};

}  // namespace

std::unique_ptr<FormFactors> make_analytic_form_factors(const RadiosityMesh& mesh) {
  return std::make_unique<AnalyticFormFactors>(mesh);
}

std::unique_ptr<FormFactors> make_raycast_form_factors(const RadiosityMesh& mesh,
                                                       const RayQueries& rays,
                                                       const RaycastParams& params) {
  return std::make_unique<RaycastFormFactors>(mesh, rays, params);
}

}  // namespace radlab
