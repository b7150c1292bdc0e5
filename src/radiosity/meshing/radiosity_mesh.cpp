#include "radiosity/meshing/radiosity_mesh.h"

#include "radiosity/meshing/element_textures.h"
#include "radiosity/meshing/translucent_mesh.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <unordered_map>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace radlab {
namespace {

// ---------------------------------------------------------------------------------------------
// Faces: the input's triangles, with pairs that form planar convex quads merged back.

struct Face {
  std::array<glm::vec3, 4> corners;
  int count = 3;
  SourceFace source;  // the surface's triangles it was made of
};

// Zero-area faces (three collinear or equal corners, as exporters do write) have no normal:
// normalizing their zero cross product gives NaN, which would spread into form factors,
// vertex normals and the display. They get `fallback` instead; with no area they receive and
// shoot nothing anyway.
glm::vec3 unit_or(const glm::vec3& v, const glm::vec3& fallback = glm::vec3(0.0f, 0.0f, 1.0f)) {
  const float length = glm::length(v);
  return length > 0.0f && std::isfinite(length) ? v / length : fallback;
}

glm::vec3 triangle_normal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  return unit_or(glm::cross(b - a, c - a));
}

bool convex_quad(const std::array<glm::vec3, 4>& q, const glm::vec3& normal) {
  for (int i = 0; i < 4; ++i) {
    const glm::vec3 e0 = q[(i + 1) % 4] - q[i];
    const glm::vec3 e1 = q[(i + 2) % 4] - q[(i + 1) % 4];
    if (glm::dot(glm::cross(e0, e1), normal) <= 0.0f) return false;
  }
  return true;
}

// If triangles t0 and t1 share an edge (walked in opposite directions) and together make a
// planar convex quad, returns it counter-clockwise.
bool merge_into_quad(const std::array<glm::vec3, 3>& t0, const std::array<glm::vec3, 3>& t1,
                     std::array<glm::vec3, 4>* quad) {
  const glm::vec3 n0 = triangle_normal(t0[0], t0[1], t0[2]);
  const glm::vec3 n1 = triangle_normal(t1[0], t1[1], t1[2]);
  // A zero-area triangle never joins a quad: its normal says nothing about planarity.
  if (glm::length(glm::cross(t0[1] - t0[0], t0[2] - t0[0])) == 0.0f ||
      glm::length(glm::cross(t1[1] - t1[0], t1[2] - t1[0])) == 0.0f || glm::dot(n0, n1) < 0.9999f)
    return false;
  for (int i = 0; i < 3; ++i) {
    const glm::vec3& a = t0[i];
    const glm::vec3& b = t0[(i + 1) % 3];
    for (int j = 0; j < 3; ++j) {
      if (t1[j] == b && t1[(j + 1) % 3] == a) {
        const glm::vec3& d = t1[(j + 2) % 3];
        *quad = {a, d, b, t0[(i + 2) % 3]};
        return convex_quad(*quad, n0);
      }
    }
  }
  return false;
}

std::vector<Face> faces_of(const Surface& s) {
  std::vector<Face> faces;
  auto corners = [&](std::size_t t) {
    const glm::uvec3 i = s.triangles[t];
    return std::array<glm::vec3, 3>{s.positions[i.x], s.positions[i.y], s.positions[i.z]};
  };
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const auto t0 = corners(t);
    Face face;
    if (t + 1 < s.triangles.size() && merge_into_quad(t0, corners(t + 1), &face.corners)) {
      face.count = 4;
      face.source = {static_cast<std::uint32_t>(t), 2};
      ++t;
    } else {
      face.corners = {t0[0], t0[1], t0[2], t0[2]};
      face.count = 3;
      face.source = {static_cast<std::uint32_t>(t), 1};
    }
    faces.push_back(face);
  }
  return faces;
}

}  // namespace
}  // namespace radlab

#include "radiosity/meshing/vertex_welder.h"

