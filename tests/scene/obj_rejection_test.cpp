// Broken and hostile OBJ/MTL files: the loader throws radlab::Error naming the file, with one
// line saying what is wrong, reads nothing outside the scene's folder and never crashes.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"
#include "scene/gltf_builder.h"
#include "scene/obj/obj_loader.h"
#include "scene/obj/obj_model.h"

namespace radlab {
namespace {

namespace fs = std::filesystem;

constexpr const char* kObjSquare = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";

class ObjRejectionTest : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = dir_ + "/" + name;
    gltf_test::write_file(path, text);
    return path;
  }
  // Loads `path`, expecting an Error about it whose one-line message contains `fragment`.
  void expect_rejected(const std::string& path, const std::string& fragment,
                       const LoadLimits& limits = {}) {
    SCOPED_TRACE(path);
    try {
      load_obj(path, nullptr, limits);
      ADD_FAILURE() << "loaded, expected an error containing \"" << fragment << "\"";
    } catch (const Error& e) {
      EXPECT_EQ(e.subject(), path);
      EXPECT_CONTAINS(std::string(e.what()), fragment);
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "threw something other than radlab::Error: " << e.what();
    }
  }
  void expect_rejected_text(const std::string& obj, const std::string& fragment) {
    expect_rejected(write("bad.obj", obj), fragment);
  }
  std::string dir_ = gltf_test::fresh_test_dir();
};

TEST_F(ObjRejectionTest, IndicesOutOfRange) {
  expect_rejected_text(std::string(kObjSquare) + "f 1 2 9\n",
                       "vertex index 9 is past the 4 vertices");
  expect_rejected_text(std::string(kObjSquare) + "g wall\nf -9 1 2\n",
                       "face 1 (in 'wall'): a relative vertex index reaches before the first");
  expect_rejected_text(std::string(kObjSquare) + "f 0 1 2\n",
                       "line 5: a face index is 0 or not a number");
  expect_rejected_text("f 1 2 3\n", "vertex index 1 is past the 0 vertices");
  // A normal index out of range costs only the normals.
  std::vector<std::string> warnings;
  const Scene scene =
      load_obj(write("normals.obj", std::string(kObjSquare) + "f 1//5 2//5 3//5\n"), &warnings);
  EXPECT_EQ(triangle_count(scene), 1u);
  EXPECT_TRUE(gltf_test::any_contains(warnings, "normal indices out of range"))
      << gltf_test::joined(warnings);
}

