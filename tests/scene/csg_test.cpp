// CSG in the scene: the glTF schema (extras.radlab.csg), its one-line errors, and the
// tessellation radiosity sees (area against closed forms, closed, outward, per material).
#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "scene/csg/csg_tessellation.h"
#include "scene/csg_builder.h"
#include "scene/gltf/gltf_loader.h"
#include "scene/gltf_builder.h"

namespace radlab {
namespace {

using csg_test::CsgBuilder;
using gltf_test::GltfBuilder;
using json = nlohmann::json;

double area(const std::vector<Surface>& surfaces) {
  double sum = 0.0;
  for (const Surface& s : surfaces) sum += surface_area(s);
  return sum;
}

TEST(CsgTessellation, ASphereHasTheAreaOfTheClosedForm) {
  CsgBuilder b;
  const CsgTessellation t = tessellate_csg(b.solid(b.sphere(glm::vec3(0.2f, 0.0f, -0.1f), 1.0f)));
  ASSERT_EQ(t.surfaces.size(), 1u);
  EXPECT_NEAR(area(t.surfaces) / (4.0 * std::numbers::pi), 1.0, 0.01);
  // Every vertex on the exact sphere, every normal its radius.
  for (std::size_t i = 0; i < t.surfaces[0].positions.size(); ++i) {
    const glm::vec3 r = t.surfaces[0].positions[i] - glm::vec3(0.2f, 0.0f, -0.1f);
    ASSERT_NEAR(glm::length(r), 1.0f, 1e-4f);
    ASSERT_NEAR(glm::dot(t.surfaces[0].normals[i], r), 1.0f, 1e-3f);
  }
}

TEST(CsgTessellation, ABoxMinusASphereIsClosedAndOutwardWithItsClosedFormArea) {
  // The cube [−1, 1]³ minus a sphere of radius 0.5 about the centre of its top face: the
  // cube's area, less the disk the sphere takes from the face, plus the hemisphere's bowl:
  // 24 − π/4 + π/2.
  CsgBuilder b;
  const glm::vec3 c(0.0f, 0.0f, 1.0f);
  const CsgTessellation t = tessellate_csg(
      b.solid(b.subtract({b.box(glm::vec3(-1.0f), glm::vec3(1.0f)), b.sphere(c, 0.5f)}),
              glm::mat4(1.0f), 64));
  const double expected = 24.0 - std::numbers::pi / 4 + std::numbers::pi / 2;
  // Marching tetrahedra cuts the cube's edges (a bevel about a cell wide): a little short.
  EXPECT_NEAR(area(t.surfaces) / expected, 1.0, 0.01);

  // Closed: with equal positions welded, every edge has two triangles.
  std::map<std::tuple<float, float, float>, int> id;
  std::map<std::pair<int, int>, int> edges;
  for (const Surface& s : t.surfaces) {
    for (const glm::uvec3& tri : s.triangles) {
      int v[3];
      for (int k = 0; k < 3; ++k) {
        const glm::vec3 p = s.positions[tri[k]];
        v[k] =
            id.emplace(std::make_tuple(p.x, p.y, p.z), static_cast<int>(id.size())).first->second;
      }
      for (int k = 0; k < 3; ++k)
        ++edges[{std::min(v[k], v[(k + 1) % 3]), std::max(v[k], v[(k + 1) % 3])}];
    }
  }
  int open_edges = 0;
  for (const auto& [e, n] : edges) open_edges += n != 2;
  EXPECT_EQ(open_edges, 0);

  // Outward: the winding and the vertex normals agree, and in the dimple they face its centre.
  for (const Surface& s : t.surfaces) {
    for (const glm::uvec3& tri : s.triangles) {
      const glm::vec3 a = s.positions[tri.x], bb = s.positions[tri.y], cc = s.positions[tri.z];
      const glm::vec3 n = glm::cross(bb - a, cc - a);
      const glm::vec3 mean_normal = s.normals[tri.x] + s.normals[tri.y] + s.normals[tri.z];
      ASSERT_GT(glm::dot(n, mean_normal), 0.0f);
      const glm::vec3 centroid = (a + bb + cc) / 3.0f;
      if (glm::length(centroid - c) < 0.49f) {
        ASSERT_GT(glm::dot(mean_normal, c - centroid), 0.0f);
      }
    }
  }
}

TEST(CsgTessellation, EachMaterialHasItsSurfaceAndItsPrimitives) {
  CsgBuilder b;
  const int body = b.box(glm::vec3(-1.0f), glm::vec3(1.0f), 0);
  const int pip = b.sphere(glm::vec3(0, 1.2f, 0), 0.4f, 1);
  const CsgTessellation t = tessellate_csg(b.solid(b.subtract({body, pip})));
  ASSERT_EQ(t.surfaces.size(), 2u);
  ASSERT_EQ(t.primitive_surface.size(), 2u);
  EXPECT_EQ(t.surfaces[t.primitive_surface[0]].material, 0);
  EXPECT_EQ(t.surfaces[t.primitive_surface[1]].material, 1);
  // The dimple's area: the cap of the sphere under y = 1, 2π r h with h = 0.2.
  EXPECT_NEAR(surface_area(t.surfaces[t.primitive_surface[1]]) / (2 * std::numbers::pi * 0.4 * 0.2),
              1.0, 0.05);
}

// A scene of one CSG node, through the loader.
class CsgGltf : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  std::string dir_ = gltf_test::fresh_test_dir();

