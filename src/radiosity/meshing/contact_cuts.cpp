#include "radiosity/meshing/contact_cuts.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <utility>

#include <glm/geometric.hpp>

namespace radlab {
namespace {

using SharedEdge = std::pair<std::uint32_t, std::uint32_t>;
SharedEdge shared_edge(std::uint32_t a, std::uint32_t b) {
  return a < b ? SharedEdge{a, b} : SharedEdge{b, a};
}
constexpr SharedEdge kNoEdge{0xffffffffu, 0xffffffffu};

// A face's plane: normal · x = offset, the normal unit.
struct Plane {
  glm::dvec3 normal{0.0};
  double offset = 0.0;
};

// Faces that stand across a surface at least this steeply cut it (|cos| between the normals
// under this): a partition's faces stand at 90°, where a ball's facets near the floor it rests
// on lie almost flat and leave it whole.
constexpr double kMostCosine = 0.5;
constexpr std::size_t kMostPlanesAnElement = 4;
// A plane within this share of an element's size of a corner passes through that corner: no
// piece thinner than that.
constexpr double kSnap = 0.02;

// The planes found, one each however many elements' rays met it.
class PlaneSet {
 public:
  int find_or_add(glm::dvec3 normal, double offset, double tolerance) {
    // One sign whichever side the face was met from: the largest component positive.
    int axis = 0;
    for (int i = 1; i < 3; ++i)
      if (std::fabs(normal[i]) > std::fabs(normal[axis])) axis = i;
    if (normal[axis] < 0.0) normal = -normal, offset = -offset;
    // The earliest plane found that matches, among those of about this offset (a model's
    // thousands of crossed elements would otherwise each search every plane).
    int found = -1;
    for (auto it = by_offset_.lower_bound(offset - tolerance);
         it != by_offset_.end() && it->first <= offset + tolerance; ++it) {
      if (glm::dot(planes_[static_cast<std::size_t>(it->second)].normal, normal) > 1.0 - 1e-6 &&
          (found < 0 || it->second < found))
        found = it->second;
    }
    if (found >= 0) return found;
    planes_.push_back({normal, offset});
    const int added = static_cast<int>(planes_.size()) - 1;
    by_offset_.emplace(offset, added);
    return added;
  }
  const Plane& operator[](int i) const { return planes_[static_cast<std::size_t>(i)]; }

 private:
  std::vector<Plane> planes_;
  std::multimap<double, int> by_offset_;  // each plane's index by its offset
};

// Step 1: the planes of the faces that an element's edge rays meet (each edge both ways, as
// elements_across_geometry traces them: pulled in a little and lifted off the surface), where
// those faces stand across it.
std::vector<int> planes_across(const RadiosityMesh& mesh, const Element& e, const RayQueries& rays,
                               PlaneSet* planes) {
  std::vector<int> found;
  const double size = std::sqrt(static_cast<double>(e.area));
  for (int c = 0; c < e.vertex_count; ++c) {
    for (int way = 0; way < 2; ++way) {
      glm::vec3 a = mesh.positions[e.vertices[c]];
      glm::vec3 b = mesh.positions[e.vertices[(c + 1) % e.vertex_count]];
      if (way == 1) std::swap(a, b);
      const glm::vec3 a_in = a + 0.02f * (e.center - a), b_in = b + 0.02f * (e.center - b);
      const float length = glm::length(b_in - a_in);
      if (!(length > 0.0f)) continue;
      const glm::vec3 origin = a_in + 0.01f * length * e.normal;
      const glm::vec3 direction = (b_in - a_in) / length;
      RayHit hit;
      if (!rays.intersect(origin, direction, 0.0f, length, &hit)) continue;
      const glm::dvec3 normal(hit.geometric_normal);
      if (!(std::fabs(glm::dot(normal, glm::dvec3(e.normal))) < kMostCosine)) continue;
      const glm::dvec3 at = glm::dvec3(origin) + static_cast<double>(hit.t) * glm::dvec3(direction);
      const int id = planes->find_or_add(normal, glm::dot(normal, at), 1e-3 * size);
      if (std::find(found.begin(), found.end(), id) == found.end() &&
          found.size() < kMostPlanesAnElement)
        found.push_back(id);
    }
  }
  return found;
}

// Where each vertex of an element's pieces lies on the element's own edges (the edges it
// shares with its neighbours): its corners on two, a cut's vertex on one, a vertex inside
// (where two cuts cross) on none.
using EdgesOf = std::vector<std::pair<std::uint32_t, SharedEdge>>;

EdgesOf corner_edges(const Element& e) {
  EdgesOf out;
  for (int c = 0; c < e.vertex_count; ++c) {
    const std::uint32_t v = e.vertices[c];
    out.emplace_back(v, shared_edge(e.vertices[(c + e.vertex_count - 1) % e.vertex_count], v));
    out.emplace_back(v, shared_edge(v, e.vertices[(c + 1) % e.vertex_count]));
  }
  return out;
}

SharedEdge common_edge(const EdgesOf& edges, std::uint32_t a, std::uint32_t b) {
  for (const auto& [v, edge] : edges) {
    if (v != a) continue;
    for (const auto& [w, other] : edges)
      if (w == b && other == edge) return edge;
  }
  return kNoEdge;
}

class Cutter {
 public:
  Cutter(RadiosityMesh* out, const PlaneSet& planes) : out_(out), planes_(planes) {}

