#pragma once

// Internal to the OBJ loader: what tinyobjloader parsed, in radlab's own terms, so that only
// obj_loader.cpp includes tinyobjloader and the rest of the loader can be tested on its own.

#include <cstddef>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/error.h"
#include "scene/load_limits.h"
#include "scene/scene.h"

namespace radlab {

// Where the loader's messages go: errors are thrown naming the file, warnings collected.
struct ObjReport {
  const std::string& file;
  std::vector<std::string>* warnings;

  [[noreturn]] void fail(const std::string& what) const { throw Error(file, what); }
  void warn(const std::string& what) const {
    if (warnings) warnings->push_back(what);
  }
};

// What an MTL file says of one material (tinyobjloader's defaults where it is silent).
struct ObjMaterialValues {
  std::string name;
  glm::vec3 kd{0.0f};       // diffuse colour
  glm::vec3 ks{0.0f};       // specular colour: a mirror's, under illum 3 and 5
  glm::vec3 ke{0.0f};       // emitted radiance
  glm::vec3 tf{0.0f};       // transmission filter: glass's tint
  float ni = 1.0f;          // index of refraction
  float d = 1.0f;           // dissolve: 1 opaque
  int illum = 0;            // illumination model
  std::string map_kd;       // diffuse texture file, as written
  int map_kd_texture = -1;  // its decoded image in ObjModel::textures; -1: none or unread
};

// One corner of a polygon: indices into ObjModel's positions and normals, zero-based as the
// parser resolved them (relative indices included) and not yet checked; normal -1 for none.
struct ObjCorner {
  int position = -1;
  int normal = -1;
  int texcoord = -1;  // into ObjModel::texcoords; -1 for none
};

struct ObjPolygon {
  std::size_t first = 0;  // into ObjModel::corners
  std::size_t count = 0;
  int material = -1;  // into ObjModel::materials; -1 for none (no usemtl, or an unknown name)
  int group = 0;      // into ObjModel::groups
};

struct ObjModel {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> texcoords;  // as the file gives them: v up (glTF's v is 1 − v)
  std::vector<ObjCorner> corners;
  std::vector<ObjPolygon> polygons;
  std::vector<std::string> groups;  // `g` or `o` names; "" for faces before any
  std::vector<ObjMaterialValues> materials;
  std::vector<Texture> textures;  // the map_Kd images read
};

// Checks on the text before tinyobjloader parses it: counts against the limits (so that a
// hostile file is refused before it is held in memory a second time) and numbers whose
// exponent would overflow the parser's integer arithmetic. Fail through `report`; `what` names
// an .mtl in messages, and `materials` counts the materials of all the libraries read so far.
void check_obj_text(const std::string& text, const LoadLimits& limits, const ObjReport& report);
void check_mtl_text(const std::string& text, const std::string& what, const ObjReport& report,
                    std::size_t* materials);

// The text as tinyobjloader is given it: without a UTF-8 byte order mark (which would hide the
// first keyword), and with the lines radlab has no use for and tinyobjloader parses unsafely
// commented out (`vw` skin weights: a joint index of 1e10 is converted to int, undefined).
std::string obj_text_for_parser(const std::string& text);

// The material an MTL entry describes (obj_materials.cpp), and the grey one faces without a
// material get.
Material obj_material(const ObjMaterialValues& values, const ObjReport& report);
Material obj_default_material();

// Repeated polygons (the same corners in the same order, from any starting corner) dropped;
// returns how many (obj_orientation.cpp).
std::size_t drop_repeated_polygons(ObjModel* model);

// Turns polygons round so that each faces the way its normals say, or, where a polygon has
// no normals, the way most of its neighbours across shared edges in its group face. Returns
// how many were turned (obj_orientation.cpp).
std::size_t orient_polygons(ObjModel* model);

// The scene: indices and coordinates checked, polygons oriented and fanned into surfaces
// (obj_geometry.cpp).
Scene build_obj_scene(ObjModel model, const std::string& path, std::vector<std::string>* warnings,
                      const LoadLimits& limits);

}  // namespace radlab