  GltfBuilder with_csg(const json& radlab) {
    GltfBuilder b;
    b.add_material({{"name", "white"}});
    b.add_material({{"name", "black"}});
    b.add_node(
        {{"name", "solid"}, {"translation", {10.0, 0.0, 0.0}}, {"extras", {{"radlab", radlab}}}});
    return b;
  }

  std::string error_of(const json& radlab) {
    const std::string file = with_csg(radlab).write_embedded(path("bad.gltf"));
    try {
      load_gltf(file, nullptr);
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      return what;
    }
    return "(loaded)";
  }
};

const json kBoxMinusSphere = {
    {"difference",
     {{{"box", {{"min", {-1, -1, -1}}, {"max", {1, 1, 1}}}}},
      {{"sphere", {{"center", {0, 1.2, 0}}, {"radius", 0.4}, {"material", 1}}}}}}};

TEST_F(CsgGltf, ANodeDeclaresASolidWithMaterialsPerPrimitive) {
  const Scene scene =
      load_gltf(with_csg({{"material", 0}, {"csg", kBoxMinusSphere}, {"resolution", 24}})
                    .write_embedded(path("die.gltf")),
                nullptr);
  ASSERT_EQ(scene.csg_solids.size(), 1u);
  ASSERT_EQ(scene.surfaces.size(), 2u);
  const CsgSolid& solid = scene.csg_solids[0];
  EXPECT_EQ(solid.resolution, 24);
  EXPECT_EQ(scene.surfaces[solid.primitive_surface[0]].material, 0);
  EXPECT_EQ(scene.surfaces[solid.primitive_surface[1]].material, 1);
  for (const Surface& s : scene.surfaces) {
    EXPECT_EQ(s.csg_solid, 0);
    for (const glm::vec3& p : s.positions) ASSERT_GT(p.x, 8.9f);  // the node's translation
  }
  // The node's translation is in the solid's frame too.
  EXPECT_TRUE(csg_contains(solid, glm::vec3(solid.to_local * glm::vec4(10.0f, -0.5f, 0.0f, 1.0f))));
}

TEST_F(CsgGltf, AMeshLeafIsAClosedMeshNodeAndIsNotDrawnOnItsOwn) {
  // A tetrahedron node (not in the scene's list, but it would not be drawn if it were) minus
  // a sphere about its first corner.
  GltfBuilder b;
  const std::vector<glm::vec3> tet = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const std::vector<std::uint16_t> faces = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  const int mesh_node = b.add_triangles(tet, faces, {{"name", "tool"}});
  b.add_node({{"name", "solid"},
              {"extras",
               {{"radlab",
                 {{"resolution", 128},
                  {"csg",
                   {{"difference",
                     {{{"mesh", {{"node", mesh_node}}}},
                      {{"sphere", {{"center", {0, 0, 0}}, {"radius", 0.3}}}}}}}}}}}}});
  const Scene scene = load_gltf(b.write_embedded(path("mesh.gltf")), nullptr);
  ASSERT_EQ(scene.csg_solids.size(), 1u);
  ASSERT_EQ(scene.surfaces.size(), 1u);  // the solid only, not the tool
  EXPECT_EQ(scene.surfaces[0].csg_solid, 0);
  const CsgSolid& solid = scene.csg_solids[0];
  EXPECT_TRUE(csg_contains(solid, glm::vec3(0.3f, 0.3f, 0.2f)));
  EXPECT_FALSE(csg_contains(solid, glm::vec3(0.1f, 0.1f, 0.1f)));  // in the sphere
  EXPECT_FALSE(csg_contains(solid, glm::vec3(0.6f, 0.6f, 0.6f)));  // past the slanted face
  // The tetrahedron's area less three quarter-disks of the sphere, plus its eighth of a sphere
  // (marching tetrahedra bevels the sharp edges by about a cell: a little short).
  const double tet_area = 1.5 + std::sqrt(3.0) / 2;
  const double r = 0.3, expected = tet_area - 3 * std::numbers::pi * r * r / 4 +
                                   4 * std::numbers::pi * r * r / 8;
  EXPECT_NEAR(surface_area(scene.surfaces[0]) / expected, 1.0, 0.03);
}

TEST_F(CsgGltf, MalformedTreesGetOneLineErrors) {
  const json sphere = {{"sphere", {{"center", {0, 0, 0}}, {"radius", 1}}}};
  const std::vector<std::pair<json, std::string>> cases = {
      {{{"csg", {{"cube", {{"size", 1}}}}}}, "csg: unknown \"cube\""},
      // (tinygltf drops empty arrays and objects from extras: [] and {} read as absent.)
      {{{"csg", {{"union", 5}}}}, "csg.union: not a non-empty array"},
      {{{"csg", {{"union", {sphere}}, {"box", {{"min", {0, 0, 0}}}}}}}, "needs exactly one of"},
      {{{"csg", {{"sphere", {{"center", {0, 0, 0}}, {"radius", -1}}}}}},
       "csg.sphere: \"radius\" must be positive"},
      {{{"csg", {{"sphere", {{"radius", 1}}}}}}, "csg.sphere: \"center\" is missing"},
      {{{"csg", {{"sphere", {{"center", {0, 0}}, {"radius", 1}}}}}}, "\"center\" is not [x, y, z]"},
      {{{"csg", {{"box", {{"min", {0, 0, 0}}, {"max", {1, 0, 1}}}}}}},
       "\"min\" is not below \"max\""},
      {{{"csg",
         {{"cylinder", {{"base", {0, 0, 0}}, {"axis", {0, 0, 0}}, {"height", 1}, {"radius", 1}}}}}},
       "csg.cylinder: \"axis\" is zero"},
      {{{"csg", {{"cone", {{"base", {0, 0, 0}}, {"axis", {0, 1, 0}}, {"radius", 1}}}}}},
       "csg.cone: \"height\" is missing"},
      {{{"csg", {{"difference", {sphere, {{"mesh", {{"node", 7}}}}}}}}},
       "csg.difference[1].mesh: node 7 out of range"},
      {{{"csg", sphere}, {"material", 9}}, "material 9 out of range"},
      {{{"csg", {{"sphere", {{"center", {0, 0, 0}}, {"radius", 1}, {"material", "red"}}}}}},
       "\"material\" is not a material index"},
      {{{"csg", sphere}, {"resolution", 2}}, "\"resolution\" must be an integer in 4-512"},
      {{{"csg", 3}}, "csg: not an object"},
      // Numbers that would break floats: too small to be a float, too large to square.
      {{{"csg", {{"sphere", {{"center", {0, 0, 0}}, {"radius", 1e-50}}}}}},
       "csg.sphere: \"radius\" must be positive"},
      {{{"csg", {{"sphere", {{"center", {1e20, 0, 0}}, {"radius", 1}}}}}},
       "csg.sphere: \"center\" is not finite or too large"},
      {{{"csg",
         {{"cone", {{"base", {0, 0, 0}}, {"axis", {0, 1, 0}}, {"height", 1e-9}, {"radius", 1}}}}}},
       "csg.cone: \"radius\" / \"height\" is beyond 1e6 either way"},
  };
  for (const auto& [radlab, fragment] : cases) {
    const std::string what = error_of(radlab);
    EXPECT_NE(what.find(fragment), std::string::npos) << what << "\nexpected: " << fragment;
    EXPECT_NE(what.find("node 'solid'"), std::string::npos) << what;
  }
  // A box a denormal across has no tessellation grid: it loads, skipped, rather than crash.
  EXPECT_EQ(error_of({{"csg", {{"box", {{"min", {0, 0, 0}}, {"max", {1e-43, 1e-43, 1e-43}}}}}}}),
            "(loaded)");
  // Too much tessellation work: 512³ grid points over 100 primitives.
  json many = json::array();
  for (int i = 0; i < 100; ++i)
    many.push_back({{"sphere", {{"center", {i, 0, 0}}, {"radius", 0.5}}}});
  const std::string work = error_of({{"csg", {{"union", many}}}, {"resolution", 512}});
  EXPECT_NE(work.find("more tessellation work than the limit"), std::string::npos) << work;
  // Too deep: a chain of unions past the limit.
  json deep = sphere;
  for (int i = 0; i < kMaxCsgDepth + 2; ++i) deep = {{"union", {deep}}};
  EXPECT_NE(error_of({{"csg", deep}}).find("nested deeper than"), std::string::npos);
}

TEST_F(CsgGltf, AMeshLeafMustBeClosed) {
  GltfBuilder b;
  const int open =
      b.add_triangles(gltf_test::kSquare, gltf_test::kSquareIndices, {{"name", "sheet"}});
  b.add_node(
      {{"name", "solid"}, {"extras", {{"radlab", {{"csg", {{"mesh", {{"node", open}}}}}}}}}});
  try {
    load_gltf(b.write_embedded(path("open.gltf")), nullptr);
    ADD_FAILURE() << "loaded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("is not closed"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace radlab