namespace radlab {
namespace {

// ---------------------------------------------------------------------------------------------
// Subdivision.

void finish_element(const RadiosityMesh& mesh, Element* e) { compute_element_geometry(mesh, e); }

// Patches along an edge; clamped far above any count that could be built, so that the element
// estimate below stays finite for absurd patch sizes.
long long segments(float length, float patch_size) {
  const double n = std::ceil(static_cast<double>(length) / patch_size - 1e-4);
  return static_cast<long long>(std::clamp(n, 1.0, 1e9));
}

glm::vec3 bilinear(const std::array<glm::vec3, 4>& q, float u, float v) {
  return (1 - u) * (1 - v) * q[0] + u * (1 - v) * q[1] + u * v * q[2] + (1 - u) * v * q[3];
}

// Elements of one face with the patch (key) each belongs to; patches are made afterwards.
struct PendingElement {
  Element element;
  std::array<glm::vec3, 4> patch_corners;
  int patch_corner_count;
  long long patch_key;
  bool whole_face = false;  // the element is its face, uncut
};

void subdivide_quad(const Face& f, int nu, int nv, int ku, int kv, VertexWelder* welder,
                    std::vector<PendingElement>* out) {
  const auto& q = f.corners;
  const int NU = nu * ku, NV = nv * kv;
  const glm::vec3 normal = unit_or(glm::cross(q[2] - q[0], q[3] - q[1]));
  std::vector<std::uint32_t> grid((NU + 1) * (NV + 1));
  for (int j = 0; j <= NV; ++j) {
    for (int i = 0; i <= NU; ++i) {
      grid[j * (NU + 1) + i] = welder->add(bilinear(q, float(i) / NU, float(j) / NV), normal);
    }
  }
  for (int j = 0; j < NV; ++j) {
    for (int i = 0; i < NU; ++i) {
      PendingElement pe;
      pe.element.vertex_count = 4;
      pe.element.source = f.source;
      pe.element.vertices = {grid[j * (NU + 1) + i], grid[j * (NU + 1) + i + 1],
                             grid[(j + 1) * (NU + 1) + i + 1], grid[(j + 1) * (NU + 1) + i]};
      const int a = i / ku, b = j / kv;
      pe.patch_key = static_cast<long long>(b) * nu + a;
      pe.patch_corners = {bilinear(q, float(a) / nu, float(b) / nv),
                          bilinear(q, float(a + 1) / nu, float(b) / nv),
                          bilinear(q, float(a + 1) / nu, float(b + 1) / nv),
                          bilinear(q, float(a) / nu, float(b + 1) / nv)};
      pe.patch_corner_count = 4;
      out->push_back(pe);
    }
  }
}

void subdivide_triangle(const Face& f, int n, int k, VertexWelder* welder,
                        std::vector<PendingElement>* out) {
  const glm::vec3 p0 = f.corners[0], e1 = f.corners[1] - p0, e2 = f.corners[2] - p0;
  const glm::vec3 normal = unit_or(glm::cross(e1, e2));
  const int N = n * k;
  auto at = [&](float i, float j, int div) { return p0 + (i / div) * e1 + (j / div) * e2; };
  // Row-major over the triangular grid i + j ≤ N.
  std::vector<std::uint32_t> grid;
  std::vector<int> row_start(N + 2);
  for (int j = 0; j <= N; ++j) {
    row_start[j] = static_cast<int>(grid.size());
    for (int i = 0; i + j <= N; ++i) grid.push_back(welder->add(at(float(i), float(j), N), normal));
  }
  auto vertex = [&](int i, int j) { return grid[row_start[j] + i]; };
  auto emit = [&](std::array<glm::ivec2, 3> cell, glm::vec2 centroid) {
    PendingElement pe;
    pe.element.vertex_count = 3;
    pe.element.source = f.source;
    for (int c = 0; c < 3; ++c) pe.element.vertices[c] = vertex(cell[c].x, cell[c].y);
    // The coarse (patch) triangle holding the centroid: upward or downward.
    const glm::vec2 coarse = centroid / float(k);
    const int a = static_cast<int>(std::floor(coarse.x)),
              b = static_cast<int>(std::floor(coarse.y));
    const bool up = (coarse.x - a) + (coarse.y - b) < 1.0f;
    pe.patch_key = (static_cast<long long>(b) * (n + 1) + a) * 2 + (up ? 0 : 1);
    if (up)
      pe.patch_corners = {at(a, b, n), at(a + 1, b, n), at(a, b + 1, n), at(a, b + 1, n)};
    else
      pe.patch_corners = {at(a + 1, b, n), at(a + 1, b + 1, n), at(a, b + 1, n), at(a, b + 1, n)};
    pe.patch_corner_count = 3;
    out->push_back(pe);
  };
  for (int j = 0; j < N; ++j) {
    for (int i = 0; i + j < N; ++i) {
      emit({glm::ivec2(i, j), glm::ivec2(i + 1, j), glm::ivec2(i, j + 1)},
           glm::vec2(i + 1.0f / 3, j + 1.0f / 3));
      if (i + j + 1 < N) {
        emit({glm::ivec2(i + 1, j), glm::ivec2(i + 1, j + 1), glm::ivec2(i, j + 1)},
             glm::vec2(i + 2.0f / 3, j + 2.0f / 3));
      }
    }
  }
}

// Groups a face's elements by patch (contiguous, in first-seen order) and appends both.
void add_face(int surface, std::vector<PendingElement>& pending, RadiosityMesh* mesh) {
  std::map<long long, std::vector<PendingElement*>> by_patch;
  std::vector<long long> order;
  for (PendingElement& pe : pending) {
    auto& list = by_patch[pe.patch_key];
    if (list.empty()) order.push_back(pe.patch_key);
    list.push_back(&pe);
  }
  for (long long key : order) {
    const auto& list = by_patch[key];
    Patch patch;
    patch.surface = surface;
    patch.corners = list.front()->patch_corners;
    patch.corner_count = list.front()->patch_corner_count;
    patch.first_element = static_cast<std::uint32_t>(mesh->elements.size());
    patch.element_count = static_cast<std::uint32_t>(list.size());
    glm::vec3 weighted_center(0.0f);
    for (PendingElement* pe : list) {
      Element e = pe->element;
      e.surface = surface;
      e.patch = static_cast<int>(mesh->patches.size());
      finish_element(*mesh, &e);
      patch.area += e.area;
      weighted_center += e.area * e.center;
      mesh->elements.push_back(e);
    }
    const auto& c = patch.corners;
    if (patch.is_grouped()) {
      // No polygon: the area-weighted mean normal, and the centre of the elements.
      glm::vec3 normal_sum(0.0f);
      for (std::uint32_t i = patch.first_element; i < patch.first_element + patch.element_count;
           ++i) {
        normal_sum += mesh->elements[i].area * mesh->elements[i].normal;
      }
      patch.normal = unit_or(normal_sum, mesh->elements[patch.first_element].normal);
    } else {
      patch.normal = patch.corner_count == 4 ? unit_or(glm::cross(c[2] - c[0], c[3] - c[1]))
                                             : triangle_normal(c[0], c[1], c[2]);
    }
    patch.center = patch.area > 0.0f ? weighted_center / patch.area : c[0];
    if (patch.is_grouped() && !(patch.area > 0.0f)) {
      patch.center = mesh->elements[patch.first_element].center;
    }
    for (std::uint32_t i = patch.first_element; i < patch.first_element + patch.element_count;
         ++i) {
      for_each_polygon(*mesh, mesh->elements[i], [&](std::span<const std::uint32_t> vertices) {
        for (std::uint32_t v : vertices) {
          patch.radius = std::max(patch.radius, glm::length(mesh->positions[v] - patch.center));
        }
      });
    }
    mesh->patches.push_back(patch);
  }
}

// How one surface is split. A face longer than the patch size is cut into patches along its
// two directions (a triangle's n × n barycentric grid has n² patches), each into k × k
// elements. A face no longer than the patch size is a "small" face: it is cut only as far as
// the element size asks (k_small × k_small elements, 1 for a triangle smaller than an
// element), and small faces of one surface group with their neighbours into patches of about
// the patch size, so that a model of many small triangles gets patches and elements by its
// area, not by its triangle count.
struct PlannedFace {
  Face face;
  long long nu = 1, nv = 1;  // patches along each direction
  long long ku = 1, kv = 1;  // elements a patch along each direction
  bool small = false;
};

float longest_edge(const Face& f) {
  if (f.count == 4) {
    const auto& q = f.corners;
    return std::max({glm::length(q[1] - q[0]), glm::length(q[2] - q[3]), glm::length(q[3] - q[0]),
                     glm::length(q[2] - q[1])});
  }
  return std::max({glm::length(f.corners[1] - f.corners[0]),
                   glm::length(f.corners[2] - f.corners[1]),
                   glm::length(f.corners[0] - f.corners[2])});
}

std::vector<PlannedFace> plan_surface(const Surface& surface, float patch_size, int k) {
  const std::vector<Face> faces = faces_of(surface);
  const float element_size = patch_size / static_cast<float>(k);
  // One subdivision count for all the surface's triangles, so that shared edges are split
  // alike and no T-vertex appears between them; unless their sizes differ so much (a mesh
  // refined in one corner) that the small ones would explode into needless elements.
  float longest = 0.0f, shortest = std::numeric_limits<float>::max();
  for (const Face& f : faces) {
    if (f.count != 3) continue;
    longest = std::max(longest, longest_edge(f));
    shortest = std::min(shortest, longest_edge(f));
  }
  const bool uniform = longest <= 4.0f * shortest;
  std::vector<PlannedFace> plan;
  plan.reserve(faces.size());
  for (const Face& f : faces) {
    PlannedFace p{f};
    const auto& q = f.corners;
    if (f.count == 4) {
      const float u = std::max(glm::length(q[1] - q[0]), glm::length(q[2] - q[3]));
      const float v = std::max(glm::length(q[3] - q[0]), glm::length(q[2] - q[1]));
      p.nu = segments(u, patch_size);
      p.nv = segments(v, patch_size);
      p.small = p.nu == 1 && p.nv == 1;
      p.ku = p.small ? segments(u, element_size) : k;
      p.kv = p.small ? segments(v, element_size) : k;
    } else {
      const float length = uniform ? longest : longest_edge(f);
      p.nu = p.nv = segments(length, patch_size);
      p.small = p.nu == 1;
      p.ku = p.kv = p.small ? segments(length, element_size) : k;
    }
    plan.push_back(p);
  }
  return plan;
}

// Which group a small face joins: the patch-sized grid cell of its centroid and one of 24
// direction bins of its normal (the cube's six faces, each cut in four), so that a group's
// normals stay within about 55° of each other and a thin object's two sides never share a
// patch.
long long group_key(const Face& f, float patch_size) {
  glm::vec3 centroid(0.0f);
  for (int c = 0; c < f.count; ++c) centroid += f.corners[c];
  centroid /= static_cast<float>(f.count);
  const glm::vec3 n =
      f.count == 4 ? unit_or(glm::cross(f.corners[2] - f.corners[0], f.corners[3] - f.corners[1]))
                   : triangle_normal(f.corners[0], f.corners[1], f.corners[2]);
  const glm::vec3 a = glm::abs(n);
  const int axis = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
  const int side = n[axis] >= 0.0f ? 0 : 1;
  const int u = n[(axis + 1) % 3] >= 0.0f ? 1 : 0, v = n[(axis + 2) % 3] >= 0.0f ? 1 : 0;
  const long long bin = ((axis * 2 + side) * 2 + u) * 2 + v;
  const glm::vec3 cell = glm::floor(centroid / patch_size);
  auto h = [](float c) {
    return static_cast<long long>(std::clamp(c, -1e6f, 1e6f)) & 0x1fffff;  // 21 bits each
  };
  return (((h(cell.x) << 21 | h(cell.y)) << 21 | h(cell.z)) << 5) | bin;
}

// Within a grouped patch, whole faces smaller than an element gather into elements of about
// the element size: one per element-sized grid cell of their centroids. The patch's faces all
// lie in one normal bin, so an element's triangles face within about 55° of each other.
void group_into_elements(float element_size, std::vector<PendingElement>* group,
                         RadiosityMesh* mesh) {
  std::unordered_map<long long, std::vector<std::size_t>> cells;
  std::vector<long long> order;
  auto h = [](float c) { return static_cast<long long>(std::clamp(c, -1e6f, 1e6f)) & 0x1fffff; };
  for (std::size_t i = 0; i < group->size(); ++i) {
    const PendingElement& pe = (*group)[i];
    if (!pe.whole_face) continue;
    const Element& e = pe.element;
    glm::vec3 centroid(0.0f);
    for (int v = 0; v < e.vertex_count; ++v) centroid += mesh->positions[e.vertices[v]];
    const glm::vec3 cell =
        glm::floor(centroid / (static_cast<float>(e.vertex_count) * element_size));
    const long long key = (h(cell.x) << 42) | (h(cell.y) << 21) | h(cell.z);
    auto& members = cells[key];
    if (members.empty()) order.push_back(key);
    members.push_back(i);
  }
  std::vector<bool> absorbed(group->size(), false);
  std::vector<PendingElement> grouped;
  for (long long key : order) {
    const std::vector<std::size_t>& members = cells[key];
    if (members.size() < 2) continue;
    PendingElement pe = (*group)[members.front()];
    pe.element = Element{};
    pe.element.vertex_count = 0;
    pe.element.first_triangle = static_cast<std::uint32_t>(mesh->grouped_triangles.size());
    for (std::size_t i : members) {
      const Element& e = (*group)[i].element;
      mesh->grouped_triangles.emplace_back(e.vertices[0], e.vertices[1], e.vertices[2]);
      mesh->grouped_sources.push_back(e.source);
      if (e.vertex_count == 4) {
        mesh->grouped_triangles.emplace_back(e.vertices[0], e.vertices[2], e.vertices[3]);
        mesh->grouped_sources.push_back(e.source);
      }
      absorbed[i] = true;
    }
    pe.element.triangle_count =
        static_cast<std::uint32_t>(mesh->grouped_triangles.size()) - pe.element.first_triangle;
    grouped.push_back(pe);
  }
  for (std::size_t i = 0; i < group->size(); ++i) {
    if (!absorbed[i]) grouped.push_back((*group)[i]);
  }
  *group = std::move(grouped);
}

float effective_patch_size(const Scene& scene, const MeshingParams& params) {
  return params.patch_size > 0.0f ? params.patch_size : default_patch_size(scene);
}

}  // namespace

double estimate_element_count(const Scene& scene, const MeshingParams& params) {
  const float patch_size = effective_patch_size(scene, params);
  double count = 0.0;
  for (const Surface& surface : scene.surfaces) {
    for (const PlannedFace& p : plan_surface(surface, patch_size, params.elements_per_patch)) {
      count += static_cast<double>(p.nu) * static_cast<double>(p.nv) * static_cast<double>(p.ku) *
               static_cast<double>(p.kv);
    }
  }
  return count;
}

float default_patch_size(const Scene& scene) {
  return std::max(scene_bounds(scene).radius() * 0.2f, 1e-30f);
}

RadiosityMesh build_radiosity_mesh(const Scene& scene, const MeshingParams& params) {
  assert(params.elements_per_patch >= 1);
  // Callers check estimate_element_count against their limit first (the app does).
  assert(estimate_element_count(scene, params) < 2e9);
  const float patch_size = effective_patch_size(scene, params);
  const int k = params.elements_per_patch;
  RadiosityMesh mesh;
  VertexWelder welder(&mesh.positions, std::max(scene_bounds(scene).radius(), 1e-30f) * 1e-6f);

  for (const Light& light : scene.lights) {
    if (light.type != Light::Type::directional) mesh.lights.push_back(light);
  }
  for (std::size_t s = 0; s < scene.surfaces.size(); ++s) {
    const Surface& surface = scene.surfaces[s];
    const Material& material = scene.materials[surface.material];
    mesh.surface_reflectance.push_back(material.reflectance);
    mesh.surface_emission.push_back(material.emission * std::numbers::pi_v<float>);
    mesh.surface_transmittance.push_back(material.transmittance);

    welder.start_surface();
    // Small faces wait for their group; the rest become patches at once.
    std::unordered_map<long long, std::size_t> group_of_key;
    std::vector<std::vector<PendingElement>> groups;
    for (const PlannedFace& p : plan_surface(surface, patch_size, k)) {
      std::vector<PendingElement> pending;
      if (p.face.count == 4) {
        subdivide_quad(p.face, static_cast<int>(p.nu), static_cast<int>(p.nv),
                       static_cast<int>(p.ku), static_cast<int>(p.kv), &welder, &pending);
      } else {
        subdivide_triangle(p.face, static_cast<int>(p.nu), static_cast<int>(p.ku), &welder,
                           &pending);
      }
      if (!p.small) {
        add_face(static_cast<int>(s), pending, &mesh);
        continue;
      }
      if (p.ku == 1 && p.kv == 1) {
        for (PendingElement& pe : pending) pe.whole_face = true;
      }
      const auto [it, added] =
          group_of_key.try_emplace(group_key(p.face, patch_size), groups.size());
      if (added) groups.emplace_back();
      for (PendingElement& pe : pending) {
        pe.patch_key = 0;
        groups[it->second].push_back(pe);
      }
    }
    for (std::vector<PendingElement>& group : groups) {
      // A group of one face's elements keeps that face as its patch polygon.
      const bool one_face = std::all_of(group.begin(), group.end(), [&](const PendingElement& pe) {
        return pe.patch_corners == group.front().patch_corners;
      });
      if (!one_face) {
        for (PendingElement& pe : group) pe.patch_corner_count = 0;
        group_into_elements(patch_size / static_cast<float>(k), &group, &mesh);
      }
      add_face(static_cast<int>(s), group, &mesh);
    }
  }
  apply_element_textures(scene, &mesh);
  // Only a scene with a translucent surface keeps τ (RadiosityMesh::translucent()).
  if (std::all_of(mesh.surface_transmittance.begin(), mesh.surface_transmittance.end(),
                  [](const glm::vec3& t) { return t == glm::vec3(0.0f); }))
    mesh.surface_transmittance.clear();
  add_back_sides(&mesh);
  return mesh;
}

}  // namespace radlab
