#include "radiosity/form_factors/form_factors.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <tbb/parallel_for.h>
#include <glm/geometric.hpp>

#include "radiosity/form_factors/polygon_form_factor.h"
#include "radiosity/form_factors/split_mix.h"
#include "scene/sky.h"

namespace radlab {
namespace {

double polygon_factor(const Element& e, std::span<const glm::dvec3> polygon,
                      const glm::vec3& normal) {
  return point_to_polygon_form_factor(glm::dvec3(e.center), glm::dvec3(e.normal), polygon,
                                      glm::dvec3(normal));
}

// Where a receiver counts as near a grouped patch: closer than this many times its radius,
// the patch's own elements are summed one by one; farther, the patch is a small source.
constexpr float kGroupedNearField = 3.0f;

// The exact unoccluded F(element → patch); for a grouped patch, the sum over its elements'
// polygons where the receiver is near, else the patch as a small source of its vector area
// N = Σ A·n (its projected area towards a direction ω is then N·ω, exact while its elements
// all face ω): F ≈ cos θ · (N·ω) / (π r² + A).
double analytic(const RadiosityMesh& mesh, const Element& e, const Patch& p,
                const glm::vec3& vector_area) {
  if (e.covered || e.patch == &p - mesh.patches.data()) return 0.0;
  glm::dvec3 polygon[4];
  if (!p.is_grouped()) {
    for (int c = 0; c < p.corner_count; ++c) polygon[c] = glm::dvec3(p.corners[c]);
    return polygon_factor(e, std::span<const glm::dvec3>(polygon, p.corner_count), p.normal);
  }
  const glm::vec3 to_patch = p.center - e.center;
  const float d2 = glm::dot(to_patch, to_patch);
  if (d2 > kGroupedNearField * kGroupedNearField * p.radius * p.radius) {
    const float d = std::sqrt(d2);
    const float cos_e = glm::dot(e.normal, to_patch) / d;
    const float projected = -glm::dot(vector_area, to_patch) / d;
    if (cos_e <= 0.0f || projected <= 0.0f) return 0.0;
    return cos_e * projected / (std::numbers::pi * d2 + p.area);
  }
  double sum = 0.0;
  for (std::uint32_t m = p.first_element; m < p.first_element + p.element_count; ++m) {
    const Element& member = mesh.elements[m];
    if (member.area <= 0.0f) continue;
    for_each_exact_polygon(mesh, member, [&](std::span<const glm::dvec3> corners, glm::dvec3 n) {
      sum += polygon_factor(e, corners, glm::vec3(n));
    });
  }
  return sum;
}

std::vector<glm::vec3> vector_areas(const RadiosityMesh& mesh) {
  std::vector<glm::vec3> out(mesh.patches.size(), glm::vec3(0.0f));
  for (const Element& e : mesh.elements) out[e.patch] += e.area * e.normal;
  return out;
}

class AnalyticFormFactors : public FormFactors {
 public:
  explicit AnalyticFormFactors(const RadiosityMesh& mesh)
      : mesh_(mesh), vector_area_(vector_areas(mesh)) {}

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
  virtual double factor(const Element& e, const Patch& p) const {
    return analytic(mesh_, e, p, vector_area_[&p - mesh_.patches.data()]);
  }
  virtual float point_visibility(const Element&, const glm::vec3&) const { return 1.0f; }
  const RadiosityMesh& mesh_;
  std::vector<glm::vec3> vector_area_;  // per patch: Σ A·n over its elements
};

class RaycastFormFactors final : public AnalyticFormFactors {
 public:
  RaycastFormFactors(const RadiosityMesh& mesh, const RayQueries& rays, const RaycastParams& params)
      : AnalyticFormFactors(mesh), rays_(rays), params_(params) {
    side_ = std::max(1, static_cast<int>(std::lround(std::sqrt(params.shadow_rays))));
    reach_.resize(mesh.patches.size());
    // Grouped patches are sampled through their elements, picked by area.
    cumulative_area_.resize(mesh.elements.size());
    for (const Patch& p : mesh.patches) {
      float sum = 0.0f;
      for (std::uint32_t i = p.first_element; i < p.first_element + p.element_count; ++i) {
        sum += std::max(mesh.elements[i].area, 0.0f);
        cumulative_area_[i] = sum;
      }
    }
  }

