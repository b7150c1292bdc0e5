// Estimating a hierarchical link's form factor (see hierarchical_solver.cpp for the links).

#include "radiosity/form_factors/link_form_factor.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>

#include <glm/geometric.hpp>

#include "radiosity/form_factors/polygon_form_factor.h"
#include "radiosity/form_factors/split_mix.h"

namespace radlab {

std::uint32_t LinkFormFactor::leaf_at(const ClusterNode& n, float u) const {
  const auto first = tree_.cumulative_area.begin() + n.first_leaf;
  const auto last = first + n.leaf_count;
  const float before = n.first_leaf > 0 ? tree_.cumulative_area[n.first_leaf - 1] : 0.0f;
  const float target = before + u * (*(last - 1) - before);
  const auto it = std::upper_bound(first, last, target);
  const std::size_t index =
      std::min<std::size_t>(it - tree_.cumulative_area.begin(), n.first_leaf + n.leaf_count - 1);
  return tree_.leaf_elements[index];
}

glm::vec3 LinkFormFactor::point_in(const Element& e, float u, float v) const {
  return point_on_element(mesh_, e, u, v);
}

bool LinkFormFactor::visible(const glm::vec3& x, const glm::vec3& nx, const glm::vec3& y,
                             const glm::vec3& ny) const {
  if (rays_ == nullptr) return true;
  const glm::vec3 origin = x + offset_ * nx;
  const glm::vec3 target = y + offset_ * ny;
  return !rays_->occluded(origin, target - origin, 0.0f, 0.9999f);
}

// Lambert's exact factor from the point x (normal nx) to element e.
double LinkFormFactor::leaf_factor(const glm::vec3& x, const glm::vec3& nx,
                                   const Element& e) const {
  double sum = 0.0;
  for_each_exact_polygon(mesh_, e, [&](std::span<const glm::dvec3> polygon, glm::dvec3 normal) {
    sum += point_to_polygon_form_factor(glm::dvec3(x), glm::dvec3(nx), polygon, normal);
  });
  return sum;
}

// F(R → S), averaged over R, from `rays` pairs of points: x an element centre of R (by
// area), y uniform over S. From a leaf source, Lambert's exact factor at the centres less a
// Monte Carlo estimate of its blocked part; from a cluster, the Monte Carlo estimate of the
// visible factor itself.
float LinkFormFactor::operator()(std::uint32_t ri, std::uint32_t si, std::uint32_t rays) const {
  const ClusterNode& r = tree_.nodes[ri];
  const ClusterNode& s = tree_.nodes[si];
  const int n = static_cast<int>(std::max(1u, rays));
  SplitMix rng{(static_cast<std::uint64_t>(ri) << 32) ^ si ^ 0x5DEECE66Dull};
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

}  // namespace radlab
