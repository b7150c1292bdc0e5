// Hierarchical radiosity with clustering (Hanrahan, Salzman & Aupperle 1991; Smits, Arvo &
// Greenberg 1994; Sillion 1995). Light moves along links between nodes of one tree over the
// whole scene (radiosity/cluster_tree.h): clusters of patches near the root, pieces of patches
// below, elements at the leaves. A refinement oracle makes the links top-down, splitting a
// link while the power it could carry wrong is above a share of the emitted power, so that
// distant groups of many small triangles exchange light through one link and only nearby,
// bright pairs go down to the elements. Each step gathers over the links, pushes what arrived
// down to the leaves, and pulls the new radiosities back up; until the links are stable, each
// step also revisits them with the current radiosities (BF refinement).

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

#include <tbb/parallel_for.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "radiosity/cluster_tree.h"
#include "radiosity/polygon_form_factor.h"
#include "radiosity/solver.h"

namespace radlab {
namespace {

// A receiver must be this flat (its normals within 30° of its axis) for one irradiance to
// stand for all of it: what arrives is pushed down unchanged.
constexpr float kReceiverConeCos = 0.866f;

// Σ A·max(0, ±n_axis) over a node's elements, for its projected area.
struct NormalCube {
  glm::vec3 positive{0.0f}, negative{0.0f};
};

struct Link {
  std::uint32_t receiver, source;
  float form_factor;  // F(receiver → source), area-averaged over the receiver, visibility in
};

// SplitMix64: the same pair always draws the same samples.
struct PairRandom {
  std::uint64_t state;
  float next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<float>(z >> 40) * (1.0f / 16777216.0f);
  }
};

float angle_between(const glm::vec3& a, const glm::vec3& b) {
  return std::acos(std::clamp(glm::dot(a, b), -1.0f, 1.0f));
}

class HierarchicalSolver final : public Solver {
 public:
  HierarchicalSolver(const RadiosityMesh& mesh, FormFactors& form_factors,
                     const SolverParams& params)
      : mesh_(mesh), params_(params), tree_(build_cluster_tree(mesh)) {
    state_ = initial_state(mesh, form_factors);
    const std::size_t n = tree_.nodes.size();
    node_radiosity_.assign(n, glm::vec3(0.0f));
    node_irradiance_.assign(n, glm::vec3(0.0f));
    node_form_factor_.assign(n, 0.0f);
    node_reflectance_.assign(n, 0.0f);
    for (std::size_t k = n; k-- > 0;) {
      const ClusterNode& node = tree_.nodes[k];
      if (node.is_leaf()) {
        const glm::vec3 rho = mesh.reflectance(mesh.elements[node.element]);
        node_reflectance_[k] = std::max({rho.x, rho.y, rho.z});
      } else {
        node_reflectance_[k] =
            std::max(node_reflectance_[node.child[0]], node_reflectance_[node.child[1]]);
      }
    }
    normal_cube_.assign(n, NormalCube{});
    for (std::size_t k = n; k-- > 0;) {
      const ClusterNode& node = tree_.nodes[k];
      if (node.is_leaf()) {
        const Element& e = mesh.elements[node.element];
        normal_cube_[k].positive = e.area * glm::max(e.normal, 0.0f);
        normal_cube_[k].negative = e.area * glm::max(-e.normal, 0.0f);
      } else {
        for (std::int32_t c : node.child) {
          normal_cube_[k].positive += normal_cube_[c].positive;
          normal_cube_[k].negative += normal_cube_[c].negative;
        }
      }
    }
    pull();
    offset_ = params.scene_radius * 1e-5f;
    state_.clusters = tree_.cluster_count();
    state_.nodes = tree_.nodes.size();
    update_stats();
  }

  bool finished() const override { return tree_.nodes.empty(); }