  const char* name() const override { return "raycast"; }
  bool columns_include_covered_parts() const override { return false; }

  // A column, then kept to the light its patch can deliver (deliver_what_arrives).
  void from_patch(int patch, std::span<float> out) override {
    AnalyticFormFactors::from_patch(patch, out);
    if (params_.conserve_columns) deliver_what_arrives(patch, out);
  }

 private:
  static constexpr int kCandidates = 4;

  // What a patch's light meets, by rays of its own: the share that lands on a surface's front
  // (1 less what escapes the scene or meets a back face) and that share's standard error.
  struct Reach {
    double area = -1.0;  // the uncovered area the solver spreads its power over; −1: not probed
    double share = 1.0, error = 1.0;
  };
  static constexpr int kReachRays = 256;

  // Σ F(i → p)·A_i over the column is the share of p's light that it delivers, times p's
  // uncovered area, and all of it that does not escape should arrive somewhere. Point-sampled
  // visibility drops some of it: a covered element is shut out of the light though part of it
  // shows (a book's spine between two others), an element whose centre lies under an object
  // gets none through the part beside it, and one shadow ray a pair misses more. In the
  // furnished room (closed) 1.8 % of every shot was lost at the coarsest patches and one ray,
  // and its traced view was 3.6 % too dark. The column is scaled to the share that the
  // patch's own rays find a front face for, where the two differ by more than twice that
  // share's standard error (an open scene's share is a noisy estimate: the Cornell box's
  // front; a closed one's is exactly 1), by at most a half up or a third down on the probe's
  // word, and down to all of the light wherever a column delivers more.
  void deliver_what_arrives(int patch, std::span<float> out) {
    const Reach& r = reach(patch);
    if (!(r.area > 0.0)) return;
    double arrived = 0.0;
    for (std::size_t i = 0; i < out.size(); ++i)
      arrived += static_cast<double>(out[i]) * static_cast<double>(mesh_.elements[i].area);
    const double delivered = arrived / r.area;
    if (!(delivered > 0.0)) return;
    // Down only past what the probe could have missed: with no ray landing (a small receiver
    // under a disk that lights mostly nothing) the share is 0 ± 0 but may be a few rays' worth;
    // with all landing it is 1, and no column delivers more.
    const double band_up = 2.0 * r.error,
                 band_down = 2.0 * std::max(r.error, (1.0 - r.share) / kReachRays);
    double wanted = delivered;
    if (delivered < r.share - band_up) wanted = r.share - band_up;
    if (delivered > r.share + band_down) wanted = r.share + band_down;
    // No column delivers more than all of it: a patch's split elements beside it can sum their
    // point-sampled factors to several times that (4 in the furnished room), light made
    // from nothing.
    const float k = static_cast<float>(
        std::min(std::clamp(wanted / delivered, 2.0 / 3.0, 1.5), 1.0 / delivered));
    if (k == 1.0f) return;
    for (float& f : out) f *= k;
  }

  // A translucent surface is meshed on both sides: its back face receives too.
  bool translucent(int surface) const {
    return surface >= 0 && static_cast<std::size_t>(surface) < mesh_.surface_transmittance.size() &&
           mesh_.surface_transmittance[surface] != glm::vec3(0.0f);
  }

