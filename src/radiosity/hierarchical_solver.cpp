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

// A receiver this flat (its normals within 30° of its axis) lets one irradiance stand for all
// of it (what arrives is pushed down unchanged); a more curved one only on weak links.
constexpr float kReceiverConeCos = 0.866f;

// A link's form factor where its receiver lies wholly behind a leaf source or the reverse.
constexpr float kNoLight = -1.0f;

struct Link {
  std::uint32_t receiver, source;
  float form_factor;   // F(receiver → source), area-averaged over the receiver, visibility in
  std::uint32_t rays;  // what its form factor was estimated with
};

// A pair the oracle accepted, with the rays its form factor deserves.
struct AcceptedPair {
  std::uint32_t receiver, source, rays;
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
    next_radiosity_ = state_.radiosity;
    pull(state_.radiosity);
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

  // A step is a batch of link estimates while there are some to make (so that the viewer's
  // frames stay short), else one iteration: B = E + ρH, pulled up the tree, the links
  // revisited with it until they are stable, then a gather. Until an iteration's new links
  // are all in, the state keeps the last iteration's B and residual.
  void step() override {
    if (tree_.nodes.empty()) return;
    // The first time: the links, refined from the root's link to itself, and what they bring
    // from the sources as they are.
    if (!linked_) {
      refine_self(0, &pending_);
      linked_ = true;
      first_gather_due_ = true;
    }
    if (!pending_.empty()) {
      estimate_pending_batch();
      if (!pending_.empty()) return;
      finish_links();
      if (first_gather_due_) {
        first_gather_due_ = false;
        gather();
        update_stats();
      } else {
        complete_iteration();
      }
      return;
    }
    for (std::size_t i = 0; i < mesh_.elements.size(); ++i) {
      const Element& e = mesh_.elements[i];
      next_radiosity_[i] = e.covered ? state_.radiosity[i]
                                     : glm::dvec3(mesh_.emission(e)) +
                                           glm::dvec3(mesh_.reflectance(e)) * state_.irradiance[i];
    }
    pull(next_radiosity_);
    // BF refinement: until a pass changes almost nothing, the links are revisited with the
    // new radiosities; the new ones are estimated in the next steps.
    if (!stable_) revisit_links();
    if (pending_.empty()) {
      finish_links();
      complete_iteration();
    }
  }

 private:
  static constexpr std::size_t kBatch = 8192;  // link estimates a step

  void estimate_pending_batch() {
    const std::size_t end = std::min(pending_.size(), pending_done_ + kBatch);
    const std::size_t first = pending_done_;
    const std::size_t old = links_.size();
    links_.resize(old + (end - first));
    tbb::parallel_for(first, end, [&](std::size_t k) {
      const AcceptedPair& p = pending_[k];
      links_[old + (k - first)] =
          Link{p.receiver, p.source, link_form_factor(p.receiver, p.source, p.rays), p.rays};
    });
    // A link estimated at 0 stays (a few rays may all have been blocked; it is revisited as
    // its source brightens); only one that no light can cross goes.
    links_.erase(std::remove_if(links_.begin() + static_cast<std::ptrdiff_t>(old), links_.end(),
                                [](const Link& l) { return l.form_factor == kNoLight; }),
                 links_.end());
    pending_done_ = end;
    if (pending_done_ == pending_.size()) {
      pending_.clear();
      pending_.shrink_to_fit();
      pending_done_ = 0;
    }
  }

