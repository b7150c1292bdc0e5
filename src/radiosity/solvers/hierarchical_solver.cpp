// Hierarchical radiosity with clustering (Hanrahan, Salzman & Aupperle 1991; Smits, Arvo &
// Greenberg 1994; Sillion 1995). Light moves along links between nodes of one tree over the
// whole scene (radiosity/solvers/cluster_tree.h): clusters of patches near the root, pieces of
// patches below, elements at the leaves. A refinement oracle makes the links top-down, splitting a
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

#include "radiosity/form_factors/link_form_factor.h"
#include "radiosity/solvers/cluster_tree.h"
#include "radiosity/solvers/solver.h"

namespace radlab {
namespace {

// A receiver this flat (its normals within 30° of its axis) lets one irradiance stand for all
// of it (what arrives is pushed down unchanged); a more curved one only on weak links.
constexpr float kReceiverConeCos = 0.866f;

struct Link {
  std::uint32_t receiver, source;
  float form_factor;   // F(receiver → source), area-averaged over the receiver, visibility in
  std::uint32_t rays;  // what its form factor was estimated with
};

// A pair the oracle accepted, with the rays its form factor deserves.
struct AcceptedPair {
  std::uint32_t receiver, source, rays;
};

class HierarchicalSolver final : public Solver {
 public:
  HierarchicalSolver(const RadiosityMesh& mesh, FormFactors& form_factors,
                     const SolverParams& params)
      : mesh_(mesh),
        params_(params),
        tree_(build_cluster_tree(mesh)),
        link_form_factor_(mesh, tree_, params.rays, params.scene_radius * 1e-5f) {
    state_ = initial_state(mesh, form_factors, params);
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
  // Link estimates a step: small enough that a step fits the viewer's few milliseconds a
  // frame (8192 took 16 ms on a 100 000-triangle scene, and the window fell to 19 fps).
  static constexpr std::size_t kBatch = 2048;

  void estimate_pending_batch() {
    const std::size_t end = std::min(pending_.size(), pending_done_ + kBatch);
    const std::size_t first = pending_done_;
    const std::size_t old = links_.size();
    links_.resize(old + (end - first));
    tbb::parallel_for(first, end, [&](std::size_t k) {
      const AcceptedPair& p = pending_[k];
      links_[old + (k - first)] =
          Link{p.receiver, p.source, link_form_factor_(p.receiver, p.source, p.rays), p.rays};
    });
    // A link estimated at 0 stays (a few rays may all have been blocked; it is revisited as
    // its source brightens); only one that no light can cross goes.
    links_.erase(
        std::remove_if(links_.begin() + static_cast<std::ptrdiff_t>(old), links_.end(),
                       [](const Link& l) { return l.form_factor == LinkFormFactor::kNoLight; }),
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
    if (cannot_exchange_light(r, s, offset_)) return;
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

  // Each node's Σ F over its own links and its ancestors', for the normalisation in gather().
  void finish_links() {
    std::fill(node_form_factor_.begin(), node_form_factor_.end(), 0.0f);
    for (const Link& l : links_) node_form_factor_[l.receiver] += l.form_factor;
    for (std::size_t k = 0; k < tree_.nodes.size(); ++k) {
      const ClusterNode& node = tree_.nodes[k];
      if (node.is_leaf()) continue;
      for (std::int32_t c : node.child) node_form_factor_[c] += node_form_factor_[k];
    }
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
    // Push: what a node received reaches all its leaves. The form factors' sum over a leaf's
    // ancestors and itself is at most 1 where occluders block what lies behind them. Without
    // visibility (no rays) it is not: everything is seen through everything, and the sum is
    // scaled down to 1 so that energy still balances. With visibility, sampled sums pass 1
    // only by noise; scaling those down biased the solution dark (3 % on a teapot, whose
    // links to the floor it stands on are the noisiest), as sums under 1 by noise are never
    // scaled up. There what arrives is capped at the brightest element's radiosity instead:
    // with factors summing to at most 1, H = Σ F·B can never exceed it.
    glm::dvec3 brightest(0.0);
    for (std::size_t i = 0; i < mesh_.elements.size(); ++i) {
      if (!mesh_.elements[i].covered) brightest = glm::max(brightest, state_.radiosity[i]);
    }
    for (std::size_t k = 0; k < tree_.nodes.size(); ++k) {
      const ClusterNode& node = tree_.nodes[k];
      if (node.is_leaf()) continue;
      for (std::int32_t c : node.child) node_irradiance_[c] += node_irradiance_[k];
    }
    for (std::size_t k = 0; k < tree_.nodes.size(); ++k) {
      const ClusterNode& node = tree_.nodes[k];
      if (!node.is_leaf()) continue;
      const std::size_t i = static_cast<std::size_t>(node.element);
      const Element& e = mesh_.elements[i];
      const glm::dvec3 arrived = glm::dvec3(node_irradiance_[k]);
      const bool normalise = params_.rays == nullptr && node_form_factor_[k] > 1.0f;
      state_.irradiance[i] = state_.direct_irradiance[i] +
                             (normalise ? arrived / static_cast<double>(node_form_factor_[k])
                                        : glm::min(arrived, brightest));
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
  ClusterTree tree_;  // before link_form_factor_, which keeps a reference to it
  std::vector<Link> links_;
  std::vector<glm::vec3> node_radiosity_;   // area-weighted mean B of each node's leaves
  std::vector<glm::vec3> node_irradiance_;  // what each node's own links bring
  std::vector<float> node_form_factor_;     // Σ F of its links and its ancestors'
  std::vector<float> node_reflectance_;     // the largest ρ channel of any of its leaves
  LinkFormFactor link_form_factor_;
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