  // Edit and continue: the links stay; the new E and ρ enter the next gather, and the links
  // are revisited with the radiosities that follow from them.
  void surface_changed(int surface) override {
    for (std::size_t i = 0; i < mesh_.elements.size(); ++i) {
      const Element& e = mesh_.elements[i];
      if (e.surface == surface && e.covered) state_.radiosity[i] = glm::dvec3(mesh_.emission(e));
    }
    for (std::size_t k = tree_.nodes.size(); k-- > 0;) {
      const ClusterNode& node = tree_.nodes[k];
      if (!node.is_leaf()) {
        node_reflectance_[k] =
            std::max(node_reflectance_[node.child[0]], node_reflectance_[node.child[1]]);
      } else {
        const glm::vec3 rho = mesh_.reflectance(mesh_.elements[node.element]);
        node_reflectance_[k] = std::max({rho.x, rho.y, rho.z});
      }
    }
    state_.emitted_power = emitted_power(mesh_, state_);
    stable_ = false;
    // The residual against the edited system, before the next gather.
    for (std::size_t i = 0; i < mesh_.elements.size(); ++i) {
      const Element& e = mesh_.elements[i];
      if (e.covered) continue;
      state_.unshot[i] = glm::dvec3(mesh_.emission(e)) +
                         glm::dvec3(mesh_.reflectance(e)) * state_.irradiance[i] -
                         state_.radiosity[i];
    }
  }

  void step() override {
    if (tree_.nodes.empty()) return;
    // Step 1, the first time: the links, made from the root's link to itself, and what they
    // bring from the sources as they are.
    if (!linked_) {
      std::vector<std::pair<std::uint32_t, std::uint32_t>> accepted;
      refine_self(0, &accepted);
      links_ = make_links(accepted);
      linked_ = true;
      finish_links();
      gather();
    }
    // Step 2: B = E + ρH with what arrived, pulled up the tree.
    for (std::size_t i = 0; i < mesh_.elements.size(); ++i) {
      const Element& e = mesh_.elements[i];
      if (e.covered) continue;
      state_.radiosity[i] =
          glm::dvec3(mesh_.emission(e)) + glm::dvec3(mesh_.reflectance(e)) * state_.irradiance[i];
    }
    pull();
    // Step 3: until a pass changes almost nothing, the links are revisited with the new
    // radiosities (BF refinement).
    if (!stable_) revisit_links();
    // Step 4: gather what the new radiosities send; the residual E + ρH − B is what the next
    // step will add (the gathering solvers' "unshot"; it keeps the power balance exact).
    gather();
    ++state_.iterations;
    update_stats();
  }

 private:
  // --- The oracle ------------------------------------------------------------------------

  // Nothing of S can reach R: S lies wholly behind (or in) a flat R's plane, or the reverse,
  // or every direction between them is behind the other's normal cone.
  bool culled(const ClusterNode& r, const ClusterNode& s) const {
    const float tolerance = offset_;
    auto behind_plane = [&](const ClusterNode& flat, const ClusterNode& other) {
      float highest = -std::numeric_limits<float>::max();
      for (int c = 0; c < 8; ++c) {
        const glm::vec3 corner((c & 1) ? other.box_max.x : other.box_min.x,
                               (c & 2) ? other.box_max.y : other.box_min.y,
                               (c & 4) ? other.box_max.z : other.box_min.z);
        highest = std::max(highest, glm::dot(flat.cone_axis, corner) - flat.plane_offset);
      }
      return highest <= tolerance;
    };
    if (r.planar && behind_plane(r, s)) return true;
    if (s.planar && behind_plane(s, r)) return true;
    const glm::vec3 between = s.center - r.center;
    const float distance = glm::length(between);
    if (distance <= r.radius + s.radius) return false;
    const glm::vec3 direction = between / distance;
    const float spread = std::asin(std::min(1.0f, (r.radius + s.radius) / distance));
    constexpr float kQuarter = std::numbers::pi_v<float> / 2;
    auto facing_away = [&](const ClusterNode& n, const glm::vec3& towards) {
      if (n.cone_cos <= 0.0f) return false;
      return angle_between(n.cone_axis, towards) - spread >= kQuarter + std::acos(n.cone_cos);
    };
    return facing_away(r, direction) || facing_away(s, -direction);
  }

  // The largest cosine a node's normals can make with directions within `spread` of `towards`.
  static float max_cosine(const ClusterNode& n, const glm::vec3& towards, float spread) {
    if (n.cone_cos <= 0.0f) return 1.0f;
    const float angle = angle_between(n.cone_axis, towards) - spread - std::acos(n.cone_cos);
    return angle <= 0.0f ? 1.0f : std::max(0.0f, std::cos(angle));
  }

