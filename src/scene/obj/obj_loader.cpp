// Wavefront OBJ + MTL through tinyobjloader, which is confined to this file: it parses, and
// radlab's own code (obj_geometry.cpp and its neighbours) checks and builds the scene.

#include "scene/obj/obj_loader.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <tiny_obj_loader.h>

#include "scene/obj/obj_model.h"

namespace radlab {
namespace {

namespace fs = std::filesystem;

std::string read_text(const std::string& path, std::size_t max_bytes, const ObjReport& report,
                      const std::string& what) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) report.fail(what + "cannot open file");
  const std::streamoff size = in.tellg();
  if (size < 0) report.fail(what + "cannot read file");
  if (static_cast<std::uint64_t>(size) > max_bytes) {
    report.fail(what + "file of " + std::to_string(size) + " bytes is over the limit of " +
                std::to_string(max_bytes) + " bytes");
  }
  std::string text(static_cast<std::size_t>(size), '\0');
  in.seekg(0);
  in.read(text.data(), size);
  if (!in) report.fail(what + "cannot read file");
  return text;
}

// Why a material library name may not be followed, or empty when it may: only files inside
// the .obj file's folder are read.
std::string name_problem(const std::string& name) {
  if (name.find("://") != std::string::npos || name.rfind("//", 0) == 0)
    return "names a remote resource";
  if (name[0] == '/' || name[0] == '\\' ||
      (name.size() > 1 && std::isalpha(static_cast<unsigned char>(name[0])) && name[1] == ':')) {
    return "is an absolute path";
  }
  for (std::size_t start = 0; start <= name.size();) {
    std::size_t end = name.find_first_of("/\\", start);
    if (end == std::string::npos) end = name.size();
    if (name.compare(start, end - start, "..") == 0) return "leaves the scene's folder ('..')";
    start = end + 1;
  }
  return "";
}

// Reads the libraries `mtllib` names from inside the .obj file's folder (or, for the fuzzer,
// from a map), checked and counted against the limits before tinyobjloader parses them.
class JailedMaterialReader : public tinyobj::MaterialReader {
 public:
  JailedMaterialReader(const std::string& obj_path, const LoadLimits& limits,
                       const std::map<std::string, std::string>* in_memory, const ObjReport& report)
      : limits_(limits), in_memory_(in_memory), report_(report) {
    std::error_code ec;
    folder_ = fs::weakly_canonical(fs::absolute(obj_path, ec).parent_path(), ec);
  }

  // A texture a material names (map_Kd), read from the same folder (or map); nothing when it
  // is not there. A name that would leave the folder fails, as for libraries.
  std::optional<std::string> read_beside(const std::string& name, const std::string& quoted) {
    const std::string problem = name_problem(name);
    if (!problem.empty())
      report_.fail(quoted + " " + problem + "; only files beside the scene are read");
    if (in_memory_) {
      auto it = in_memory_->find(name);
      if (it == in_memory_->end()) return std::nullopt;
      return it->second;
    }
    std::error_code ec;
    const fs::path resolved = fs::weakly_canonical(folder_ / name, ec);
    const fs::path relative = resolved.lexically_relative(folder_);
    if (ec || relative.empty() || *relative.begin() == "..") {
      report_.fail(quoted + " resolves outside the scene's folder");
    }
    if (!fs::is_regular_file(resolved, ec)) return std::nullopt;
    return read_text(resolved.string(), limits_.max_file_bytes, report_, quoted + ": ");
  }

  bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                  std::map<std::string, int>* names, std::string* warn, std::string* err) override {
    const std::string quoted = "mtllib '" + name + "'";
    if (name.empty()) return false;
    const std::string problem = name_problem(name);
    if (!problem.empty())
      report_.fail(quoted + " " + problem + "; only files beside the scene are read");
    std::string text;
    if (in_memory_) {
      auto it = in_memory_->find(name);
      if (it == in_memory_->end()) return missing(quoted);
      text = it->second;
    } else {
      std::error_code ec;
      const fs::path resolved = fs::weakly_canonical(folder_ / name, ec);
      const fs::path relative = resolved.lexically_relative(folder_);
      if (ec || relative.empty() || *relative.begin() == "..") {
        report_.fail(quoted + " resolves outside the scene's folder");
      }
      if (!fs::is_regular_file(resolved, ec)) return missing(quoted);
      text = read_text(resolved.string(), limits_.max_file_bytes, report_, quoted + ": ");
    }
    read_ += text.size();
    if (read_ > limits_.max_file_bytes) {
      report_.fail("material libraries of more than " + std::to_string(limits_.max_file_bytes) +
                   " bytes in all, over the limit");
    }
    check_mtl_text(text, quoted, report_, &materials_);
    std::istringstream in(text);
    tinyobj::LoadMtl(names, materials, &in, warn, err);
    return true;
  }

 private:
  bool missing(const std::string& quoted) {
    report_.warn(quoted + " not found beside the scene; its materials are a default grey");
    return false;
  }

  fs::path folder_;
  LoadLimits limits_;
  const std::map<std::string, std::string>* in_memory_;
  const ObjReport& report_;
  std::size_t read_ = 0;       // bytes of all the libraries
  std::size_t materials_ = 0;  // materials in all of them
};

// tinyobjloader's warnings, one line each, repeated ones once, and only the first few.
void pass_on_warnings(const std::string& text, const ObjReport& report) {
  std::set<std::string> seen;
  std::size_t extra = 0;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    // The material reader warns of missing libraries itself, the loader of indices out of
    // range (texture coordinates out of range are counted in obj_geometry.cpp).
    if (line.empty() || line == "." || line.rfind("Failed to load material file", 0) == 0 ||
        line.find("indices out of bounds") != std::string::npos) {
      continue;
    }
    if (line.rfind("Degenerated face found", 0) == 0)
      line = "faces of fewer than 3 corners skipped";
    if (!seen.insert(line).second) continue;
    if (seen.size() > 8) {
      ++extra;
      continue;
    }
    report.warn(line);
  }
  if (extra > 0) report.warn("and " + std::to_string(extra) + " more parser warnings");
}

// tinyobjloader's reason for giving up, in radlab's words where it is the one it gives for a
// face: "Failed parse `f' line(e.g. zero value for face index. line 12.)".
std::string parse_error(const std::string& err) {
  const std::string first = err.substr(0, err.find('\n'));
  if (first.rfind("Failed parse `f' line", 0) == 0) {
    const std::size_t at = first.rfind("line ");
    const std::string number =
        first.substr(at + 5, first.find_first_not_of("0123456789", at + 5) - at - 5);
    return "the .obj line " + number + ": a face index is 0 or not a number";
  }
  return first.empty() ? "cannot parse the .obj" : first;
}

glm::vec3 rgb(const tinyobj::real_t* v) { return glm::vec3(v[0], v[1], v[2]); }

ObjModel to_model(const tinyobj::attrib_t& attrib, const std::vector<tinyobj::shape_t>& shapes,
                  const std::vector<tinyobj::material_t>& materials, const ObjReport& report) {
  ObjModel m;
  m.positions.resize(attrib.vertices.size() / 3);
  for (std::size_t i = 0; i < m.positions.size(); ++i)
    m.positions[i] = rgb(&attrib.vertices[3 * i]);
  m.normals.resize(attrib.normals.size() / 3);
  for (std::size_t i = 0; i < m.normals.size(); ++i) m.normals[i] = rgb(&attrib.normals[3 * i]);
  m.texcoords.resize(attrib.texcoords.size() / 2);
  for (std::size_t i = 0; i < m.texcoords.size(); ++i)
    m.texcoords[i] = glm::vec2(attrib.texcoords[2 * i], attrib.texcoords[2 * i + 1]);

  for (const tinyobj::material_t& t : materials) {
    ObjMaterialValues v;
    v.name = t.name;
    v.kd = rgb(t.diffuse);
    v.ks = rgb(t.specular);
    v.ke = rgb(t.emission);
    v.tf = rgb(t.transmittance);
    v.ni = t.ior;
    v.d = t.dissolve;
    v.illum = t.illum;
    v.map_kd = t.diffuse_texname;
    m.materials.push_back(std::move(v));
  }

  std::map<std::string, int> group_of;
  std::size_t lines_and_points = 0;
  for (const tinyobj::shape_t& shape : shapes) {
    auto [it, added] = group_of.try_emplace(shape.name, static_cast<int>(m.groups.size()));
    if (added) m.groups.push_back(shape.name);
    const tinyobj::mesh_t& mesh = shape.mesh;
    std::size_t next = 0;
    for (std::size_t f = 0; f < mesh.num_face_vertices.size(); ++f) {
      ObjPolygon p;
      p.first = m.corners.size();
      p.count = mesh.num_face_vertices[f];
      p.group = it->second;
      p.material = f < mesh.material_ids.size() ? mesh.material_ids[f] : -1;
      if (p.material < -1 || p.material >= static_cast<int>(materials.size())) p.material = -1;
      if (next + p.count > mesh.indices.size())
        report.fail("face " + std::to_string(f + 1) + " of '" + shape.name + "' is cut short");
      for (std::size_t k = 0; k < p.count; ++k, ++next) {
        m.corners.push_back({mesh.indices[next].vertex_index, mesh.indices[next].normal_index,
                             mesh.indices[next].texcoord_index});
      }
      if (p.count >= 3) m.polygons.push_back(p);
    }
    lines_and_points += shape.lines.num_line_vertices.size() + shape.points.indices.size();
  }
  if (lines_and_points > 0) {
    report.warn(std::to_string(lines_and_points) + " lines and points have no area; skipped");
  }
  return m;
}