  // The patch's reach, probed once: cosine-weighted rays from points spread evenly over the
  // area of its uncovered polygons (a grouped patch's triangles each with its own normal). A
  // ray that meets a back face is lost light, as in the solve: a one-sided panel's back takes
  // it and shows nothing (or the ray started under a box, on an element mostly uncovered);
  // a translucent surface's back is its other layer, which receives.
  const Reach& reach(int patch) {
    Reach& r = reach_[patch];
    if (r.area >= 0.0) return r;
    r.area = 0.0;
    const Patch& p = mesh_.patches[patch];
    struct Piece {
      std::array<glm::vec3, 4> corners;
      int count;
      glm::vec3 normal;
      double end;  // cumulative area
    };
    std::vector<Piece> pieces;
    for (std::uint32_t i = p.first_element; i < p.first_element + p.element_count; ++i) {
      const Element& e = mesh_.elements[i];
      if (e.covered || !(e.area > 0.0f)) continue;
      r.area += e.area;
      if (!e.is_grouped()) {
        Piece piece{{}, e.vertex_count, e.normal, r.area};
        for (int c = 0; c < e.vertex_count; ++c) piece.corners[c] = mesh_.positions[e.vertices[c]];
        pieces.push_back(piece);
        continue;
      }
      double before = pieces.empty() ? 0.0 : pieces.back().end;
      for_each_exact_polygon(mesh_, e, [&](std::span<const glm::dvec3> c, glm::dvec3 n) {
        Piece piece{{}, static_cast<int>(c.size()), glm::vec3(n), 0.0};
        for (std::size_t k = 0; k < c.size(); ++k) piece.corners[k] = glm::vec3(c[k]);
        before += 0.5 * glm::length(glm::cross(c[1] - c[0], c[2] - c[0]));
        piece.end = before;
        pieces.push_back(piece);
      });
    }
    if (pieces.empty() || !(pieces.back().end > 0.0)) return r;
    SplitMix rng{0x9e3779b97f4a7c15ull ^ static_cast<std::uint64_t>(patch)};
    const float offset = params_.scene_radius * 1e-5f;
    int front = 0;
    std::size_t at = 0;
    for (int s = 0; s < kReachRays; ++s) {
      // Stratified over the pieces' area: the targets rise, so one walk finds them all.
      const double target = (s + rng.next()) / kReachRays * pieces.back().end;
      while (at + 1 < pieces.size() && pieces[at].end < target) ++at;
      const Piece& piece = pieces[at];
      const float u = rng.next(), v = rng.next();
      const glm::vec3 origin =
          point_in_polygon(piece.corners, piece.count, u, v) + offset * piece.normal;
      const glm::vec3 w = cosine_weighted_direction(piece.normal, rng.next(), rng.next());
      RayHit hit;
      if (rays_.intersect(origin, w, 0.0f, std::numeric_limits<float>::infinity(), &hit) &&
          (glm::dot(hit.geometric_normal, w) < 0.0f || translucent(hit.surface)))
        ++front;
    }
    r.share = static_cast<double>(front) / kReachRays;
    r.error = std::sqrt(r.share * (1.0 - r.share) / kReachRays);
    return r;
  }
  // One shadow ray: a point source casts hard shadows.
  float point_visibility(const Element& e, const glm::vec3& position) const override {
    const glm::vec3 origin = e.center + params_.scene_radius * 1e-5f * e.normal;
    return rays_.occluded(origin, position - origin, 0.0f, 0.9999f) ? 0.0f : 1.0f;
  }