  // An upper bound of F(R → S) from the nodes' bounds (infinite where their spheres overlap).
  float form_factor_bound(const ClusterNode& r, const ClusterNode& s) const {
    const glm::vec3 between = s.center - r.center;
    const float distance = glm::length(between);
    const float gap = distance - r.radius - s.radius;
    if (!(gap > 0.0f)) return std::numeric_limits<float>::infinity();
    const glm::vec3 direction = between / distance;
    const float spread = std::asin(std::min(1.0f, (r.radius + s.radius) / distance));
    return s.area * max_cosine(r, direction, spread) * max_cosine(s, -direction, spread) /
           (std::numbers::pi_v<float> * gap * gap);
  }

  float brightness(std::uint32_t node) const {
    const glm::vec3 b = node_radiosity_[node];
    return b.x + b.y + b.z;
  }

  // Whether the link R ← S may stay as it is.
  bool acceptable(std::uint32_t ri, std::uint32_t si) const {
    const ClusterNode& r = tree_.nodes[ri];
    const ClusterNode& s = tree_.nodes[si];
    if (r.is_leaf() && s.is_leaf()) return true;
    if (!r.is_leaf() && r.cone_cos < kReceiverConeCos) return false;
    // Overlapping nodes have no bound: a link between them stays only while its source is
    // dark (at first, surfaces not lit yet), to be revisited once it is lit.
    const float bound = form_factor_bound(r, s);
    const double b = brightness(si);
    if (!std::isfinite(bound)) return b <= 0.0;
    const double error =
        static_cast<double>(node_reflectance_[ri]) * b * r.area * std::min(bound, 1.0f);
    return error <= params_.hierarchical_threshold * emitted_total();
  }

  double emitted_total() const {
    return state_.emitted_power.x + state_.emitted_power.y + state_.emitted_power.z;
  }

  // Which side of a rejected link to split: a receiver too curved to receive as one, else the
  // larger of the two (a leaf cannot be split).
  bool split_receiver(const ClusterNode& r, const ClusterNode& s) const {
    if (r.is_leaf()) return false;
    if (s.is_leaf()) return true;
    if (r.cone_cos < kReceiverConeCos) return true;
    return r.radius >= s.radius;
  }

  void refine(std::uint32_t ri, std::uint32_t si,
              std::vector<std::pair<std::uint32_t, std::uint32_t>>* accepted) const {
    const ClusterNode& r = tree_.nodes[ri];
    const ClusterNode& s = tree_.nodes[si];
    if (culled(r, s)) return;
    if (acceptable(ri, si)) {
      accepted->emplace_back(ri, si);
      return;
    }
    if (split_receiver(r, s)) {
      for (std::int32_t c : r.child) refine(static_cast<std::uint32_t>(c), si, accepted);
    } else {
      for (std::int32_t c : s.child) refine(ri, static_cast<std::uint32_t>(c), accepted);
    }
  }

  // A node's light on itself: between its children, and within each.
  void refine_self(std::uint32_t node,
                   std::vector<std::pair<std::uint32_t, std::uint32_t>>* accepted) const {
    const ClusterNode& n = tree_.nodes[node];
    if (n.is_leaf() || n.planar) return;  // a flat node does not see itself
    const auto a = static_cast<std::uint32_t>(n.child[0]);
    const auto b = static_cast<std::uint32_t>(n.child[1]);
    refine(a, b, accepted);
    refine(b, a, accepted);
    refine_self(a, accepted);
    refine_self(b, accepted);
  }

  // --- Form factors of links -------------------------------------------------------------

  std::uint32_t leaf_at(const ClusterNode& n, float u) const {
    const auto first = tree_.cumulative_area.begin() + n.first_leaf;
    const auto last = first + n.leaf_count;
    const float before = n.first_leaf > 0 ? tree_.cumulative_area[n.first_leaf - 1] : 0.0f;
    const float target = before + u * (*(last - 1) - before);
    const auto it = std::upper_bound(first, last, target);
    const std::size_t index =
        std::min<std::size_t>(it - tree_.cumulative_area.begin(), n.first_leaf + n.leaf_count - 1);
    return tree_.leaf_elements[index];
  }

