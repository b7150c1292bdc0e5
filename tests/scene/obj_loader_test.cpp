// The OBJ + MTL loader on small files written at test time: fanning, groups, materials,
// normals, relative indices and the repairs messy files need.

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "scene/gltf_builder.h"
#include "scene/obj/obj_loader.h"
#include "scene/scene_loader.h"

namespace radlab {
namespace {

using gltf_test::find_surface;
using gltf_test::geometric_normal;
using gltf_test::vec3_near;

// The unit square in z = 0, counter-clockwise seen from +z.
constexpr const char* kSquareVertices = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";

class ObjLoaderTest : public ::testing::Test {
 protected:
  // Writes `obj` (and `mtl` as scene.mtl when given) and loads it.
  Scene load(const std::string& obj, const std::string& mtl = "") {
    if (!mtl.empty()) gltf_test::write_file(dir_ + "/scene.mtl", mtl);
    gltf_test::write_file(dir_ + "/scene.obj", obj);
    warnings_.clear();
    return load_obj(dir_ + "/scene.obj", &warnings_);
  }
  const Material& material_of(const Scene& scene, const std::string& surface) {
    const Surface* s = find_surface(scene, surface);
    EXPECT_NE(s, nullptr) << surface;
    return scene.materials.at(s ? s->material : 0);
  }
  std::string dir_ = gltf_test::fresh_test_dir();
  std::vector<std::string> warnings_;
};

TEST_F(ObjLoaderTest, PolygonsAreFannedKeepingTheirWinding) {
  const Scene scene = load(std::string(kSquareVertices) + "v 0.5 1.5 0\n" +
                           "g quad\nf 1 2 3 4\ng pentagon\nf 1 2 3 5 4\ng triangle\nf 1 2 3\n");
  ASSERT_EQ(scene.surfaces.size(), 3u) << gltf_test::joined(warnings_);
  EXPECT_EQ(find_surface(scene, "quad")->triangles.size(), 2u);
  EXPECT_EQ(find_surface(scene, "pentagon")->triangles.size(), 3u);
  EXPECT_EQ(find_surface(scene, "triangle")->triangles.size(), 1u);
  EXPECT_EQ(triangle_count(scene), 6u);
  for (const Surface& s : scene.surfaces) {
    for (std::size_t t = 0; t < s.triangles.size(); ++t) {
      EXPECT_GT(geometric_normal(s, t).z, 0.0f) << s.name;  // counter-clockwise from +z
    }
    // No normals in the file: flat ones, facing the way the winding does.
    for (const glm::vec3& n : s.normals) EXPECT_TRUE(vec3_near(n, {0, 0, 1}, 1e-6f));
  }
  EXPECT_NEAR(surface_area(*find_surface(scene, "quad")), 1.0, 1e-6);
  EXPECT_TRUE(warnings_.empty()) << gltf_test::joined(warnings_);
}

TEST_F(ObjLoaderTest, GroupsAndObjectsBecomeSurfacesSplitByMaterial) {
  const Scene scene = load(std::string("mtllib scene.mtl\n") + kSquareVertices +
                               "o box\nusemtl red\nf 1 2 3\nusemtl blue\nf 1 3 4\n"
                               "g floor\nusemtl red\nf 1 2 3 4\n"
                               "g box\nusemtl red\nf 4 3 2 1\n",  // reopened: merges with box/red
                           "newmtl red\nKd 1 0 0\nnewmtl blue\nKd 0 0 1\n");
  EXPECT_EQ(gltf_test::surface_names(scene),
            (std::vector<std::string>{"box/red", "box/blue", "floor"}));
  EXPECT_EQ(find_surface(scene, "box/red")->triangles.size(), 3u);
  EXPECT_TRUE(vec3_near(material_of(scene, "box/blue").base_color, {0, 0, 1}, 0));
  // Faces before any g or o take their material's name.
  const Scene loose = load(std::string("mtllib scene.mtl\n") + kSquareVertices +
                           "usemtl red\nf 1 2 3\nusemtl blue\nf 1 3 4\n");
  EXPECT_EQ(gltf_test::surface_names(loose), (std::vector<std::string>{"red", "blue"}));
}

TEST_F(ObjLoaderTest, RelativeIndicesCountBackFromTheLastVertex) {
  const Scene absolute = load(std::string(kSquareVertices) + "f 1 2 3 4\n");
  const Scene relative = load(std::string("v 9 9 9\n") + kSquareVertices + "f -4 -3 -2 -1\n");
  ASSERT_EQ(relative.surfaces.size(), 1u);
  EXPECT_EQ(relative.surfaces[0].positions, absolute.surfaces[0].positions);
  EXPECT_EQ(relative.surfaces[0].triangles, absolute.surfaces[0].triangles);
}

TEST_F(ObjLoaderTest, MtlMaterialsMapOntoTheMetallicRoughnessModel) {
  // Each group its own square (repeated faces would be dropped), by relative indices.
  std::string obj = "mtllib scene.mtl\n";
  int z = 0;
  for (const char* name : {"wall", "lamp", "glass", "mirror", "half_mirror", "veil", "bright"}) {
    const std::string h = std::to_string(z++);
    obj += "v 0 0 " + h + "\nv 1 0 " + h + "\nv 1 1 " + h + "\nv 0 1 " + h + "\n";
    obj += std::string("g ") + name + "\nusemtl " + name + "\nf -4 -3 -2 -1\n";
  }
  const Scene scene = load(obj,
                           "newmtl wall\nKd 0.5 0.25 0.125\nKs 0.5 0.5 0.5\nillum 2\n"
                           "newmtl lamp\nKd 0.78 0.78 0.78\nKe 17 12 4\n"
                           "newmtl glass\nKd 0 0 0\nKs 1 1 1\nNi 1.45\nillum 7\n"
                           "newmtl mirror\nKd 0 0 0\nKs 0.9 0.9 0.9\nillum 3\n"
                           "newmtl half_mirror\nKd 0.4 0.4 0.4\nKs 0.4 0.4 0.4\nillum 5\n"
                           "newmtl veil\nKd 0.8 0.8 0.8\nd 0.25\nNi 1\n"
                           "newmtl bright\nKd 1.5 0.5 0.5\n");
  const Material& wall = material_of(scene, "wall");
  EXPECT_TRUE(vec3_near(wall.reflectance, {0.5f, 0.25f, 0.125f}, 1e-6f));
  EXPECT_EQ(wall.metallic, 0.0f);  // illum 2's highlight is not a mirror
  EXPECT_FALSE(wall.emits());
  const Material& lamp = material_of(scene, "lamp");
  EXPECT_TRUE(vec3_near(lamp.emission, {17, 12, 4}, 0));  // Ke: radiance, as glTF's emission
  EXPECT_TRUE(vec3_near(lamp.reflectance, glm::vec3(0.78f), 1e-6f));
  const Material& glass = material_of(scene, "glass");
  EXPECT_EQ(glass.transmission, 1.0f);
  EXPECT_FLOAT_EQ(glass.ior, 1.45f);
  EXPECT_TRUE(vec3_near(glass.base_color, glm::vec3(1.0f), 0));  // no Tf: clear
  EXPECT_TRUE(vec3_near(glass.reflectance, glm::vec3(0.0f), 0));
  const Material& mirror = material_of(scene, "mirror");
  EXPECT_EQ(mirror.metallic, 1.0f);
  EXPECT_EQ(mirror.roughness, 0.0f);
  EXPECT_TRUE(vec3_near(mirror.base_color, glm::vec3(0.9f), 1e-6f));
  EXPECT_TRUE(vec3_near(mirror.reflectance, glm::vec3(0.0f), 1e-6f));
  // Half diffuse, half mirror: one base colour split by metallic.
  const Material& half = material_of(scene, "half_mirror");
  EXPECT_NEAR(half.metallic, 0.5f, 1e-6f);
  EXPECT_TRUE(vec3_near(half.reflectance, glm::vec3(0.4f), 1e-6f));
  EXPECT_TRUE(vec3_near(half.base_color * half.metallic, glm::vec3(0.4f), 1e-6f));
  const Material& veil = material_of(scene, "veil");
  EXPECT_FLOAT_EQ(veil.transmission, 0.75f);
  EXPECT_EQ(veil.ior, 1.0f);
  EXPECT_TRUE(vec3_near(veil.reflectance, glm::vec3(0.2f), 1e-6f));
  EXPECT_TRUE(vec3_near(material_of(scene, "bright").reflectance, {0.999f, 0.5f, 0.5f}, 1e-6f));
  EXPECT_TRUE(gltf_test::any_contains(warnings_, "material 'bright': diffuse reflectance"))
      << gltf_test::joined(warnings_);
}

TEST_F(ObjLoaderTest, AMissingMaterialLibraryIsAWarningAndTheFacesAreGrey) {
  const Scene scene =
      load(std::string("mtllib absent.mtl\n") + kSquareVertices + "usemtl red\nf 1 2 3 4\n");
  ASSERT_EQ(scene.surfaces.size(), 1u);
  EXPECT_TRUE(gltf_test::any_contains(warnings_, "mtllib 'absent.mtl' not found"))
      << gltf_test::joined(warnings_);
  const Material& m = scene.materials.at(scene.surfaces[0].material);
  EXPECT_EQ(m.name, "default");
  EXPECT_TRUE(vec3_near(m.reflectance, glm::vec3(0.8f), 1e-6f));
}

TEST_F(ObjLoaderTest, NormalsComeFromTheFileAndTurnFacesWoundAgainstThem) {
  const Scene scene =
      load(std::string(kSquareVertices) + "vn 0 0 1\nvn 0 0.6 0.8\n" +
           "g smooth\nf 1//1 2//1 3//2 4//2\n"
           "g reversed\nf 4//1 3//1 2//1 1//1\n");  // wound to face -z, its normals say +z
  ASSERT_EQ(scene.surfaces.size(), 2u);
  const Surface& smooth = *find_surface(scene, "smooth");
  EXPECT_EQ(smooth.positions.size(), 4u);  // shared corners stay shared
  EXPECT_TRUE(vec3_near(smooth.normals[2], {0, 0.6f, 0.8f}, 1e-6f));
  const Surface& reversed = *find_surface(scene, "reversed");
  for (std::size_t t = 0; t < reversed.triangles.size(); ++t)
    EXPECT_GT(geometric_normal(reversed, t).z, 0.0f);
  EXPECT_TRUE(gltf_test::any_contains(warnings_, "1 faces turned round"))
      << gltf_test::joined(warnings_);
}

TEST_F(ObjLoaderTest, AFaceWoundAgainstItsNeighboursIsTurned) {
  // Three squares in a row in one group; the middle one is wound the other way.
  const Scene strip = load(
      "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nv 0 1 0\nv 1 1 0\nv 2 1 0\n"
      "v 3 1 0\ng strip\nf 1 2 6 5\nf 6 7 3 2\nf 3 4 8 7\n");
  ASSERT_EQ(strip.surfaces.size(), 1u);
  const Surface& s = strip.surfaces[0];
  ASSERT_EQ(s.triangles.size(), 6u);
  for (std::size_t t = 0; t < s.triangles.size(); ++t) EXPECT_GT(geometric_normal(s, t).z, 0.0f);
  for (const glm::vec3& n : s.normals) EXPECT_TRUE(vec3_near(n, {0, 0, 1}, 1e-6f));
  EXPECT_TRUE(gltf_test::any_contains(warnings_, "1 faces turned round"))
      << gltf_test::joined(warnings_);
}

TEST_F(ObjLoaderTest, RepeatedFacesAreDroppedButBackToBackFacesKept) {
  const Scene scene = load(std::string(kSquareVertices) + "v 0 0 0\n" +
                           "g wall\nf 1 2 3 4\nf 3 4 1 2\nf 2 3 4 5\n"  // the same face thrice
                           "g sheet\nf 1 2 3\nf 3 2 1\n");              // two sides of one sheet
  EXPECT_EQ(find_surface(scene, "wall")->triangles.size(), 2u);
  EXPECT_EQ(find_surface(scene, "sheet")->triangles.size(), 2u);
  EXPECT_TRUE(gltf_test::any_contains(warnings_, "2 repeated faces dropped"))
      << gltf_test::joined(warnings_);
}

TEST_F(ObjLoaderTest, NonPlanarQuadsAndDegenerateFacesLoad) {
  const Scene scene = load(
      "v 0 0 0\nv 1 0 0\nv 1 1 0.3\nv 0 1 0\nv 2 0 0\nv 3 0 0\n"
      "g bent\nf 1 2 3 4\ng line\nf 1 5 6\ng point\nf 1 1 1\n"
      "l 1 2\np 3\n");
  ASSERT_NE(find_surface(scene, "bent"), nullptr);
  EXPECT_EQ(find_surface(scene, "bent")->triangles.size(), 2u);
  EXPECT_EQ(find_surface(scene, "line"), nullptr);  // collinear corners: no area
  EXPECT_TRUE(gltf_test::any_contains(warnings_, "surface 'line': dropped 1 degenerate"))
      << gltf_test::joined(warnings_);
  EXPECT_TRUE(gltf_test::any_contains(warnings_, "lines and points have no area"))
      << gltf_test::joined(warnings_);
  for (const Surface& s : scene.surfaces) {
    for (const glm::vec3& n : s.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
  }
}

TEST_F(ObjLoaderTest, FromMemoryWithMaterialsIsTheSameAsFromFiles) {
  const std::string obj =
      std::string("mtllib m.mtl\n") + kSquareVertices + "usemtl red\nf 1 2 3 4\n";
  const std::string mtl = "newmtl red\nKd 1 0 0\nKe 1 1 1\n";
  gltf_test::write_file(dir_ + "/m.mtl", mtl);
  gltf_test::write_file(dir_ + "/s.obj", obj);
  const Scene from_file = load_obj(dir_ + "/s.obj", nullptr);
  const std::map<std::string, std::string> mtl_files = {{"m.mtl", mtl}};
  const Scene from_memory = load_obj_from_memory(obj, "elsewhere/s.obj", nullptr, {}, &mtl_files);
  ASSERT_EQ(from_memory.surfaces.size(), 1u);
  EXPECT_EQ(from_memory.surfaces[0].positions, from_file.surfaces[0].positions);
  EXPECT_EQ(from_memory.materials[0].emission, from_file.materials[0].emission);
  EXPECT_EQ(from_memory.source, "elsewhere/s.obj");
}

TEST_F(ObjLoaderTest, LoadSceneChoosesTheLoaderByExtension) {
  gltf_test::write_file(dir_ + "/UPPER.OBJ", std::string(kSquareVertices) + "f 1 2 3 4\n");
  EXPECT_TRUE(is_obj_path(dir_ + "/UPPER.OBJ"));
  EXPECT_FALSE(is_obj_path(dir_ + "/scene.gltf"));
  EXPECT_EQ(triangle_count(load_scene(dir_ + "/UPPER.OBJ", nullptr)), 2u);
  EXPECT_EQ(load_scene(RADLAB_ASSETS_DIR "/cornell_box.gltf", nullptr).surfaces.size(), 8u);
}

TEST_F(ObjLoaderTest, TheCornellBoxAssetMatchesItsGltfTwin) {
  std::vector<std::string> warnings;
  const Scene obj = load_obj(RADLAB_ASSETS_DIR "/cornell_box.obj", &warnings);
  EXPECT_TRUE(warnings.empty()) << gltf_test::joined(warnings);
  const Scene gltf = load_scene(RADLAB_ASSETS_DIR "/cornell_box.gltf", nullptr);
  ASSERT_EQ(gltf_test::surface_names(obj), gltf_test::surface_names(gltf));
  for (std::size_t i = 0; i < obj.surfaces.size(); ++i) {
    const Surface& a = obj.surfaces[i];
    const Surface& b = gltf.surfaces[i];
    SCOPED_TRACE(a.name);
    EXPECT_EQ(a.triangles.size(), b.triangles.size());
    EXPECT_NEAR(surface_area(a), surface_area(b), 1e-6 * surface_area(b));
    const Material& ma = obj.materials[a.material];
    const Material& mb = gltf.materials[b.material];
    EXPECT_TRUE(vec3_near(ma.reflectance, mb.reflectance, 1e-6f));
    EXPECT_TRUE(vec3_near(ma.emission, mb.emission, 1e-4f));
  }
  EXPECT_TRUE(obj.cameras.empty());  // the default view looks in through the open side (+z)
}

}  // namespace
}  // namespace radlab
