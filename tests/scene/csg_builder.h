#pragma once
// CSG solids built in code for the tests (the files' schema is tested through the loader).
#include <cmath>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "scene/csg/csg.h"

namespace radlab::csg_test {

class CsgBuilder {
 public:
  int sphere(glm::vec3 center, float radius, int material = 0) {
    CsgPrimitive p;
    p.kind = CsgPrimitive::Kind::sphere;
    p.center = center;
    p.radius = radius;
    p.bounds = {center - radius, center + radius};
    return add(std::move(p), material);
  }
  int box(glm::vec3 lo, glm::vec3 hi, int material = 0) {
    CsgPrimitive p;
    p.kind = CsgPrimitive::Kind::box;
    p.lo = lo;
    p.hi = hi;
    p.bounds = {lo, hi};
    return add(std::move(p), material);
  }
  int cylinder(glm::vec3 base, glm::vec3 axis, float height, float radius, int material = 0) {
    return axial(CsgPrimitive::Kind::cylinder, base, axis, height, radius, material);
  }
  int cone(glm::vec3 base, glm::vec3 axis, float height, float radius, int material = 0) {
    return axial(CsgPrimitive::Kind::cone, base, axis, height, radius, material);
  }
  int op(CsgNode::Op kind, std::vector<int> children) {
    CsgNode n;
    n.op = kind;
    n.children = std::move(children);
    nodes_.push_back(std::move(n));
    return static_cast<int>(nodes_.size()) - 1;
  }
  int unite(std::vector<int> c) { return op(CsgNode::Op::union_of, std::move(c)); }
  int intersect(std::vector<int> c) { return op(CsgNode::Op::intersection_of, std::move(c)); }
  int subtract(std::vector<int> c) { return op(CsgNode::Op::difference_of, std::move(c)); }

  // The solid with `root` as its tree, placed by `world`.
  CsgSolid solid(int root, const glm::mat4& world = glm::mat4(1.0f), int resolution = 64) const {
    CsgSolid s;
    s.name = "csg";
    s.primitives = primitives_;
    copy(root, &s);
    s.to_world = world;
    s.to_local = glm::inverse(world);
    s.normal_to_world = glm::transpose(glm::inverse(glm::mat3(world)));
    s.resolution = resolution;
    assign_csg_signs(&s);
    return s;
  }

 private:
  int add(CsgPrimitive p, int material) {
    p.material = material;
    primitives_.push_back(std::move(p));
    CsgNode n;
    n.primitive = static_cast<int>(primitives_.size()) - 1;
    nodes_.push_back(std::move(n));
    return static_cast<int>(nodes_.size()) - 1;
  }
  int axial(CsgPrimitive::Kind kind, glm::vec3 base, glm::vec3 axis, float height, float radius,
            int material) {
    CsgPrimitive p;
    p.kind = kind;
    p.base = base;
    p.axis = glm::normalize(axis);
    p.height = height;
    p.radius = radius;
    const glm::vec3 top = base + height * p.axis;
    p.bounds = {glm::min(base, top) - radius, glm::max(base, top) + radius};
    return add(std::move(p), material);
  }
  // Depth first from the root, so that the root lands at nodes[0].
  int copy(int node, CsgSolid* s) const {
    const int index = static_cast<int>(s->nodes.size());
    s->nodes.push_back(nodes_[node]);
    std::vector<int> children;
    for (int c : nodes_[node].children) children.push_back(copy(c, s));
    s->nodes[index].children = std::move(children);
    return index;
  }

  std::vector<CsgPrimitive> primitives_;
  std::vector<CsgNode> nodes_;
};

}  // namespace radlab::csg_test