  // Splits the convex polygon by plane `p` into its two sides; false where the plane leaves
  // it whole (all of it within the snap of one side).
  bool split(const std::vector<std::uint32_t>& polygon, int p, double snap, EdgesOf* edges,
             std::vector<std::uint32_t>* above, std::vector<std::uint32_t>* below) {
    const Plane& plane = planes_[p];
    const std::size_t n = polygon.size();
    std::vector<int> side(n);
    bool any_above = false, any_below = false;
    for (std::size_t i = 0; i < n; ++i) {
      const double d =
          glm::dot(plane.normal, glm::dvec3(out_->positions[polygon[i]])) - plane.offset;
      side[i] = d > snap ? 1 : d < -snap ? -1 : 0;
      any_above = any_above || side[i] > 0;
      any_below = any_below || side[i] < 0;
    }
    if (!any_above || !any_below) return false;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = (i + 1) % n;
      if (side[i] >= 0) above->push_back(polygon[i]);
      if (side[i] <= 0) below->push_back(polygon[i]);
      if (side[i] * side[j] < 0) {
        const std::uint32_t x = crossing(polygon[i], polygon[j], p, edges);
        above->push_back(x);
        below->push_back(x);
      }
    }
    return true;
  }

  // The new vertices on an element's edge, by their position along it from its smaller index.
  std::vector<std::pair<double, std::uint32_t>> points_on(const SharedEdge& edge) const {
    const auto it = on_edge_.find(edge);
    return it == on_edge_.end() ? std::vector<std::pair<double, std::uint32_t>>{} : it->second;
  }
  double along(const SharedEdge& edge, std::uint32_t v) const {
    const glm::dvec3 a(out_->positions[edge.first]), b(out_->positions[edge.second]);
    const glm::dvec3 d = b - a;
    return glm::dot(glm::dvec3(out_->positions[v]) - a, d) / glm::dot(d, d);
  }

 private:
  // Where plane p crosses the edge from a to b: on an element's own edge, computed from that
  // edge's ends so that the neighbour across it, cut by the same plane, gets the same vertex.
  std::uint32_t crossing(std::uint32_t a, std::uint32_t b, int p, EdgesOf* edges) {
    const SharedEdge own = common_edge(*edges, a, b);
    const bool on_element_edge = own != kNoEdge;
    const SharedEdge ends = on_element_edge ? own : shared_edge(a, b);
    const auto key = std::make_tuple(ends.first, ends.second, p, on_element_edge);
    auto it = made_.find(key);
    if (it == made_.end()) {
      const Plane& plane = planes_[p];
      const glm::dvec3 from(out_->positions[ends.first]), to(out_->positions[ends.second]);
      const double t = std::clamp(
          (plane.offset - glm::dot(plane.normal, from)) / glm::dot(plane.normal, to - from), 0.0,
          1.0);
      const auto x = static_cast<std::uint32_t>(out_->positions.size());
      out_->positions.push_back(glm::vec3(from + t * (to - from)));
      it = made_.emplace(key, x).first;
      if (on_element_edge) on_edge_[own].emplace_back(t, x);
    }
    if (on_element_edge) edges->emplace_back(it->second, own);
    return it->second;
  }