  glm::vec3 point_in(const Element& e, float u, float v) const {
    const auto& p = mesh_.positions;
    if (e.vertex_count == 4) {
      const glm::vec3 a = p[e.vertices[0]], b = p[e.vertices[1]], c = p[e.vertices[2]],
                      d = p[e.vertices[3]];
      return (1 - u) * (1 - v) * a + u * (1 - v) * b + u * v * c + (1 - u) * v * d;
    }
    const bool fold = u + v > 1.0f;
    const float s = fold ? 1.0f - u : u, t = fold ? 1.0f - v : v;
    const glm::vec3 a = p[e.vertices[0]];
    return a + s * (p[e.vertices[1]] - a) + t * (p[e.vertices[2]] - a);
  }

  bool visible(const glm::vec3& x, const glm::vec3& nx, const glm::vec3& y,
               const glm::vec3& ny) const {
    if (params_.rays == nullptr) return true;
    const glm::vec3 origin = x + offset_ * nx;
    const glm::vec3 target = y + offset_ * ny;
    return !params_.rays->occluded(origin, target - origin, 0.0f, 0.9999f);
  }

  // T's area projected on the plane across `towards` (from T's side): exact for a flat node,
  // and for a curved one Σ over the axes of its area facing each way times the direction's
  // component (its normals' "ambient cube"; never 0 where some of T faces that way).
  float projected_area(std::uint32_t t, const glm::vec3& towards) const {
    const ClusterNode& n = tree_.nodes[t];
    if (n.cone_cos >= 0.95f) return n.area * std::max(0.0f, glm::dot(n.cone_axis, towards));
    const NormalCube& cube = normal_cube_[t];
    float sum = 0.0f;
    for (int a = 0; a < 3; ++a) {
      sum += towards[a] > 0.0f ? cube.positive[a] * towards[a] : cube.negative[a] * -towards[a];
    }
    return sum;
  }

  // Lambert's exact factor from the point x (normal nx) to element e.
  double leaf_factor(const glm::vec3& x, const glm::vec3& nx, const Element& e) const {
    glm::dvec3 polygon[4];
    for (int c = 0; c < e.vertex_count; ++c)
      polygon[c] = glm::dvec3(mesh_.positions[e.vertices[c]]);
    return point_to_polygon_form_factor(glm::dvec3(x), glm::dvec3(nx),
                                        std::span<const glm::dvec3>(polygon, e.vertex_count),
                                        glm::dvec3(e.normal));
  }

  // The unoccluded F from the point x (normal nx) to node T: Lambert's exact formula for an
  // element; a node small against its distance is a small source of its projected area; a
  // larger one is the sum of its children.
  double point_to_node(const glm::vec3& x, const glm::vec3& nx, std::uint32_t t) const {
    const ClusterNode& n = tree_.nodes[t];
    if (n.is_leaf()) return leaf_factor(x, nx, mesh_.elements[n.element]);
    const glm::vec3 d = n.center - x;
    const float d2 = glm::dot(d, d);
    if (n.radius * n.radius < 0.0625f * d2) {  // radius under a quarter of the distance
      const float length = std::sqrt(d2);
      const glm::vec3 w = d / length;
      const float cosine = glm::dot(nx, w);
      if (cosine <= 0.0f) return 0.0;
      const float projected = projected_area(t, -w);
      return cosine * projected / (std::numbers::pi_v<float> * d2 + projected);
    }
    return point_to_node(x, nx, static_cast<std::uint32_t>(n.child[0])) +
           point_to_node(x, nx, static_cast<std::uint32_t>(n.child[1]));
  }