  // The iteration's end: its B becomes the state's, and what it sends is gathered. The
  // residual E + ρH − B is what the next iteration will add (the gathering solvers'
  // "unshot"; it keeps the power balance exact).
  void complete_iteration() {
    state_.radiosity = next_radiosity_;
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
  // The power the link R ← S could carry wrong, over what the oracle allows it: 0 for a dark
  // source (at first, every surface not lit yet: its link stays as coarse as it is, to be
  // revisited once the source is lit), infinite for overlapping nodes (they have no bound).
  // A curved receiver gets one irradiance for all its elements, however they face: it is
  // allowed a sixteenth of what a flat one is.
  double link_error(std::uint32_t ri, std::uint32_t si) const {
    const ClusterNode& r = tree_.nodes[ri];
    const ClusterNode& s = tree_.nodes[si];
    const double b = brightness(si);
    if (b <= 0.0) return 0.0;
    const float bound = form_factor_bound(r, s);
    if (!std::isfinite(bound)) return std::numeric_limits<double>::infinity();
    const double error =
        static_cast<double>(node_reflectance_[ri]) * b * r.area * std::min(bound, 1.0f);
    const bool flat = r.is_leaf() || r.cone_cos >= kReceiverConeCos;
    const double allowed =
        params_.hierarchical_threshold * emitted_total() * (flat ? 1.0 : 1.0 / 16);
    return allowed > 0.0 ? error / allowed : std::numeric_limits<double>::infinity();
  }

  // Whether the link R ← S may stay as it is: two elements always may.
  bool acceptable(std::uint32_t ri, std::uint32_t si) const {
    if (tree_.nodes[ri].is_leaf() && tree_.nodes[si].is_leaf()) return true;
    return link_error(ri, si) <= 1.0;
  }

  // The rays a link's visibility deserves: all of --link-rays for one that carries as much as
  // the oracle allows, fewer (down to 1) for weaker ones, whose noise matters less.
  std::uint32_t rays_for(std::uint32_t ri, std::uint32_t si) const {
    const double share = std::min(1.0, link_error(ri, si));
    const int n = std::max(1, params_.link_rays);
    return static_cast<std::uint32_t>(std::clamp(static_cast<int>(std::ceil(n * share)), 1, n));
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

  void refine(std::uint32_t ri, std::uint32_t si, std::vector<AcceptedPair>* accepted) const {
    const ClusterNode& r = tree_.nodes[ri];
    const ClusterNode& s = tree_.nodes[si];
    if (culled(r, s)) return;
    if (acceptable(ri, si)) {
      accepted->push_back(AcceptedPair{ri, si, rays_for(ri, si)});
      return;
    }
    if (split_receiver(r, s)) {
      for (std::int32_t c : r.child) refine(static_cast<std::uint32_t>(c), si, accepted);
    } else {
      for (std::int32_t c : s.child) refine(ri, static_cast<std::uint32_t>(c), accepted);
    }
  }

  // A node's light on itself: between its children, and within each.
  void refine_self(std::uint32_t node, std::vector<AcceptedPair>* accepted) const {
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

  // Lambert's exact factor from the point x (normal nx) to element e.
  double leaf_factor(const glm::vec3& x, const glm::vec3& nx, const Element& e) const {
    glm::dvec3 polygon[4];
    for (int c = 0; c < e.vertex_count; ++c)
      polygon[c] = glm::dvec3(mesh_.positions[e.vertices[c]]);
    return point_to_polygon_form_factor(glm::dvec3(x), glm::dvec3(nx),
                                        std::span<const glm::dvec3>(polygon, e.vertex_count),
                                        glm::dvec3(e.normal));
  }

  // F(R → S), averaged over R, from `rays` pairs of points: x an element centre of R (by
  // area), y uniform over S. From a leaf source, Lambert's exact factor at the centres less a
  // Monte Carlo estimate of its blocked part; from a cluster, the Monte Carlo estimate of the
  // visible factor itself.
  float link_form_factor(std::uint32_t ri, std::uint32_t si, std::uint32_t rays) const {
    const ClusterNode& r = tree_.nodes[ri];
    const ClusterNode& s = tree_.nodes[si];
    const int n = static_cast<int>(std::max(1u, rays));
    PairRandom rng{(static_cast<std::uint64_t>(ri) << 32) ^ si ^ 0x5DEECE66Dull};
    double unoccluded = 0.0;
    // The geometry at n stratified element centres of R, as the other back ends take it: a
    // leaf's factors to a partition of the scene then sum to exactly 1, where random points
    // near a shared edge would scatter them by ±15 %. A leaf needs it once.
    if (s.is_leaf()) {
      const int centres = r.is_leaf() ? 1 : n;
      for (int k = 0; k < centres; ++k) {
        const Element& re = mesh_.elements[leaf_at(r, (k + rng.next()) / centres)];
        unoccluded += leaf_factor(re.center, re.normal, mesh_.elements[s.element]);
      }
      unoccluded /= centres;
      if (!(unoccluded > 0.0)) return kNoLight;
    }
    // Visibility: rays from R's element centres to points uniform over S's area (an element
    // by area, Latin-hypercube strata within a leaf source). The blocked pairs' integrand
    // cos θ cos θ' / (π r²), times A_S over the number of pairs, is taken off the
    // exact factor: unbiased at any n. The ratio visible / all, the obvious estimate, is
    // not: with few rays it tends to the visible share of the area, and near pairs, which
    // weigh most, are the likeliest to be unblocked (the Cornell floor came out 3.5 % dark
    // at 4 rays, 14 % at 1).
    // A cluster may face x with few of its elements: it gets twice the pairs (only those that
    // face each other cost a ray). The number of pairs is fixed beforehand: drawn until some
    // count faced each other, the blocked share would come out 40 % high for a cluster half
    // facing away (E[1/tries] is not 1/E[tries]).
    const int trials = s.is_leaf() ? n : 2 * n;
    int counted = 0;
    double occluded = 0.0, seen = 0.0;  // Σ cos θ cos θ' / r² over blocked and clear pairs
    for (int k = 0; k < trials; ++k) {
      const int stratum = k % n;
      const Element& re = mesh_.elements[leaf_at(r, (stratum + rng.next()) / n)];
      const glm::vec3 x = re.center;
      // The source's strata run in another order, so that pairs do not line up.
      const int ks = (stratum * 7 + 3) % n;
      const Element& se = mesh_.elements[leaf_at(s, (ks + rng.next()) / n)];
      const int kv = (stratum * 5 + 1) % n;
      const glm::vec3 y = s.is_leaf()
                              ? point_in(se, (stratum + rng.next()) / n, (kv + rng.next()) / n)
                              : point_in(se, rng.next(), rng.next());
      const glm::vec3 d = y - x;
      const float r2 = glm::dot(d, d);
      const double g = static_cast<double>(std::max(0.0f, glm::dot(d, re.normal))) *
                       std::max(0.0f, -glm::dot(d, se.normal)) / (static_cast<double>(r2) * r2);
      if (!(g > 0.0)) continue;
      ++counted;
      if (visible(x, re.normal, y, se.normal))
        seen += g;
      else
        occluded += g;
    }
    // No pair in front: no evidence of a way through (as the ray-cast back end decides).
    if (counted == 0) return 0.0f;
    const double per_pair = s.area / (std::numbers::pi * trials);
    // From a cluster the whole factor is the estimate: approximations of a cluster's projected
    // area from its bounds came out 7 % low on the Cornell box, which no ray count mends.
    if (!s.is_leaf()) return static_cast<float>(std::min(1.0, seen * per_pair));
    return static_cast<float>(std::clamp(unoccluded - occluded * per_pair, 0.0, unoccluded));
  }

  // Each node's Σ F over its own links, for the normalisation in gather().
  void finish_links() {
    std::fill(node_form_factor_.begin(), node_form_factor_.end(), 0.0f);
    for (const Link& l : links_) node_form_factor_[l.receiver] += l.form_factor;
  }

  // BF refinement with the current radiosities: a link the oracle now rejects is replaced by
  // its refinement, one that now deserves more rays is estimated again. Stable once a pass
  // changes fewer than 1 % of the links.
  void revisit_links() {
    std::vector<Link> kept;
    kept.reserve(links_.size());
    std::size_t replaced = 0;
    for (const Link& l : links_) {
      if (acceptable(l.receiver, l.source)) {
        // A link that now carries more than its rays were drawn for is estimated again.
        const std::uint32_t rays = rays_for(l.receiver, l.source);
        if (rays > 2 * l.rays) {
          pending_.push_back(AcceptedPair{l.receiver, l.source, rays});
          ++replaced;
        } else {
          kept.push_back(l);
        }
        continue;
      }
      ++replaced;
      const ClusterNode& r = tree_.nodes[l.receiver];
      const ClusterNode& s = tree_.nodes[l.source];
      if (split_receiver(r, s)) {
        for (std::int32_t c : r.child) refine(static_cast<std::uint32_t>(c), l.source, &pending_);
      } else {
        for (std::int32_t c : s.child) refine(l.receiver, static_cast<std::uint32_t>(c), &pending_);
      }
    }
    links_ = std::move(kept);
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

  // Pull: a node's radiosity is the area-weighted mean of its children's; a leaf's is `b`'s.
  void pull(const std::vector<glm::dvec3>& b) {
    for (std::size_t k = tree_.nodes.size(); k-- > 0;) {
      const ClusterNode& node = tree_.nodes[k];
      if (node.is_leaf()) {
        node_radiosity_[k] = glm::vec3(b[static_cast<std::size_t>(node.element)]);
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
                             node_form_factor_.capacity() * sizeof(float) * 2;
  }

  const RadiosityMesh& mesh_;
  SolverParams params_;
  ClusterTree tree_;
  std::vector<Link> links_;
  std::vector<glm::vec3> node_radiosity_;   // area-weighted mean B of each node's leaves
  std::vector<glm::vec3> node_irradiance_;  // what each node's own links bring
  std::vector<float> node_form_factor_;     // Σ F of each node's own links
  std::vector<float> node_reflectance_;     // the largest ρ channel of any of its leaves
  float offset_ = 1e-5f;
  std::vector<glm::dvec3> next_radiosity_;  // the iteration's B until its links are in
  std::vector<AcceptedPair> pending_;       // links to estimate, pending_done_ of them done
  std::size_t pending_done_ = 0;
  bool first_gather_due_ = false;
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
