// Textures: sRGB decoding, sampling (wrap modes, bilinear), KHR_texture_transform, and the glTF
// loader's images (data URI, file beside the scene, buffer view), samplers and TEXCOORD sets,
// and its refusals of broken images.

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "core/error.h"
#include "core/image_io.h"
#include "scene/gltf/gltf_loader.h"
#include "scene/gltf_builder.h"
#include "scene/scene.h"
#include "scene/scene_loader.h"
#include "scene/texture.h"

namespace radlab {
namespace {

using gltf_test::Bytes;
using gltf_test::GltfBuilder;
using gltf_test::kSquare;
using gltf_test::kSquareIndices;
using gltf_test::vec3_near;
using json = nlohmann::json;

float srgb_formula(int code) {
  const double c = code / 255.0;
  return static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

// An image of 8-bit codes, row 0 at the top.
Texture texture_of(int w, int h, const std::vector<int>& codes,
                   TextureWrap wrap = TextureWrap::repeat, bool nearest = true) {
  Texture t;
  t.width = w;
  t.height = h;
  for (int c : codes) t.srgb.insert(t.srgb.end(), 3, static_cast<std::uint8_t>(c));
  t.wrap_s = t.wrap_t = wrap;
  t.nearest = nearest;
  return t;
}

TEST(Texture, SrgbCodesDecodeToLinearByTheStandardCurve) {
  EXPECT_EQ(srgb_to_linear(0), 0.0f);
  EXPECT_FLOAT_EQ(srgb_to_linear(255), 1.0f);
  for (int code : {1, 10, 11, 64, 128, 200})
    EXPECT_FLOAT_EQ(srgb_to_linear(code), srgb_formula(code));
  EXPECT_NEAR(srgb_to_linear(128), 0.2158605f, 1e-6f);
}

TEST(Texture, WrapModesPlaceCoordinatesOutsideTheImage) {
  // Two texels along u: black, white. Nearest sampling shows which one a coordinate reads.
  const std::vector<int> codes = {0, 255};
  auto at = [&](TextureWrap wrap, float u) {
    return sample_texture(texture_of(2, 1, codes, wrap), glm::vec2(u, 0.5f)).x;
  };
  EXPECT_EQ(at(TextureWrap::repeat, 0.25f), 0.0f);
  EXPECT_EQ(at(TextureWrap::repeat, 0.75f), 1.0f);
  EXPECT_EQ(at(TextureWrap::repeat, 1.25f), 0.0f);
  EXPECT_EQ(at(TextureWrap::repeat, -0.25f), 1.0f);
  EXPECT_EQ(at(TextureWrap::clamp_to_edge, 1.25f), 1.0f);
  EXPECT_EQ(at(TextureWrap::clamp_to_edge, -3.0f), 0.0f);
  EXPECT_EQ(at(TextureWrap::mirrored_repeat, 1.25f), 1.0f);  // mirrored: white, black | black...
  EXPECT_EQ(at(TextureWrap::mirrored_repeat, 1.75f), 0.0f);
  EXPECT_EQ(at(TextureWrap::mirrored_repeat, -0.25f), 0.0f);
  EXPECT_EQ(at(TextureWrap::mirrored_repeat, -0.75f), 1.0f);
}

TEST(Texture, BilinearSamplingBlendsInLinearSpaceBetweenTexelCentres) {
  const Texture t = texture_of(2, 1, {0, 128}, TextureWrap::clamp_to_edge, false);
  EXPECT_FLOAT_EQ(sample_texture(t, {0.25f, 0.5f}).x, 0.0f);  // texel 0's centre
  EXPECT_FLOAT_EQ(sample_texture(t, {0.75f, 0.5f}).x, srgb_to_linear(128));
  EXPECT_FLOAT_EQ(sample_texture(t, {0.5f, 0.5f}).x, 0.5f * srgb_to_linear(128));
  EXPECT_FLOAT_EQ(sample_texture(t, {0.0f, 0.5f}).x, 0.0f);  // clamped: texel 0 alone
}

TEST(Texture, KhrTextureTransformMapsAsTheExtensionSpecifies) {
  // The extension's example: the lower left quadrant, rotated clockwise 90°.
  TextureTransform t;
  t.offset = {0.0f, 1.0f};
  t.rotation = 1.57079632679f;
  t.scale = {0.5f, 0.5f};
  auto near = [](glm::vec2 a, glm::vec2 b) { return glm::length(a - b) < 1e-6f; };
  EXPECT_TRUE(near(t.apply({0, 0}), {0.0f, 1.0f}));
  EXPECT_TRUE(near(t.apply({1, 0}), {0.0f, 0.5f}));
  EXPECT_TRUE(near(t.apply({0, 1}), {0.5f, 1.0f}));
  EXPECT_TRUE(near(t.apply({1, 1}), {0.5f, 0.5f}));
  // Its second example flips v.
  TextureTransform flip;
  flip.offset = {0.0f, 1.0f};
  flip.scale = {1.0f, -1.0f};
  EXPECT_TRUE(near(flip.apply({0.25f, 0.25f}), {0.25f, 0.75f}));
}

// --- The loader ------------------------------------------------------------------------------

// A 2 × 2 PNG: red, green / blue, white (codes 200 where lit).
Bytes checker_png(const std::string& dir) {
  Image8 image(2, 2);
  const std::uint8_t texels[4][3] = {{200, 0, 0}, {0, 200, 0}, {0, 0, 200}, {200, 200, 200}};
  for (int i = 0; i < 4; ++i)
    for (int c = 0; c < 3; ++c) image.rgb[i * 3 + c] = texels[i][c];
  write_png(dir + "/checker.png", image);
  return gltf_test::read_file(dir + "/checker.png");
}

// The unit square with UVs (x, 1 − y) in set `set` (the other set zero), textured by image
// `image` JSON through texture 0 with `texture_info` extras merged in.
GltfBuilder textured_square(const json& image, int set = 0, const json& info_extra = json::object(),
                            const json& sampler = json()) {
  GltfBuilder b;
  std::vector<glm::vec2> uv = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
  std::vector<glm::vec2> zero(4, glm::vec2(0.0f));
  const int uv0 = b.add_accessor(b.add_buffer_view(gltf_test::bytes_of(set == 0 ? uv : zero)),
                                 gltf_test::kFloat, 4, "VEC2");
  const int uv1 = b.add_accessor(b.add_buffer_view(gltf_test::bytes_of(set == 1 ? uv : zero)),
                                 gltf_test::kFloat, 4, "VEC2");
  json info = {{"index", 0}, {"texCoord", set}};
  info.update(info_extra);
  const int m = b.add_material(
      {{"name", "textured"},
       {"pbrMetallicRoughness", {{"baseColorTexture", info}, {"metallicFactor", 0.0}}}});
  json prim = GltfBuilder::primitive(b.add_positions(kSquare),
                                     b.add_indices(std::vector<std::uint16_t>(kSquareIndices)), m);
  prim["attributes"]["TEXCOORD_0"] = uv0;
  prim["attributes"]["TEXCOORD_1"] = uv1;
  b.add_mesh_node(prim, {{"name", "square"}});
  b.doc["images"] = json::array({image});
  json texture = {{"source", 0}};
  if (!sampler.is_null()) {
    b.doc["samplers"] = json::array({sampler});
    texture["sampler"] = 0;
  }
  b.doc["textures"] = json::array({texture});
  return b;
}

std::string data_uri(const Bytes& png) {
  return "data:image/png;base64," + gltf_test::base64_encode(png);
}

// What the square's material shows at its point (x, y).
glm::vec3 albedo_at(const Scene& scene, float x, float y) {
  const Surface& s = scene.surfaces.at(0);
  // Triangle 0 is (0,0) (1,0) (1,1): barycentric b1 = x − y, b2 = y; triangle 1 the rest.
  if (x >= y) return albedo_texture_factor(scene, s, 0, {x - y, y});
  return albedo_texture_factor(scene, s, 1, {x, y - x});
}

class TextureLoaderTest : public ::testing::Test {
 protected:
  std::string dir_ = gltf_test::fresh_test_dir();
  std::vector<std::string> warnings_;
};

TEST_F(TextureLoaderTest, DataUriFileAndBufferViewImagesLoadAlike) {
  const Bytes png = checker_png(dir_);
  GltfBuilder embedded = textured_square({{"uri", data_uri(png)}});
  GltfBuilder external = textured_square({{"uri", "checker.png"}});
  GltfBuilder in_view = textured_square(json::object());
  in_view.doc["images"][0] = {{"bufferView", in_view.add_buffer_view(png)},
                              {"mimeType", "image/png"}};
  const Scene scenes[3] = {load_gltf(embedded.write_embedded(dir_ + "/a.gltf"), &warnings_),
                           load_gltf(external.write_embedded(dir_ + "/b.gltf"), &warnings_),
                           load_gltf(in_view.write_glb(dir_ + "/c.glb"), &warnings_)};
  EXPECT_TRUE(warnings_.empty()) << gltf_test::joined(warnings_);
  const float lit = srgb_to_linear(200);
  for (const Scene& scene : scenes) {
    ASSERT_EQ(scene.textures.size(), 1u);
    EXPECT_EQ(scene.textures[0].width, 2);
    EXPECT_EQ(scene.materials.at(scene.surfaces[0].material).base_color_texture.texture, 0);
    // No normals: flat ones, each triangle its own vertices, their coordinates with them.
    ASSERT_EQ(scene.surfaces[0].texcoords[0].size(), scene.surfaces[0].positions.size());
    // UV (x, 1 − y): the image's top row (red, green) lies along y = 1.
    EXPECT_TRUE(vec3_near(albedo_at(scene, 0.25f, 0.75f), {lit, 0, 0}, 1e-5f));
    EXPECT_TRUE(vec3_near(albedo_at(scene, 0.75f, 0.75f), {0, lit, 0}, 1e-5f));
    EXPECT_TRUE(vec3_near(albedo_at(scene, 0.25f, 0.25f), {0, 0, lit}, 1e-5f));
    EXPECT_TRUE(vec3_near(albedo_at(scene, 0.75f, 0.25f), {lit, lit, lit}, 1e-5f));
    EXPECT_TRUE(vec3_near(scene.textures[0].mean, glm::vec3(lit / 2), 1e-6f));
  }
}

TEST_F(TextureLoaderTest, TexcoordSetSamplerAndTransformAreRead) {
  const Bytes png = checker_png(dir_);
  const json transform = {
      {"extensions", {{"KHR_texture_transform", {{"offset", {0.5, 0.0}}, {"scale", {1.0, 1.0}}}}}}};
  GltfBuilder b = textured_square({{"uri", data_uri(png)}}, 1, transform,
                                  {{"wrapS", 33071}, {"wrapT", 33648}, {"magFilter", 9728}});
  const Scene scene = load_gltf(b.write_embedded(dir_ + "/s.gltf"), &warnings_);
  EXPECT_TRUE(warnings_.empty()) << gltf_test::joined(warnings_);
  const Material& m = scene.materials.at(scene.surfaces[0].material);
  EXPECT_EQ(m.base_color_texture.texcoord, 1);
  EXPECT_EQ(m.base_color_texture.transform.offset, glm::vec2(0.5f, 0.0f));
  EXPECT_EQ(scene.textures[0].wrap_s, TextureWrap::clamp_to_edge);
  EXPECT_EQ(scene.textures[0].wrap_t, TextureWrap::mirrored_repeat);
  EXPECT_TRUE(scene.textures[0].nearest);
  // Shifted half a texture in u and clamped: the left half reads the right column.
  const float lit = srgb_to_linear(200);
  EXPECT_TRUE(vec3_near(albedo_at(scene, 0.25f, 0.75f), {0, lit, 0}, 1e-5f));
  EXPECT_TRUE(vec3_near(albedo_at(scene, 0.75f, 0.75f), {0, lit, 0}, 1e-5f));
}

TEST_F(TextureLoaderTest, AMissingImageFileIsLeftOutWithAWarning) {
  GltfBuilder b = textured_square({{"uri", "absent.png"}});
  const Scene scene = load_gltf(b.write_embedded(dir_ + "/m.gltf"), &warnings_);
  EXPECT_TRUE(gltf_test::any_contains(warnings_, "could not be read"))
      << gltf_test::joined(warnings_);
  EXPECT_TRUE(scene.textures.empty());
  EXPECT_FALSE(scene.materials.at(scene.surfaces[0].material).base_color_texture.used());
}

// A PNG signature and IHDR claiming these dimensions, and nothing after.
Bytes png_header(std::uint32_t w, std::uint32_t h, int colour_type = 2) {
  Bytes b = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A, 0, 0, 0, 13, 'I', 'H', 'D', 'R'};
  for (std::uint32_t v : {w, h})
    for (int s = 24; s >= 0; s -= 8) b.push_back(static_cast<unsigned char>(v >> s));
  b.insert(b.end(), {8, static_cast<unsigned char>(colour_type), 0, 0, 0, 0, 0, 0, 0});
  return b;
}

void expect_rejected(const GltfBuilder& b, const std::string& path, const std::string& fragment) {
  std::vector<std::string> warnings;
  try {
    load_gltf(b.write_embedded(path), &warnings);
    ADD_FAILURE() << "loaded, expected an error containing \"" << fragment << "\"";
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), path);
    EXPECT_CONTAINS(std::string(e.what()), fragment);
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
}

TEST_F(TextureLoaderTest, BrokenImagesAndIndicesAreOneLineErrors) {
  const Bytes png = checker_png(dir_);
  expect_rejected(textured_square({{"uri", data_uri(png_header(20000, 10000))}}),
                  dir_ + "/huge.gltf", "image 0: image of 20000 x 10000 pixels is over the limit");
  expect_rejected(textured_square({{"uri", data_uri(png_header(9000, 9000))}}), dir_ + "/many.gltf",
                  "image 0: image of 9000 x 9000 pixels is over the limit");
  expect_rejected(
      textured_square({{"uri", data_uri(Bytes(png.begin(), png.begin() + png.size() / 2))}}),
      dir_ + "/truncated.gltf", "image 0: cannot decode");
  expect_rejected(textured_square({{"uri", data_uri(png_header(4, 4, 5))}}), dir_ + "/ctype.gltf",
                  "image 0: cannot decode");
  expect_rejected(textured_square({{"uri", data_uri(Bytes{'G', 'I', 'F', '8', '9', 'a', 0, 0})}}),
                  dir_ + "/gif.gltf", "image 0: not a PNG or JPEG image");
  expect_rejected(textured_square({{"uri", data_uri(Bytes{0xFF, 0xD8, 0xFF, 0xE0, 0, 16})}}),
                  dir_ + "/jpeg.gltf", "image 0: cannot decode");
  GltfBuilder b = textured_square({{"uri", data_uri(png)}});
  b.doc["textures"][0]["source"] = 7;
  expect_rejected(b, dir_ + "/source.gltf", "texture 0: image 7 out of range");
  b = textured_square({{"uri", data_uri(png)}});
  b.doc["textures"][0]["sampler"] = 3;
  expect_rejected(b, dir_ + "/sampler.gltf", "texture 0: sampler 3 out of range");
  b = textured_square({{"uri", data_uri(png)}});
  b.doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"] = 4;
  expect_rejected(b, dir_ + "/index.gltf", "baseColorTexture: texture 4 out of range");
  b = textured_square(json::object());
  b.doc["images"][0] = {{"bufferView", b.add_buffer_view(png)}, {"mimeType", "image/png"}};
  b.doc["bufferViews"].back()["byteLength"] = 100000;
  expect_rejected(b, dir_ + "/view.gltf", "overrun");
}

// --- OBJ + MTL: map_Kd -----------------------------------------------------------------------

TEST_F(TextureLoaderTest, ObjMapKdIsTheBaseColourTextureWithVFlipped) {
  checker_png(dir_);
  gltf_test::write_file(dir_ + "/scene.mtl",
                        "newmtl tex\nKd 1 1 1\nmap_Kd checker.png\n"
                        "newmtl gone\nKd 0.5 0.5 0.5\nmap_Kd absent.png\n");
  gltf_test::write_file(dir_ + "/scene.obj",
                        "mtllib scene.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                        "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                        "g a\nusemtl tex\nf 1/1 2/2 3/3 4/4\ng b\nusemtl gone\nf 1/1 2/2 3/3\n");
  const Scene scene = load_scene(dir_ + "/scene.obj", &warnings_);
  EXPECT_TRUE(gltf_test::any_contains(warnings_, "map_Kd 'absent.png' not found"))
      << gltf_test::joined(warnings_);
  ASSERT_EQ(scene.textures.size(), 1u);
  const Surface* a = gltf_test::find_surface(scene, "a");
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(scene.materials[a->material].base_color_texture.texture, 0);
  ASSERT_EQ(a->texcoords[0].size(), a->positions.size());
  // OBJ's v points up, glTF's down: the image's top row (red, green) lies along y = 1.
  const float lit = srgb_to_linear(200);
  const Scene only_a = [&] {
    Scene s = scene;
    s.surfaces = {*a};
    return s;
  }();
  EXPECT_TRUE(vec3_near(albedo_at(only_a, 0.25f, 0.75f), {lit, 0, 0}, 1e-5f));
  EXPECT_TRUE(vec3_near(albedo_at(only_a, 0.75f, 0.25f), {lit, lit, lit}, 1e-5f));
  EXPECT_FALSE(
      scene.materials[gltf_test::find_surface(scene, "b")->material].base_color_texture.used());
}

TEST_F(TextureLoaderTest, ObjMapKdOutsideTheFolderOrBrokenIsAnError) {
  gltf_test::write_file(dir_ + "/bad.png", Bytes{0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A, 1});
  for (const auto& [map, fragment] :
       {std::pair<std::string, std::string>{"../x.png",
                                            "map_Kd '../x.png' leaves the scene's folder"},
        {"bad.png", "map_Kd 'bad.png': cannot decode"}}) {
    gltf_test::write_file(dir_ + "/s.mtl", "newmtl m\nKd 1 1 1\nmap_Kd " + map + "\n");
    gltf_test::write_file(
        dir_ + "/s.obj",
        "mtllib s.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nusemtl m\nf 1/1 2/1 3/1\n");
    try {
      load_scene(dir_ + "/s.obj", &warnings_);
      ADD_FAILURE() << "loaded " << map;
    } catch (const Error& e) {
      EXPECT_CONTAINS(std::string(e.what()), fragment);
    }
  }
}

}  // namespace
}  // namespace radlab