  RadiosityMesh* out_;
  const PlaneSet& planes_;
  std::map<std::tuple<std::uint32_t, std::uint32_t, int, bool>, std::uint32_t> made_;
  std::map<SharedEdge, std::vector<std::pair<double, std::uint32_t>>> on_edge_;
};

// A piece between two faces of the solid that cut its element, facing away from it on both
// sides along one cut's normal: inside that solid (the ceiling's strip over a partition whose
// box has no bottom face, which the covered probes, looking down its hollow to the floor,
// take for visible).
bool inside_solid(const Element& piece, const std::vector<int>& cuts, const PlaneSet& planes,
                  const RayQueries& rays) {
  const float size = std::sqrt(piece.area);
  const glm::vec3 origin = piece.center + 1e-3f * size * piece.normal;
  for (int p : cuts) {
    glm::vec3 across = glm::vec3(planes[p].normal);
    across -= glm::dot(across, piece.normal) * piece.normal;
    const float length = glm::length(across);
    if (!(length > 0.0f)) continue;
    across /= length;
    bool shut = true;
    for (const float way : {1.0f, -1.0f}) {
      RayHit hit;
      shut = shut && rays.intersect(origin, way * across, 0.0f, 4.0f * size, &hit) &&
             glm::dot(hit.geometric_normal, way * across) > 0.0f;
    }
    if (shut) return true;
  }
  return false;
}

// The polygon with the new vertices that lie on its element edges (from the neighbours' cuts
// or its own) taken into its outline, in order.
std::vector<std::uint32_t> with_edge_points(const std::vector<std::uint32_t>& polygon,
                                            const EdgesOf& edges, const Cutter& cutter) {
  std::vector<std::uint32_t> out;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t a = polygon[i], b = polygon[(i + 1) % n];
    out.push_back(a);
    const SharedEdge edge = common_edge(edges, a, b);
    if (edge == kNoEdge) continue;
    std::vector<std::pair<double, std::uint32_t>> points = cutter.points_on(edge);
    if (points.empty()) continue;
    const double ta = cutter.along(edge, a), tb = cutter.along(edge, b);
    std::sort(points.begin(), points.end());
    if (tb < ta) std::reverse(points.begin(), points.end());
    for (const auto& [t, v] : points) {
      if (v == a || v == b) continue;
      if ((t - ta) * (tb - t) > 0.0) out.push_back(v);
    }
  }
  return out;
}

// Corner i of the polygon is a true corner (its neighbours not in line with it).
bool turns(const RadiosityMesh& mesh, const std::vector<std::uint32_t>& polygon, std::size_t i) {
  const std::size_t n = polygon.size();
  const glm::dvec3 p(mesh.positions[polygon[i]]);
  const glm::dvec3 u = glm::dvec3(mesh.positions[polygon[(i + n - 1) % n]]) - p;
  const glm::dvec3 w = glm::dvec3(mesh.positions[polygon[(i + 1) % n]]) - p;
  return glm::length(glm::cross(u, w)) > 1e-4 * glm::length(u) * glm::length(w);
}

// Whether the ear at corner i may be clipped: a true corner, and no other vertex on the
// diagonal that closes it (where two vertices a neighbour's cuts put on one edge lie in line
// with the corners beyond them, that diagonal would run along the edge, past them).
bool clips(const RadiosityMesh& mesh, const std::vector<std::uint32_t>& polygon, std::size_t i) {
  if (!turns(mesh, polygon, i)) return false;
  const std::size_t n = polygon.size();
  const std::size_t prev = (i + n - 1) % n, next = (i + 1) % n;
  const glm::dvec3 a(mesh.positions[polygon[prev]]);
  const glm::dvec3 d = glm::dvec3(mesh.positions[polygon[next]]) - a;
  for (std::size_t j = 0; j < n; ++j) {
    if (j == prev || j == i || j == next) continue;
    const glm::dvec3 q = glm::dvec3(mesh.positions[polygon[j]]) - a;
    const double t = glm::dot(q, d) / glm::dot(d, d);
    if (t > 0.0 && t < 1.0 && glm::length(q - t * d) <= 1e-6 * glm::length(d)) return false;
  }
  return true;
}

// A convex polygon as elements of three or four corners: whole where it is one, else triangles
// clipped at its true corners (a corner in line with its neighbours is a vertex a neighbour's
// cut put on an edge).
template <class Emit>
void emit_convex(const RadiosityMesh& mesh, std::vector<std::uint32_t> polygon, Emit&& emit) {
  auto all_turn = [&] {
    for (std::size_t i = 0; i < polygon.size(); ++i)
      if (!turns(mesh, polygon, i)) return false;
    return true;
  };
  while (polygon.size() > 4 || (polygon.size() >= 3 && !all_turn())) {
    if (polygon.size() == 3) return;  // in line: no area
    std::size_t i = 0;
    while (i < polygon.size() && !clips(mesh, polygon, i)) ++i;
    if (i == polygon.size()) return;
    const std::size_t n = polygon.size();
    emit(std::vector<std::uint32_t>{polygon[(i + n - 1) % n], polygon[i], polygon[(i + 1) % n]});
    polygon.erase(polygon.begin() + static_cast<std::ptrdiff_t>(i));
  }
  if (polygon.size() >= 3) emit(polygon);
}

}  // namespace

