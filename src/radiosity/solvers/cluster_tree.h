#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "radiosity/meshing/radiosity_mesh.h"

namespace radlab {

// The hierarchy that hierarchical radiosity links across (Hanrahan, Salzman & Aupperle 1991,
// with the clusters of Smits, Arvo & Greenberg 1994 and Sillion 1995 above the surfaces): a
// binary tree whose leaves are the mesh's uncovered elements. Near the root a node is a
// cluster of patches, split along the longest axis of their centres' box; below the level
// where a node holds one patch it is a piece of that patch, split the same way over its
// elements. Nodes are stored parent before child, so a forward loop visits the tree top-down
// (push) and a backward loop bottom-up (pull).
struct ClusterNode {
  glm::vec3 box_min{0.0f}, box_max{0.0f};  // of its elements' vertices
  glm::vec3 center{0.0f};                  // of the box
  float radius = 0.0f;                     // half the box's diagonal
  float area = 0.0f;                       // Σ element area
  // Every element normal n has n·cone_axis ≥ cone_cos: the node is as flat as this says.
  glm::vec3 cone_axis{0.0f, 0.0f, 1.0f};
  float cone_cos = 1.0f;
  // All its elements lie in one plane (n·x = plane_offset with n = cone_axis).
  bool planar = false;
  float plane_offset = 0.0f;
  std::uint32_t first_leaf = 0;  // its elements are leaf_elements[first_leaf, +leaf_count)
  std::uint32_t leaf_count = 0;
  std::int32_t child[2] = {-1, -1};
  std::int32_t patch = -1;    // the one patch all its elements belong to, else −1
  std::int32_t element = -1;  // a leaf's element, else −1
  bool is_leaf() const { return child[0] < 0; }
};

struct ClusterTree {
  std::vector<ClusterNode> nodes;  // nodes[0] is the root (when there is any element)
  std::vector<std::uint32_t> leaf_elements;
  std::vector<std::int32_t> leaf_of_element;  // per element: its leaf node, −1 if covered
  std::vector<float> cumulative_area;  // over leaf_elements: Σ area up to and including each
  // Nodes holding more than one patch.
  std::size_t cluster_count() const;
  std::size_t bytes() const;
};

// Nothing of S can reach R, nor the reverse: S lies wholly behind (or in) a flat R's plane
// (within `tolerance`), or the reverse, or every direction between them lies behind one's
// normal cone. Conservative: false whenever some light might pass.
bool cannot_exchange_light(const ClusterNode& r, const ClusterNode& s, float tolerance);

// An upper bound of F(R → S) from the nodes' bounding spheres, areas and normal cones;
// infinite where the spheres overlap.
float form_factor_bound(const ClusterNode& r, const ClusterNode& s);

// The tree over `mesh`'s uncovered elements of positive area.
ClusterTree build_cluster_tree(const RadiosityMesh& mesh);

}  // namespace radlab
