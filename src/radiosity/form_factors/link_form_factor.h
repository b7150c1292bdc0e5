#pragma once

#include <cstdint>

#include <glm/vec3.hpp>

#include "radiosity/meshing/radiosity_mesh.h"
#include "radiosity/solvers/cluster_tree.h"
#include "scene/ray_queries.h"

namespace radlab {

// The form factor of a hierarchical link R ← S: F(R → S), averaged over R, visibility in,
// estimated from a given number of point pairs. Deterministic: a pair always draws the same
// samples, whatever the thread or the order.
class LinkFormFactor {
 public:
  // A link no light can cross: its receiver lies wholly behind a leaf source, or the reverse.
  static constexpr float kNoLight = -1.0f;

  // `rays` null: nothing occludes. `offset`: how far ray ends are lifted off their surfaces.
  LinkFormFactor(const RadiosityMesh& mesh, const ClusterTree& tree, const RayQueries* rays,
                 float offset)
      : mesh_(mesh), tree_(tree), rays_(rays), offset_(offset) {}

  float operator()(std::uint32_t receiver, std::uint32_t source, std::uint32_t rays) const;

 private:
  std::uint32_t leaf_at(const ClusterNode& n, float u) const;
  glm::vec3 point_in(const Element& e, float u, float v) const;
  bool visible(const glm::vec3& x, const glm::vec3& nx, const glm::vec3& y,
               const glm::vec3& ny) const;
  double leaf_factor(const glm::vec3& x, const glm::vec3& nx, const Element& e) const;

  const RadiosityMesh& mesh_;
  const ClusterTree& tree_;
  const RayQueries* rays_;
  float offset_;
};

}  // namespace radlab