  // F(R → S): the unoccluded factor at stratified points x on R's elements (by area), averaged
  // (point_to_node: no sampling noise in the geometry), times the visible share of S seen
  // from them: each x is paired with a point y on an element of S (by area), and one ray
  // between them counts with that element's point-to-polygon factor as its weight.
  float link_form_factor(std::uint32_t ri, std::uint32_t si) const {
    const ClusterNode& r = tree_.nodes[ri];
    const ClusterNode& s = tree_.nodes[si];
    const int n = std::max(1, params_.link_rays);
    PairRandom rng{(static_cast<std::uint64_t>(ri) << 32) ^ si ^ 0x5DEECE66Dull};
    double unoccluded = 0.0, weight = 0.0, visible_weight = 0.0;
    // The geometry at n stratified element centres of R, as the other back ends take it: a
    // leaf's factors to a partition of the scene then sum to exactly 1, where random points
    // near a shared edge would scatter them by ±15 %. A leaf needs it once.
    const int centres = r.is_leaf() ? 1 : n;
    for (int k = 0; k < centres; ++k) {
      const Element& re = mesh_.elements[leaf_at(r, (k + rng.next()) / centres)];
      unoccluded += s.is_leaf() ? leaf_factor(re.center, re.normal, mesh_.elements[s.element])
                                : point_to_node(re.center, re.normal, si);
    }
    unoccluded /= centres;
    if (!(unoccluded > 0.0)) return 0.0f;
    // Visibility: rays from R's element centres to random points on S's elements, each
    // weighted by the integrand. A pair facing away tells nothing, and a cluster may face x with
    // few of its elements: pairs are drawn until n count, or 4n were tried.
    int counted = 0, trials = 0;
    double occluded = 0.0;  // Σ of the integrand over the pairs that were blocked
    const int side = std::max(1, static_cast<int>(std::lround(std::sqrt(n))));
    for (int k = 0; k < 4 * n && counted < n; ++k) {
      ++trials;
      const Element& re = mesh_.elements[leaf_at(r, ((k % n) + rng.next()) / n)];
      const glm::vec3 x = re.center;
      // The source's strata run in another order, so that pairs do not line up.
      const int ks = (k * 7 + 3) % n;
      const Element& se = mesh_.elements[leaf_at(s, (ks + rng.next()) / n)];
      // On a leaf source, jittered strata of a side × side grid over the element.
      const int cell = k % (side * side);
      const glm::vec3 y = s.is_leaf() ? point_in(se, (cell % side + rng.next()) / side,
                                                 (cell / side + rng.next()) / side)
                                      : point_in(se, rng.next(), rng.next());
      // The pair's weight is the form factor's integrand cos θ cos θ' / r²: points behind the
      // receiver's plane (which the exact factor has already clipped away) must not count
      // as shadow.
      const glm::vec3 d = y - x;
      const float r2 = glm::dot(d, d);
      const double g = static_cast<double>(std::max(0.0f, glm::dot(d, re.normal))) *
                       std::max(0.0f, -glm::dot(d, se.normal)) / (static_cast<double>(r2) * r2);
      if (!(g > 0.0)) continue;
      ++counted;
      weight += g;
      if (visible(x, re.normal, y, se.normal))
        visible_weight += g;
      else
        occluded += g;
    }
    // No sample in front: no evidence of a way through (as the ray-cast back end decides);
    // none blocked, or all: the exact factor, or none of it.
    if (!(weight > 0.0) || visible_weight == 0.0) return 0.0f;
    if (occluded == 0.0) return static_cast<float>(unoccluded);
    // Partly blocked: the exact factor less a Monte Carlo estimate of its blocked part (the
    // pairs are uniform over S's area, so each stands for A_S / π of the integral). The ratio
    // visible / all, the obvious estimate, is biased low with few rays: near pairs, which
    // weigh most, are also the likeliest to be unblocked (−2.4 % on the Cornell floor at 4
    // rays against 64).
    const double blocked = occluded * s.area / (std::numbers::pi * trials);
    return static_cast<float>(std::clamp(unoccluded - blocked, 0.0, unoccluded));
  }

  std::vector<Link> make_links(const std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs) {
    std::vector<Link> links(pairs.size());
    tbb::parallel_for(std::size_t{0}, pairs.size(), [&](std::size_t k) {
      links[k] =
          Link{pairs[k].first, pairs[k].second, link_form_factor(pairs[k].first, pairs[k].second)};
    });
    std::erase_if(links, [](const Link& l) { return !(l.form_factor > 0.0f); });
    return links;
  }

  // Each node's Σ F over its own links, for the normalisation in gather().
  void finish_links() {
    std::fill(node_form_factor_.begin(), node_form_factor_.end(), 0.0f);
    for (const Link& l : links_) node_form_factor_[l.receiver] += l.form_factor;
  }

  // BF refinement with the current radiosities: a link the oracle now rejects is replaced by
  // its refinement. Stable once a pass changes fewer than 1 % of the links.
  void revisit_links() {
    std::vector<Link> kept;
    kept.reserve(links_.size());
    std::vector<std::pair<std::uint32_t, std::uint32_t>> accepted;
    std::size_t replaced = 0;
    for (const Link& l : links_) {
      if (acceptable(l.receiver, l.source)) {
        kept.push_back(l);
        continue;
      }
      ++replaced;
      const ClusterNode& r = tree_.nodes[l.receiver];
      const ClusterNode& s = tree_.nodes[l.source];
      if (split_receiver(r, s)) {
        for (std::int32_t c : r.child) refine(static_cast<std::uint32_t>(c), l.source, &accepted);
      } else {
        for (std::int32_t c : s.child) refine(l.receiver, static_cast<std::uint32_t>(c), &accepted);
      }
    }
    std::vector<Link> added = make_links(accepted);
    kept.insert(kept.end(), added.begin(), added.end());
    links_ = std::move(kept);
    finish_links();
    stable_ = replaced <= links_.size() / 100;
  }