// The materials' map_Kd images, each file decoded once, from beside the scene. A missing one
// is a warning (Kd stands in); one that does not decode fails.
void read_textures(ObjModel* model, JailedMaterialReader* reader, const std::string& path,
                   const LoadLimits& limits, const ObjReport& report) {
  std::map<std::string, int> decoded;
  for (ObjMaterialValues& v : model->materials) {
    if (v.map_kd.empty()) continue;
    auto found = decoded.find(v.map_kd);
    if (found == decoded.end()) {
      const std::string quoted = "map_Kd '" + v.map_kd + "'";
      int index = -1;
      if (const std::optional<std::string> bytes = reader->read_beside(v.map_kd, quoted)) {
        Texture t = decode_texture(reinterpret_cast<const unsigned char*>(bytes->data()),
                                   bytes->size(), path, quoted, limits.texture);
        t.name = v.map_kd;
        index = static_cast<int>(model->textures.size());
        model->textures.push_back(std::move(t));
      } else {
        report.warn(quoted + " not found beside the scene; its Kd stands in");
      }
      found = decoded.emplace(v.map_kd, index).first;
    }
    v.map_kd_texture = found->second;
  }
}

Scene parse_and_build(const std::string& text, const std::string& path,
                      std::vector<std::string>* warnings, const LoadLimits& limits,
                      const std::map<std::string, std::string>* mtl_files) {
  const ObjReport report{path, warnings};
  check_obj_text(text, limits, report);

  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  JailedMaterialReader reader(path, limits, mtl_files, report);
  std::istringstream in(obj_text_for_parser(text));
  const bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, &reader,
                                   /*triangulate=*/false, /*default_vcols_fallback=*/false);
  if (!ok) report.fail(parse_error(err));
  pass_on_warnings(warn + err, report);
  ObjModel model = to_model(attrib, shapes, materials, report);
  read_textures(&model, &reader, path, limits, report);
  return build_obj_scene(std::move(model), path, warnings, limits);
}

}  // namespace

Scene load_obj(const std::string& path, std::vector<std::string>* warnings,
               const LoadLimits& limits) {
  const ObjReport report{path, warnings};
  return parse_and_build(read_text(path, limits.max_file_bytes, report, ""), path, warnings, limits,
                         nullptr);
}

Scene load_obj_from_memory(std::string text, const std::string& path,
                           std::vector<std::string>* warnings, const LoadLimits& limits,
                           const std::map<std::string, std::string>* mtl_files) {
  if (text.size() > limits.max_file_bytes) {
    throw Error(path, "file of " + std::to_string(text.size()) + " bytes is over the limit of " +
                          std::to_string(limits.max_file_bytes) + " bytes");
  }
  return parse_and_build(text, path, warnings, limits, mtl_files);
}

}  // namespace radlab
