#include "radiosity/solvers/cluster_tree.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace radlab {
namespace {

class TreeBuilder {
 public:
  explicit TreeBuilder(const RadiosityMesh& mesh, ClusterTree* tree) : mesh_(mesh), tree_(tree) {}

  void build() {
    std::vector<std::uint32_t> patches;
    for (std::uint32_t p = 0; p < mesh_.patches.size(); ++p) {
      if (valid_elements(p) > 0) patches.push_back(p);
    }
    tree_->leaf_of_element.assign(mesh_.elements.size(), -1);
    if (patches.empty()) return;
    tree_->nodes.reserve(2 * mesh_.elements.size());
    tree_->leaf_elements.reserve(mesh_.elements.size());
    build_clusters(patches, 0, patches.size());
    finish_bounds();
  }

 private:
  bool valid(std::uint32_t i) const {
    const Element& e = mesh_.elements[i];
    return !e.covered && e.area > 0.0f;
  }

  std::size_t valid_elements(std::uint32_t p) const {
    const Patch& patch = mesh_.patches[p];
    std::size_t n = 0;
    for (std::uint32_t i = patch.first_element; i < patch.first_element + patch.element_count; ++i)
      n += valid(i) ? 1 : 0;
    return n;
  }

  std::int32_t new_node() {
    tree_->nodes.emplace_back();
    tree_->nodes.back().first_leaf = static_cast<std::uint32_t>(tree_->leaf_elements.size());
    return static_cast<std::int32_t>(tree_->nodes.size() - 1);
  }

  // The axis along which a set of points spreads most.
  template <typename Point>
  static int longest_axis(std::size_t count, Point&& point) {
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
    for (std::size_t i = 0; i < count; ++i) {
      lo = glm::min(lo, point(i));
      hi = glm::max(hi, point(i));
    }
    const glm::vec3 extent = hi - lo;
    return extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
  }

  // Clusters of patches[lo, hi): split at the median of their centres until one patch is left.
  std::int32_t build_clusters(std::vector<std::uint32_t>& patches, std::size_t lo, std::size_t hi) {
    if (hi - lo == 1) return build_patch(patches[lo]);
    const std::int32_t node = new_node();
    const int axis =
        longest_axis(hi - lo, [&](std::size_t i) { return mesh_.patches[patches[lo + i]].center; });
    const std::size_t mid = lo + (hi - lo) / 2;
    std::nth_element(patches.begin() + lo, patches.begin() + mid, patches.begin() + hi,
                     [&](std::uint32_t a, std::uint32_t b) {
                       return mesh_.patches[a].center[axis] < mesh_.patches[b].center[axis];
                     });
    const std::int32_t left = build_clusters(patches, lo, mid);
    const std::int32_t right = build_clusters(patches, mid, hi);
    tree_->nodes[node].child[0] = left;
    tree_->nodes[node].child[1] = right;
    return node;
  }

  std::int32_t build_patch(std::uint32_t p) {
    const Patch& patch = mesh_.patches[p];
    const std::size_t start = tree_->leaf_elements.size();
    for (std::uint32_t i = patch.first_element; i < patch.first_element + patch.element_count; ++i)
      if (valid(i)) tree_->leaf_elements.push_back(i);
    const std::size_t end = tree_->leaf_elements.size();
    // The elements are in leaf_elements already; the nodes below only reorder their range.
    const std::int32_t node = build_pieces(start, end);
    return node;
  }

  // Pieces of one patch: leaf_elements[lo, hi), split at the median of the element centres.
  std::int32_t build_pieces(std::size_t lo, std::size_t hi) {
    tree_->nodes.emplace_back();
    const std::int32_t node = static_cast<std::int32_t>(tree_->nodes.size() - 1);
    tree_->nodes[node].first_leaf = static_cast<std::uint32_t>(lo);
    tree_->nodes[node].leaf_count = static_cast<std::uint32_t>(hi - lo);
    auto& leaves = tree_->leaf_elements;
    tree_->nodes[node].patch = mesh_.elements[leaves[lo]].patch;
    if (hi - lo == 1) {
      tree_->nodes[node].element = static_cast<std::int32_t>(leaves[lo]);
      tree_->leaf_of_element[leaves[lo]] = node;
      return node;
    }
    const int axis =
        longest_axis(hi - lo, [&](std::size_t i) { return mesh_.elements[leaves[lo + i]].center; });
    const std::size_t mid = lo + (hi - lo) / 2;
    std::nth_element(leaves.begin() + lo, leaves.begin() + mid, leaves.begin() + hi,
                     [&](std::uint32_t a, std::uint32_t b) {
                       return mesh_.elements[a].center[axis] < mesh_.elements[b].center[axis];
                     });
    const std::int32_t left = build_pieces(lo, mid);
    const std::int32_t right = build_pieces(mid, hi);
    tree_->nodes[node].child[0] = left;
    tree_->nodes[node].child[1] = right;
    return node;
  }