  // --- Gather, push, pull ----------------------------------------------------------------

  // H and the residual for the current B (which gather leaves as it is).
  void gather() {
    std::fill(node_irradiance_.begin(), node_irradiance_.end(), glm::vec3(0.0f));
    for (const Link& l : links_) {
      node_irradiance_[l.receiver] += l.form_factor * node_radiosity_[l.source];
    }
    // Push: what a node received reaches all its leaves; so does its share of the form
    // factors, whose sum over a leaf's ancestors and itself is at most 1 for exact factors.
    // Sampled ones may exceed it by noise, and then what arrives is scaled down, so that no
    // element ever receives more than the brightest source could give it.
    std::vector<float> total_factor(node_form_factor_);
    for (std::size_t k = 0; k < tree_.nodes.size(); ++k) {
      const ClusterNode& node = tree_.nodes[k];
      if (node.is_leaf()) continue;
      for (std::int32_t c : node.child) {
        node_irradiance_[c] += node_irradiance_[k];
        total_factor[c] += total_factor[k];
      }
    }
    for (std::size_t k = 0; k < tree_.nodes.size(); ++k) {
      const ClusterNode& node = tree_.nodes[k];
      if (!node.is_leaf()) continue;
      const std::size_t i = static_cast<std::size_t>(node.element);
      const Element& e = mesh_.elements[i];
      const double scale = total_factor[k] > 1.0f ? 1.0 / total_factor[k] : 1.0;
      state_.irradiance[i] = state_.direct_irradiance[i] + glm::dvec3(node_irradiance_[k]) * scale;
      state_.unshot[i] = glm::dvec3(mesh_.emission(e)) +
                         glm::dvec3(mesh_.reflectance(e)) * state_.irradiance[i] -
                         state_.radiosity[i];
    }
  }

  // Pull: a node's radiosity is the area-weighted mean of its children's.
  void pull() {
    for (std::size_t k = tree_.nodes.size(); k-- > 0;) {
      const ClusterNode& node = tree_.nodes[k];
      if (node.is_leaf()) {
        node_radiosity_[k] = glm::vec3(state_.radiosity[static_cast<std::size_t>(node.element)]);
        continue;
      }
      const ClusterNode& a = tree_.nodes[node.child[0]];
      const ClusterNode& b = tree_.nodes[node.child[1]];
      node_radiosity_[k] =
          (a.area * node_radiosity_[node.child[0]] + b.area * node_radiosity_[node.child[1]]) /
          std::max(node.area, 1e-30f);
    }
  }

  void update_stats() {
    state_.links = links_.size();
    state_.hierarchy_bytes = tree_.bytes() + links_.capacity() * sizeof(Link) +
                             node_radiosity_.capacity() * sizeof(glm::vec3) * 2 +
                             node_form_factor_.capacity() * sizeof(float) * 2 +
                             normal_cube_.capacity() * sizeof(NormalCube);
  }

  const RadiosityMesh& mesh_;
  SolverParams params_;
  ClusterTree tree_;
  std::vector<Link> links_;
  std::vector<glm::vec3> node_radiosity_;   // area-weighted mean B of each node's leaves
  std::vector<glm::vec3> node_irradiance_;  // what each node's own links bring
  std::vector<float> node_form_factor_;     // Σ F of each node's own links
  std::vector<float> node_reflectance_;     // the largest ρ channel of any of its leaves
  std::vector<NormalCube> normal_cube_;
  float offset_ = 1e-5f;
  bool linked_ = false;
  bool stable_ = false;
};

}  // namespace

std::unique_ptr<Solver> make_hierarchical_solver(const RadiosityMesh& mesh,
                                                 FormFactors& form_factors,
                                                 const SolverParams& params) {
  return std::make_unique<HierarchicalSolver>(mesh, form_factors, params);
}

}  // namespace radlab
