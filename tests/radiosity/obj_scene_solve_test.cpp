// OBJ scenes through the whole radiosity pipeline: the Cornell box as OBJ + MTL solves to the
// glTF Cornell box's surface means, and so does a messy copy of it (a light 1 cm under the
// ceiling, a face wound the wrong way without normals, a repeated face, a bent quad).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "radiosity/radiosity_test_support.h"
#include "scene/scene_loader.h"

namespace radlab {
namespace {

using testing::Backend;
using testing::solve_scene;

std::map<std::string, glm::dvec3> surface_means(const Scene& scene) {
  // Coarse patches and a loose tolerance keep it quick; both boxes are solved alike.
  const testing::Solved s =
      solve_scene(scene, MeshingParams{0.14f, 1}, SolverMethod::southwell, Backend::raycast, 1e-2);
  const PowerBalance& p = s.power;
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(p.absorbed[c] + p.escaped[c] + p.unshot[c], p.emitted[c], 1e-6 * p.emitted[c]);
  }
  std::map<std::string, glm::dvec3> means;
  for (const SurfaceRadiosity& r : s.surfaces) {
    for (int c = 0; c < 3; ++c) EXPECT_TRUE(std::isfinite(r.radiosity[c])) << r.name;
    means[r.name] = r.radiosity;
  }
  return means;
}

void expect_close(const std::map<std::string, glm::dvec3>& actual,
                  const std::map<std::string, glm::dvec3>& expected, double tolerance,
                  const std::vector<std::string>& skip = {}) {
  ASSERT_EQ(actual.size(), expected.size());
  for (const auto& [name, b] : expected) {
    if (std::find(skip.begin(), skip.end(), name) != skip.end()) continue;
    ASSERT_TRUE(actual.count(name)) << name;
    const glm::dvec3 a = actual.at(name);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(a[c], b[c], tolerance * b[c] + 1e-9) << name << " channel " << c;
    }
  }
}

bool contains(const std::vector<std::string>& lines, const std::string& fragment) {
  return std::any_of(lines.begin(), lines.end(),
                     [&](const std::string& l) { return l.find(fragment) != std::string::npos; });
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void replace(std::string* text, const std::string& from, const std::string& to) {
  const std::size_t at = text->find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text->replace(at, from.size(), to);
}

// The glTF Cornell box's surface means, solved once for both tests.
const std::map<std::string, glm::dvec3>& gltf_cornell_means() {
  static const auto means =
      surface_means(load_scene(RADLAB_ASSETS_DIR "/cornell_box.gltf", nullptr));
  return means;
}

TEST(ObjSceneSolve, TheCornellBoxAsObjSolvesLikeTheGltfOne) {
  const auto& gltf = gltf_cornell_means();
  std::vector<std::string> warnings;
  const auto obj = surface_means(load_scene(RADLAB_ASSETS_DIR "/cornell_box.obj", &warnings));
  EXPECT_TRUE(warnings.empty());
  // The same box turned half a turn, which the meshing and the form factors do not see.
  expect_close(obj, gltf, 0.005);
}

TEST(ObjSceneSolve, AMessyCornellBoxStillSolvesSensibly) {
  std::string obj = read_text(RADLAB_ASSETS_DIR "/cornell_box.obj");
  // The light 1 cm under the ceiling rather than 0.1 mm.
  for (int k = 0; k < 4; ++k) replace(&obj, " 0.548700 ", " 0.538800 ");
  // A face of the tall block wound the wrong way round and stripped of its normals: its
  // neighbours' winding turns it back.
  const std::size_t tall = obj.find("g tall_block");
  const std::size_t face = obj.find("\nf ", obj.find("\nf ", tall) + 1) + 1;
  const std::size_t end = obj.find('\n', face);
  std::istringstream corners(obj.substr(face + 2, end - face - 2));
  std::vector<std::string> positions;
  for (std::string c; corners >> c;) positions.push_back(c.substr(0, c.find('/')));
  obj.replace(face, end - face,
              "f " + positions[3] + " " + positions[2] + " " + positions[1] + " " + positions[0]);
  // The back wall's face repeated from another corner, and the floor's quad bent by 1 mm.
  const std::size_t back = obj.find("\nf ", obj.find("g back_wall")) + 1;
  obj.insert(obj.find('\n', back) + 1, "f 14//4 15//4 16//4 13//4\n");
  replace(&obj, "v 0.006400 0.000000 0.000000", "v 0.006400 0.001000 0.000000");
  const std::string dir = RADLAB_TEST_OUTPUT_DIR "/messy_cornell";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/messy.obj") << obj;
  std::ofstream(dir + "/cornell_box.mtl") << read_text(RADLAB_ASSETS_DIR "/cornell_box.mtl");

  std::vector<std::string> warnings;
  const Scene scene = load_scene(dir + "/messy.obj", &warnings);
  EXPECT_TRUE(contains(warnings, "1 repeated faces dropped"));
  EXPECT_TRUE(contains(warnings, "1 faces turned round"));
  const auto messy = surface_means(scene);
  const auto& gltf = gltf_cornell_means();
  // The ceiling changes most (the light's rim now lights it), the rest by a few per cent (4 %
  // on the tall block, one face of which now has a flat normal).
  expect_close(messy, gltf, 0.07, {"ceiling"});
  std::printf("messy Cornell box: ceiling %.3f of the glTF box's\n",
              messy.at("ceiling").y / gltf.at("ceiling").y);
  EXPECT_GT(messy.at("ceiling").y, 0.5 * gltf.at("ceiling").y);
  EXPECT_LT(messy.at("ceiling").y, 2.0 * gltf.at("ceiling").y);
}

}  // namespace
}  // namespace radlab