ContactCuts cut_along_contacts(const RadiosityMesh& mesh, const RayQueries& rays,
                               const std::vector<bool>& crossed) {
  ContactCuts out;
  out.mesh = mesh;
  if (mesh.translucent()) {
    out.crossed = crossed;
    out.uncut = crossed;
    out.inside.assign(crossed.size(), false);
    return out;
  }
  RadiosityMesh& cut = out.mesh;
  cut.shading_stencil.reset();
  cut.elements.clear();

  // Step 1: each crossed element's planes, and its pieces cut by them in turn.
  PlaneSet planes;
  Cutter cutter(&cut, planes);
  const std::size_t count = mesh.elements.size();
  std::vector<std::vector<std::vector<std::uint32_t>>> pieces(count);
  std::vector<EdgesOf> edges(count);
  std::vector<char> was_cut(count, 0);
  std::vector<std::vector<int>> planes_of(count);
  for (std::size_t k = 0; k < count; ++k) {
    const Element& e = mesh.elements[k];
    if (e.is_grouped()) continue;
    edges[k] = corner_edges(e);
    pieces[k].push_back(
        std::vector<std::uint32_t>(e.vertices.begin(), e.vertices.begin() + e.vertex_count));
    const bool hangs = std::any_of(e.hanging.begin(), e.hanging.end(),
                                   [](std::uint32_t v) { return v != Element::kNoVertex; });
    if (!crossed[k] || e.covered || hangs) continue;
    const double snap = kSnap * std::sqrt(static_cast<double>(e.area));
    planes_of[k] = planes_across(mesh, e, rays, &planes);
    for (int p : planes_of[k]) {
      std::vector<std::vector<std::uint32_t>> next;
      for (const std::vector<std::uint32_t>& piece : pieces[k]) {
        std::vector<std::uint32_t> above, below;
        if (cutter.split(piece, p, snap, &edges[k], &above, &below)) {
          next.push_back(std::move(above));
          next.push_back(std::move(below));
          was_cut[k] = 1;
        } else {
          next.push_back(piece);
        }
      }
      pieces[k] = std::move(next);
    }
  }
  if (std::none_of(was_cut.begin(), was_cut.end(), [](char c) { return c != 0; })) {
    out.mesh = mesh;
    out.crossed = crossed;
    out.uncut = crossed;
    out.inside.assign(crossed.size(), false);
    return out;
  }

  // Step 2: patch by patch, so that patches keep contiguous element ranges, every element or
  // its pieces, each with the new vertices on its edges.
  std::vector<std::uint32_t> parent_of;
  for (Patch& patch : cut.patches) {
    const std::uint32_t first = patch.first_element, last = first + patch.element_count;
    patch.first_element = static_cast<std::uint32_t>(cut.elements.size());
    for (std::uint32_t k = first; k < last; ++k) {
      const Element& e = mesh.elements[k];
      auto keep = [&](const Element& element) {
        cut.elements.push_back(element);
        parent_of.push_back(k);
        out.crossed.push_back(crossed[k]);
        out.uncut.push_back(crossed[k] && !was_cut[k]);
        out.inside.push_back(was_cut[k] && inside_solid(element, planes_of[k], planes, rays));
      };
      const bool hangs = std::any_of(e.hanging.begin(), e.hanging.end(),
                                     [](std::uint32_t v) { return v != Element::kNoVertex; });
      if (e.is_grouped() || hangs) {
        keep(e);
        continue;
      }
      for (const std::vector<std::uint32_t>& piece : pieces[k]) {
        emit_convex(cut, with_edge_points(piece, edges[k], cutter),
                    [&](const std::vector<std::uint32_t>& polygon) {
                      Element c = e;
                      c.covered = false;
                      c.vertex_count = static_cast<int>(polygon.size());
                      std::copy(polygon.begin(), polygon.end(), c.vertices.begin());
                      compute_element_geometry(cut, &c);
                      if (c.area > 1e-9f * e.area) keep(c);
                    });
      }
    }
    patch.element_count = static_cast<std::uint32_t>(cut.elements.size()) - patch.first_element;
  }
  for (auto [from, to] : {std::pair{&mesh.element_albedo_scale, &cut.element_albedo_scale},
                          std::pair{&mesh.element_emission_scale, &cut.element_emission_scale}}) {
    if (from->empty()) continue;
    to->clear();
    for (std::uint32_t p : parent_of) to->push_back((*from)[p]);
  }
  out.cut = static_cast<std::size_t>(std::count(was_cut.begin(), was_cut.end(), 1));
  return out;
}

}  // namespace radlab