TEST_F(ObjRejectionTest, CoordinatesThatAreNotFinite) {
  expect_rejected_text("v 1e39 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "vertex 1 is not finite");
  expect_rejected_text("v 0e999999999 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "not finite");
  // The parser's exponent arithmetic would overflow on these.
  expect_rejected_text("v 1e2147483649 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
                       "line 1: a number's exponent has more than 9 digits");
  // Unused, the same vertex is harmless.
  std::vector<std::string> warnings;
  const Scene scene =
      load_obj(write("unused.obj", std::string(kObjSquare) + "v 1e39 0 0\nf 1 2 3\n"), &warnings);
  EXPECT_EQ(triangle_count(scene), 1u);
}

TEST_F(ObjRejectionTest, FilesThatAreNotObj) {
  expect_rejected(dir_ + "/absent.obj", "cannot open");
  expect_rejected_text("", "empty");
  expect_rejected_text(std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16), "not an OBJ file");
  std::string face = "f";
  for (int i = 0; i < 300; ++i) face += " 1";
  expect_rejected_text(std::string(kObjSquare) + face + "\n",
                       "a face of 300 corners (at most 255)");
}

TEST_F(ObjRejectionTest, MaterialLibrariesOutsideTheScenesFolderAreNotRead) {
  fs::create_directories(dir_ + "/inner");
  gltf_test::write_file(dir_ + "/secret.mtl", "newmtl red\nKd 1 0 0\n");
  const std::pair<std::string, std::string> cases[] = {
      {"../secret.mtl", "mtllib '../secret.mtl' leaves the scene's folder ('..')"},
      {"sub/../../secret.mtl", "leaves the scene's folder"},
      {"/etc/passwd", "mtllib '/etc/passwd' is an absolute path"},
      {"C:/scene.mtl", "is an absolute path"},
      {"http://example.com/a.mtl", "names a remote resource"},
  };
  for (const auto& [name, fragment] : cases) {
    SCOPED_TRACE(name);
    gltf_test::write_file(dir_ + "/inner/scene.obj",
                          "mtllib " + name + "\n" + kObjSquare + "usemtl red\nf 1 2 3\n");
    expect_rejected(dir_ + "/inner/scene.obj", fragment);
  }
  // A harmless name whose file is a link out of the folder.
  fs::create_symlink("../secret.mtl", dir_ + "/inner/link.mtl");
  gltf_test::write_file(dir_ + "/inner/link.obj",
                        std::string("mtllib link.mtl\n") + kObjSquare + "f 1 2 3\n");
  expect_rejected(dir_ + "/inner/link.obj",
                  "mtllib 'link.mtl' resolves outside the scene's folder");
}

TEST_F(ObjRejectionTest, BadMaterialValues) {
  write("bad.mtl", "newmtl hot\nKe 1e39 0 0\n");
  expect_rejected(
      write("hot.obj", std::string("mtllib bad.mtl\n") + kObjSquare + "usemtl hot\nf 1 2 3\n"),
      "material 'hot': Ke is not finite");
  write("neg.mtl", "newmtl neg\nKd -1 0.5 0.5\nKe -2 1 1\nNi 0.2\nillum 7\n");
  std::vector<std::string> warnings;
  const Scene scene = load_obj(
      write("neg.obj", std::string("mtllib neg.mtl\n") + kObjSquare + "usemtl neg\nf 1 2 3\n"),
      &warnings);
  ASSERT_EQ(scene.materials.size(), 1u);
  EXPECT_EQ(scene.materials[0].emission, glm::vec3(0, 1, 1));
  EXPECT_EQ(scene.materials[0].ior, 1.5f);
  EXPECT_TRUE(gltf_test::any_contains(warnings, "negative Ke")) << gltf_test::joined(warnings);
  EXPECT_TRUE(gltf_test::any_contains(warnings, "Ni 0.2")) << gltf_test::joined(warnings);
  write("long.mtl", "newmtl x\nKd 1e-2147483649 0 0\n");
  expect_rejected(write("long.obj", std::string("mtllib long.mtl\n") + kObjSquare + "f 1 2 3\n"),
                  "mtllib 'long.mtl' line 2: a number's exponent");
}

TEST_F(ObjRejectionTest, LimitsAreEnforced) {
  const std::string file = write("square.obj", std::string(kObjSquare) + "f 1 2 3 4\n");
  LoadLimits small_file;
  small_file.max_file_bytes = 10;
  expect_rejected(file, "over the limit of 10 bytes", small_file);
  LoadLimits one_triangle;
  one_triangle.max_triangles = 1;
  expect_rejected(file, "more than 1 triangles, over the limit", one_triangle);
  expect_rejected(write("points.obj", std::string(kObjSquare) + kObjSquare + "f 1 2 3\n"),
                  "vertices, normals or texture coordinates, over the limit", one_triangle);
  // Materials are counted over all the libraries a file names.
  std::string half;
  for (int i = 0; i < 10000; ++i) half += "newmtl m" + std::to_string(i) + "\n";
  const std::map<std::string, std::string> libraries = {{"a.mtl", half}, {"b.mtl", half}};
  try {
    load_obj_from_memory("mtllib a.mtl\nmtllib b.mtl\nv 0 0 0\n", "mem.obj", nullptr, {},
                         &libraries);
    ADD_FAILURE() << "loaded";
  } catch (const Error& e) {
    EXPECT_CONTAINS(std::string(e.what()), "mtllib 'b.mtl': more than 16384 materials in all");
  }
  // An in-memory material library counts against the file limit too.
  const std::map<std::string, std::string> mtl = {{"big.mtl", std::string(64, '#')}};
  LoadLimits small;
  small.max_file_bytes = 60;
  try {
    load_obj_from_memory("mtllib big.mtl\nv 0 0 0\n", "mem.obj", nullptr, small, &mtl);
    ADD_FAILURE() << "loaded";
  } catch (const Error& e) {
    EXPECT_CONTAINS(std::string(e.what()), "over the limit");
  }
}

// tinyobjloader ends a line at a lone carriage return too: the checks before it must see the
// same lines (the fuzzer's find: a skin weight after "\r" reached its int conversion).
TEST(ObjTextForParser, SeesTheLinesALoneCarriageReturnEnds) {
  EXPECT_EQ(obj_text_for_parser("g a\rvw 1 1e38 0.5\r\n  vw 2 3 0.5\nv 0 0 0\n"),
            "g a\r#w 1 1e38 0.5\r\n  #w 2 3 0.5\nv 0 0 0\n");
  EXPECT_EQ(obj_text_for_parser("vwx 1\rv 1 2 3"), "vwx 1\rv 1 2 3");  // not a vw line
}

}  // namespace
}  // namespace radlab