  // Bottom-up (children come after parents): boxes, areas, normal cones, planes, leaf ranges.
  void finish_bounds() {
    auto& nodes = tree_->nodes;
    for (std::size_t k = nodes.size(); k-- > 0;) {
      ClusterNode& n = nodes[k];
      if (n.is_leaf()) {
        const Element& e = mesh_.elements[n.element];
        n.box_min = glm::vec3(std::numeric_limits<float>::max());
        n.box_max = glm::vec3(std::numeric_limits<float>::lowest());
        for_each_polygon(mesh_, e, [&](std::span<const std::uint32_t> vertices) {
          for (std::uint32_t v : vertices) {
            n.box_min = glm::min(n.box_min, mesh_.positions[v]);
            n.box_max = glm::max(n.box_max, mesh_.positions[v]);
          }
        });
        n.area = e.area;
        n.cone_axis = e.normal;
        n.cone_cos = 1.0f;
        // A grouped element's triangles need not lie in one plane: its cone holds them all.
        for_each_corner(mesh_, e, [&](std::uint32_t, float area, glm::vec3 normal, glm::vec3) {
          if (area > 0.0f) n.cone_cos = std::min(n.cone_cos, glm::dot(normal, e.normal));
        });
        n.planar = n.cone_cos > 1.0f - 1e-6f;
        if (n.planar) n.cone_cos = 1.0f;
        n.plane_offset = glm::dot(e.normal, e.center);
        n.leaf_count = 1;
      } else {
        const ClusterNode& a = nodes[n.child[0]];
        const ClusterNode& b = nodes[n.child[1]];
        n.first_leaf = a.first_leaf;
        n.leaf_count = a.leaf_count + b.leaf_count;
        n.box_min = glm::min(a.box_min, b.box_min);
        n.box_max = glm::max(a.box_max, b.box_max);
        n.area = a.area + b.area;
        if (a.patch != b.patch) n.patch = -1;
        merge_cones(a, b, &n);
      }
      n.center = 0.5f * (n.box_min + n.box_max);
      n.radius = 0.5f * glm::length(n.box_max - n.box_min);
    }
    tree_->cumulative_area.resize(tree_->leaf_elements.size());
    float sum = 0.0f;
    for (std::size_t i = 0; i < tree_->leaf_elements.size(); ++i) {
      sum += mesh_.elements[tree_->leaf_elements[i]].area;
      tree_->cumulative_area[i] = sum;
    }
  }

  static float half_angle(float cosine) { return std::acos(std::clamp(cosine, -1.0f, 1.0f)); }

  // The cone around the area-weighted mean axis that holds both children's cones.
  static void merge_cones(const ClusterNode& a, const ClusterNode& b, ClusterNode* n) {
    const glm::vec3 sum = a.area * a.cone_axis + b.area * b.cone_axis;
    const float length = glm::length(sum);
    if (!(length > 1e-6f * (a.area + b.area))) {
      n->cone_axis = a.cone_axis;
      n->cone_cos = -1.0f;
    } else {
      n->cone_axis = sum / length;
      float widest = 0.0f;
      for (const ClusterNode* c : {&a, &b}) {
        widest = std::max(
            widest, half_angle(glm::dot(n->cone_axis, c->cone_axis)) + half_angle(c->cone_cos));
      }
      n->cone_cos = widest >= 3.14159265f ? -1.0f : std::cos(widest);
    }
    const float scale = std::max(glm::length(n->box_max - n->box_min), 1e-30f);
    n->planar = a.planar && b.planar && glm::dot(a.cone_axis, b.cone_axis) > 1.0f - 1e-6f &&
                std::abs(a.plane_offset - b.plane_offset) <= 1e-5f * scale;
    if (n->planar) {
      n->cone_axis = a.cone_axis;
      n->cone_cos = 1.0f;
      n->plane_offset = a.plane_offset;
    }
  }

  const RadiosityMesh& mesh_;
  ClusterTree* tree_;
};

}  // namespace

namespace {

float angle_between(const glm::vec3& a, const glm::vec3& b) {
  return std::acos(std::clamp(glm::dot(a, b), -1.0f, 1.0f));
}

// The largest cosine a node's normals can make with directions within `spread` of `towards`.
float max_cosine(const ClusterNode& n, const glm::vec3& towards, float spread) {
  if (n.cone_cos <= 0.0f) return 1.0f;
  const float angle = angle_between(n.cone_axis, towards) - spread - std::acos(n.cone_cos);
  return angle <= 0.0f ? 1.0f : std::max(0.0f, std::cos(angle));
}

}  // namespace

bool cannot_exchange_light(const ClusterNode& r, const ClusterNode& s, float tolerance) {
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

float form_factor_bound(const ClusterNode& r, const ClusterNode& s) {
  const glm::vec3 between = s.center - r.center;
  const float distance = glm::length(between);
  const float gap = distance - r.radius - s.radius;
  if (!(gap > 0.0f)) return std::numeric_limits<float>::infinity();
  const glm::vec3 direction = between / distance;
  const float spread = std::asin(std::min(1.0f, (r.radius + s.radius) / distance));
  return s.area * max_cosine(r, direction, spread) * max_cosine(s, -direction, spread) /
         (std::numbers::pi_v<float> * gap * gap);
}

std::size_t ClusterTree::cluster_count() const {
  return static_cast<std::size_t>(
      std::count_if(nodes.begin(), nodes.end(), [](const ClusterNode& n) { return n.patch < 0; }));
}

std::size_t ClusterTree::bytes() const {
  return nodes.capacity() * sizeof(ClusterNode) + leaf_elements.capacity() * 4 +
         leaf_of_element.capacity() * 4 + cumulative_area.capacity() * 4;
}

ClusterTree build_cluster_tree(const RadiosityMesh& mesh) {
  ClusterTree tree;
  TreeBuilder(mesh, &tree).build();
  return tree;
}

}  // namespace radlab