  double factor(const Element& e, const Patch& p) const override {
    const double unoccluded = analytic(mesh_, e, p, vector_area_[&p - mesh_.patches.data()]);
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
      // One shadow ray a pair, where the integrand varies much over the patch (cut_or_near): a
      // few candidate points, and the ray to one of them picked in proportion to its integrand
      // (resampled importance sampling, Talbot et al. 2005); the stratum counts with its
      // candidates' mean integrand. Drawn evenly, a patch's near part (large integrand, seldom
      // shadowed) counted no more than its far part, and a sample behind the element's plane
      // dropped the whole factor: 1.7 % of each bounce's light was lost in the furnished room
      // at one shadow ray (about 1 % now), 0.5 % at sixteen. Elsewhere, and with more rays
      // (where the candidates cost half the solve again for no light found), a sample behind
      // the plane is only drawn again.
      const bool resample = n == 1 && !p.is_grouped() && cut_or_near(e, p);
      std::array<glm::vec3, kCandidates> target, target_normal;
      std::array<float, kCandidates> f{};
      float sum = 0.0f;
      int drawn = 0;
      while (drawn < kCandidates && (resample || !(sum > 0.0f))) {
        const int c = drawn++;
        const float u = (s % side_ + rng.next()) / side_;
        const float v = (s / side_ + rng.next()) / side_;
        target_normal[c] = p.normal;
        if (p.is_grouped()) {
          // The stratum picks an element by area (u), and a point in it (v and a fresh number).
          const Element& m = member_at(p, u);
          target_normal[c] = m.normal;
          target[c] = point_in(m, rng.next(), v);
        } else {
          target[c] = point_in_polygon(p.corners, p.corner_count, u, v);
        }
        const glm::vec3 d = target[c] - e.center;
        const float r2 = glm::dot(d, d);
        f[c] = std::max(0.0f, glm::dot(d, e.normal)) *
               std::max(0.0f, -glm::dot(d, target_normal[c])) / (r2 * r2);
        if (!(f[c] > 0.0f)) f[c] = 0.0f;  // behind the plane, or a NaN from a degenerate point
        sum += f[c];
      }
      if (!(sum > 0.0f) || !std::isfinite(sum)) continue;
      int pick = drawn - 1;
      if (resample) {
        pick = 0;
        for (float x = rng.next() * sum; pick < drawn - 1 && x >= f[pick]; ++pick) x -= f[pick];
        while (pick > 0 && f[pick] == 0.0f) --pick;  // rounding past the last one in front
      }
      const double stratum = resample ? static_cast<double>(sum) / kCandidates : f[pick];
      weight += stratum;
      const glm::vec3 end = target[pick] + offset * target_normal[pick];
      // Stop just short of the target: the patch's own surface is not an occluder.
      if (!rays_.occluded(origin, end - origin, 0.0f, 0.9999f)) visible += stratum;
    }
    // No sample in front (a sliver the grid missed): no evidence of a way through, and light
    // leaking into closed boxes is worse than a sliver's worth of light lost.
    return weight > 0.0 ? visible / weight : 0.0;
  }

  // Whether the element's plane cuts the patch, or the patch lies within three of its radii of
  // the element: where its integrand varies across it by more than about a third. A far patch
  // wholly in front takes its one point evenly, and so does a grouped patch (a curved model's
  // triangles, whose points cost a search each): with candidates everywhere, the furnished
  // room's one-ray solve took 60 % longer, the Cornell box's 10-20 %.
  static bool cut_or_near(const Element& e, const Patch& p) {
    glm::vec3 centre(0.0f);
    for (int k = 0; k < p.corner_count; ++k) {
      if (glm::dot(p.corners[k] - e.center, e.normal) <= 0.0f) return true;
      centre += p.corners[k];
    }
    centre /= static_cast<float>(p.corner_count);
    float radius2 = 0.0f;
    for (int k = 0; k < p.corner_count; ++k) {
      const glm::vec3 d = p.corners[k] - centre;
      radius2 = std::max(radius2, glm::dot(d, d));
    }
    const glm::vec3 to = centre - e.center;
    return glm::dot(to, to) < 9.0f * radius2;
  }

  static glm::vec3 point_in_polygon(const std::array<glm::vec3, 4>& c, int count, float u,
                                    float v) {
    if (count == 4) {
      return (1 - u) * (1 - v) * c[0] + u * (1 - v) * c[1] + u * v * c[2] + (1 - u) * v * c[3];
    }
    const bool fold = u + v > 1.0f;
    const float a = fold ? 1.0f - u : u, b = fold ? 1.0f - v : v;
    return c[0] + a * (c[1] - c[0]) + b * (c[2] - c[0]);
  }

  glm::vec3 point_in(const Element& m, float u, float v) const {
    return point_on_element(mesh_, m, u, v);
  }

  const Element& member_at(const Patch& p, float u) const {
    const auto first = cumulative_area_.begin() + p.first_element;
    const auto last = first + p.element_count;
    const float target = u * *(last - 1);
    const auto it = std::upper_bound(first, last, target);
    return mesh_.elements[std::min<std::size_t>(it - cumulative_area_.begin(),
                                                p.first_element + p.element_count - 1)];
  }

  const RayQueries& rays_;
  RaycastParams params_;
  int side_ = 4;
  std::vector<float> cumulative_area_;  // per element: its patch's area up to and including it
  std::vector<Reach> reach_;            // per patch, probed when it first shoots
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
