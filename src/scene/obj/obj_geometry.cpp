// From checked polygons to radlab's world-space surfaces: one for each group and material,
// polygons fanned into triangles, flat normals where the file gives none.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <unordered_map>
#include <utility>

#include <glm/geometric.hpp>

#include "scene/finite.h"
#include "scene/obj/obj_model.h"

namespace radlab {
namespace {

// As the glTF loader's test: a sliver is kept, a triangle with (numerically) collinear corners
// or non-finite area is not.
bool has_area(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::vec3 e1 = b - a, e2 = c - a;
  const float scale = std::max(glm::dot(e1, e1), glm::dot(e2, e2));
  const glm::vec3 n = glm::cross(e1, e2);
  return std::isfinite(glm::dot(n, n)) && glm::dot(n, n) > 1e-14f * scale * scale && scale > 0.0f;
}

glm::vec3 polygon_normal(const ObjModel& m, const ObjPolygon& p) {
  glm::dvec3 n(0.0);
  for (std::size_t k = 0; k < p.count; ++k) {
    const glm::dvec3 a(m.positions[m.corners[p.first + k].position]);
    const glm::dvec3 b(m.positions[m.corners[p.first + (k + 1) % p.count].position]);
    n +=
        glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  const double length = glm::length(n);
  return length > 0.0 && std::isfinite(length) ? glm::vec3(n / length) : glm::vec3(0.0f);
}

std::string face_name(const ObjModel& m, const ObjPolygon& p, std::size_t index) {
  const std::string& group = m.groups[p.group];
  return "face " + std::to_string(index + 1) + (group.empty() ? "" : " (in '" + group + "')");
}

// Every position index in range and every position used finite; normal indices out of range
// are dropped (flat normals stand in) with one warning.
void check_corners(ObjModel* m, const ObjReport& report) {
  const auto vertex_count = static_cast<long long>(m->positions.size());
  const auto normal_count = static_cast<long long>(m->normals.size());
  const auto texcoord_count = static_cast<long long>(m->texcoords.size());
  std::size_t bad_normals = 0, bad_texcoords = 0;
  for (std::size_t i = 0; i < m->polygons.size(); ++i) {
    const ObjPolygon& p = m->polygons[i];
    for (std::size_t k = 0; k < p.count; ++k) {
      ObjCorner& c = m->corners[p.first + k];
      if (c.position < 0) {
        report.fail(face_name(*m, p, i) +
                    ": a relative vertex index reaches before the first vertex");
      }
      if (c.position >= vertex_count) {
        report.fail(face_name(*m, p, i) + ": vertex index " + std::to_string(c.position + 1) +
                    " is past the " + std::to_string(vertex_count) + " vertices");
      }
      if (!all_finite(m->positions[c.position])) {
        report.fail("vertex " + std::to_string(c.position + 1) + " is not finite (NaN or Inf)");
      }
      if (c.normal >= normal_count || c.normal < -1) {
        c.normal = -1;
        ++bad_normals;
      }
      if (c.texcoord >= texcoord_count || c.texcoord < -1) {
        c.texcoord = -1;
        ++bad_texcoords;
      } else if (c.texcoord >= 0) {
        const glm::vec2 uv = m->texcoords[c.texcoord];
        if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) {
          c.texcoord = -1;
          ++bad_texcoords;
        }
      }
    }
  }
  if (bad_normals > 0) {
    report.warn(std::to_string(bad_normals) +
                " normal indices out of range ignored; flat normals stand in");
  }
  if (bad_texcoords > 0) {
    report.warn(std::to_string(bad_texcoords) +
                " texture coordinates out of range or not finite ignored");
  }
}

struct SurfaceBuild {
  Surface surface;
  std::unordered_map<std::uint64_t, std::uint32_t> shared;  // (position, normal) -> vertex
  std::size_t degenerate = 0;
  std::size_t broken_normals = 0;
};

// The normal a polygon's corner gets: the file's, unit length, when every corner of it has a
// usable one.
bool file_normals(const ObjModel& m, const ObjPolygon& p) {
  for (std::size_t k = 0; k < p.count; ++k) {
    const int n = m.corners[p.first + k].normal;
    if (n < 0) return false;
    const float length = glm::length(m.normals[n]);
    if (!std::isfinite(length) || length < 1e-6f) return false;
  }
  return true;
}

// A corner's texture coordinates in glTF's convention (v down), (0, 0) where it has none.
glm::vec2 corner_uv(const ObjModel& m, const ObjCorner& c) {
  if (c.texcoord < 0) return glm::vec2(0.0f);
  const glm::vec2 uv = m.texcoords[c.texcoord];
  return glm::vec2(uv.x, 1.0f - uv.y);
}

void add_polygon(const ObjModel& m, const ObjPolygon& p, SurfaceBuild* b) {
  Surface& s = b->surface;
  const bool uv = !m.texcoords.empty();
  auto add_vertex = [&](const ObjCorner& c, glm::vec3 normal) {
    s.positions.push_back(m.positions[c.position]);
    s.normals.push_back(normal);
    if (uv) s.texcoords[0].push_back(corner_uv(m, c));
    return static_cast<std::uint32_t>(s.positions.size() - 1);
  };
  const bool smooth = file_normals(m, p);
  if (!smooth && m.corners[p.first].normal >= 0) ++b->broken_normals;
  const glm::vec3 flat = polygon_normal(m, p);
  std::vector<std::uint32_t> vertex(p.count);
  for (std::size_t k = 0; k < p.count; ++k) {
    const ObjCorner& c = m.corners[p.first + k];
    if (smooth) {
      const std::uint64_t key =
          std::uint64_t(std::uint32_t(c.position)) << 32 | std::uint32_t(c.normal);
      auto [it, added] = b->shared.try_emplace(key, static_cast<std::uint32_t>(s.positions.size()));
      if (added) add_vertex(c, glm::normalize(m.normals[c.normal]));
      vertex[k] = it->second;
      // Shared only where the texture coordinates agree too (not across a seam).
      if (uv && s.texcoords[0][vertex[k]] != corner_uv(m, c))
        vertex[k] = add_vertex(c, glm::normalize(m.normals[c.normal]));
    } else {
      vertex[k] = add_vertex(c, flat);
    }
  }
  // Fanned from the first corner, which keeps the polygon's winding.
  for (std::size_t k = 1; k + 1 < p.count; ++k) {
    const glm::uvec3 t(vertex[0], vertex[k], vertex[k + 1]);
    if (has_area(s.positions[t.x], s.positions[t.y], s.positions[t.z]) && flat != glm::vec3(0.0f))
      s.triangles.push_back(t);
    else
      ++b->degenerate;
  }
}

// Vertices only dropped triangles used would still count in the scene's bounds.
void drop_unused_vertices(Surface* s) {
  std::vector<std::uint32_t> remap(s->positions.size(), UINT32_MAX);
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec2> texcoords;
  const bool uv = s->texcoords[0].size() == s->positions.size();
  for (glm::uvec3& t : s->triangles) {
    for (int c = 0; c < 3; ++c) {
      std::uint32_t& to = remap[t[c]];
      if (to == UINT32_MAX) {
        to = static_cast<std::uint32_t>(positions.size());
        positions.push_back(s->positions[t[c]]);
        normals.push_back(s->normals[t[c]]);
        if (uv) texcoords.push_back(s->texcoords[0][t[c]]);
      }
      t[c] = to;
    }
  }
  s->positions = std::move(positions);
  s->normals = std::move(normals);
  if (uv) s->texcoords[0] = std::move(texcoords);
}

// Appends "#2", "#3", ... to repeated surface names, as the glTF loader does.
void make_names_unique(std::vector<Surface>* surfaces) {
  std::map<std::string, int> seen;
  for (Surface& s : *surfaces) {
    const int n = ++seen[s.name];
    if (n > 1) s.name.append("#").append(std::to_string(n));
  }
}

}  // namespace

Scene build_obj_scene(ObjModel model, const std::string& path, std::vector<std::string>* warnings,
                      const LoadLimits& limits) {
  const ObjReport report{path, warnings};
  check_corners(&model, report);
  if (const std::size_t repeated = drop_repeated_polygons(&model)) {
    report.warn(std::to_string(repeated) + " repeated faces dropped");
  }
  if (const std::size_t turned = orient_polygons(&model)) {
    report.warn(std::to_string(turned) +
                " faces turned round to face as their normals or neighbours do");
  }

  Scene scene;
  scene.source = path;
  for (const ObjMaterialValues& values : model.materials) {
    scene.materials.push_back(obj_material(values, report));
    // map_Kd multiplies Kd, as glTF's base colour texture multiplies its factor.
    if (values.map_kd_texture >= 0)
      scene.materials.back().base_color_texture.texture = values.map_kd_texture;
  }
  scene.textures = std::move(model.textures);
  int default_material = -1;

  // Surfaces in the order their first face appears; each group splits by material.
  std::map<std::pair<int, int>, std::size_t> surface_of;
  std::map<int, int> materials_in_group;
  for (const ObjPolygon& p : model.polygons) {
    if (surface_of.try_emplace({p.group, p.material}, 0).second) ++materials_in_group[p.group];
  }
  surface_of.clear();
  std::vector<SurfaceBuild> builds;
  for (const ObjPolygon& p : model.polygons) {
    auto [it, added] = surface_of.try_emplace({p.group, p.material}, builds.size());
    if (added) {
      SurfaceBuild b;
      if (p.material >= 0) {
        b.surface.material = p.material;
      } else {
        if (default_material < 0) {
          default_material = static_cast<int>(scene.materials.size());
          scene.materials.push_back(obj_default_material());
        }
        b.surface.material = default_material;
      }
      const std::string& group = model.groups[p.group];
      const std::string& material = scene.materials[b.surface.material].name;
      b.surface.name = group.empty()                     ? material
                       : materials_in_group[p.group] > 1 ? group + "/" + material
                                                         : group;
      builds.push_back(std::move(b));
    }
    add_polygon(model, p, &builds[it->second]);
  }

  std::size_t triangles = 0;
  for (SurfaceBuild& b : builds) {
    if (b.degenerate > 0) {
      report.warn("surface '" + b.surface.name + "': dropped " + std::to_string(b.degenerate) +
                  " degenerate triangles");
    }
    if (b.broken_normals > 0) {
      report.warn("surface '" + b.surface.name + "': " + std::to_string(b.broken_normals) +
                  " faces with zero or non-finite normals given flat ones");
    }
    if (b.surface.triangles.empty()) {
      report.warn("surface '" + b.surface.name + "': no triangle with area; skipped");
      continue;
    }
    if (b.degenerate > 0) drop_unused_vertices(&b.surface);
    triangles += b.surface.triangles.size();
    if (triangles > limits.max_triangles) {
      report.fail("more than " + std::to_string(limits.max_triangles) +
                  " triangles, over the limit");
    }
    scene.surfaces.push_back(std::move(b.surface));
  }
  make_names_unique(&scene.surfaces);
  if (scene.surfaces.empty()) report.warn("the scene has no surfaces");
  return scene;
}

}  // namespace radlab
