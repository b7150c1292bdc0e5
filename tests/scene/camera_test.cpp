// Cameras: the framing, default and look-up helpers of camera.h, and glTF cameras (with their
// kin, punctual lights) as the loader places them by their nodes.

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/trigonometric.hpp>

#include "scene/camera.h"
#include "scene/gltf/gltf_loader.h"
#include "scene/gltf_builder.h"

namespace radlab {
namespace {

using gltf_test::GltfBuilder;
using gltf_test::vec3_near;
using json = nlohmann::json;

std::vector<glm::vec3> corners(const Bounds& b) {
  std::vector<glm::vec3> out;
  for (int i = 0; i < 8; ++i) {
    out.emplace_back(i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y,
                     i & 4 ? b.max.z : b.min.z);
  }
  return out;
}

// Whether `p` lands inside the clip volume (x, y and z in [-w, w], w > 0).
::testing::AssertionResult in_view(const Camera& c, float aspect, const Bounds& bounds,
                                   glm::vec3 p) {
  const glm::vec4 clip = projection_matrix(c, aspect, bounds) * view_matrix(c) * glm::vec4(p, 1);
  const float w = clip.w;
  if (w > 0 && std::abs(clip.x) <= w && std::abs(clip.y) <= w && std::abs(clip.z) <= w) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "(" << p.x << ", " << p.y << ", " << p.z << ") has clip coordinates (" << clip.x << ", "
         << clip.y << ", " << clip.z << ", " << w << ")";
}

TEST(FramingCamera, ShowsTheWholeBoundingSphere) {
  const Bounds cases[] = {
      {{-1, -1, -1}, {1, 1, 1}},
      {{-1, -2, -3}, {4, 5, 6}},
      {{0, 0, 0}, {0.556f, 0.5488f, 0.5592f}},  // the Cornell box
      {{-100, 0, -100}, {100, 0, 100}},         // a flat floor: no height at all
      {{1000, 1000, 1000}, {1000.001f, 1000.002f, 1000.001f}},
  };
  for (const Bounds& b : cases) {
    for (float yfov : {0.3f, 0.8f, 1.5f}) {
      for (float aspect : {1.0f, 16.0f / 9.0f}) {
        SCOPED_TRACE(::testing::Message()
                     << "bounds max " << b.max.x << " yfov " << yfov << " aspect " << aspect);
        const Camera c = framing_camera(b, yfov);
        EXPECT_EQ(c.yfov, yfov);
        EXPECT_TRUE(vec3_near(c.target, b.center(), 0.0f));
        EXPECT_GT(c.eye.z, b.center().z);  // in front, on the +z side
        EXPECT_GT(c.eye.y, b.center().y);  // a little above
        for (const glm::vec3& p : corners(b)) EXPECT_TRUE(in_view(c, aspect, b, p));
        // The sphere itself, not only the box: its extreme points along each axis and diagonal.
        for (int i = 0; i < 27; ++i) {
          const glm::vec3 d(i % 3 - 1, i / 3 % 3 - 1, i / 9 - 1);
          if (d == glm::vec3(0)) continue;
          const glm::vec3 p = b.center() + 0.999f * b.radius() * glm::normalize(d);
          EXPECT_TRUE(in_view(c, aspect, b, p));
        }
      }
    }
  }
}

TEST(FramingCamera, ViewMatrixLooksFromTheEyeAtTheTarget) {
  const Camera c = framing_camera(Bounds{{-1, -2, -3}, {4, 5, 6}}, 0.8f);
  const glm::mat4 v = view_matrix(c);
  EXPECT_TRUE(vec3_near(glm::vec3(v * glm::vec4(c.eye, 1)), glm::vec3(0), 1e-5f));
  const float distance = glm::length(c.target - c.eye);
  EXPECT_TRUE(vec3_near(glm::vec3(v * glm::vec4(c.target, 1)), glm::vec3(0, 0, -distance), 1e-4f));
  EXPECT_GT((v * glm::vec4(c.up, 0)).y, 0.9f);
}

Scene scene_with_cameras(const std::vector<std::string>& names) {
  Scene scene;
  scene.surfaces.push_back(Surface{"s", 0, {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}}, {}, {{0, 1, 2}}});
  for (std::size_t i = 0; i < names.size(); ++i) {
    Camera c;
    c.name = names[i];
    c.eye = glm::vec3(float(i), 1, 5);
    scene.cameras.push_back(c);
  }
  return scene;
}

TEST(DefaultCamera, IsTheFirstGltfCamera) {
  const Scene scene = scene_with_cameras({"first", "second"});
  const Camera c = default_camera(scene);
  EXPECT_EQ(c.name, "first");
  EXPECT_EQ(c.eye, scene.cameras[0].eye);
}

TEST(DefaultCamera, FramesTheSceneWhenThereIsNone) {
  const Scene scene = scene_with_cameras({});
  const Camera c = default_camera(scene);
  const Bounds b = scene_bounds(scene);
  const Camera expected = framing_camera(b, glm::radians(40.0f));
  EXPECT_EQ(c.name, "framing");
  EXPECT_EQ(c.eye, expected.eye);
  EXPECT_EQ(c.target, b.center());
  EXPECT_FLOAT_EQ(c.yfov, glm::radians(40.0f));
  for (const glm::vec3& p : corners(b)) EXPECT_TRUE(in_view(c, 1.0f, b, p));
  // An empty scene still gets a usable camera.
  const Camera empty = default_camera(Scene{});
  EXPECT_GT(glm::length(empty.target - empty.eye), 0.0f);
}

TEST(FindCamera, FindsByName) {
  const Scene scene = scene_with_cameras({"a", "b"});
  EXPECT_EQ(find_camera(scene, "b"), &scene.cameras[1]);
  EXPECT_EQ(find_camera(scene, "a"), &scene.cameras[0]);
  EXPECT_EQ(find_camera(scene, "c"), nullptr);
  EXPECT_EQ(find_camera(scene, ""), nullptr);
}

class GltfCameraTest : public ::testing::Test {
 protected:
  GltfCameraTest() {
    // Geometry off to the -x side, around (-5, 0.5, 0.5).
    b_.add_triangles({{-5, 0, 0}, {-5, 1, 0}, {-5, 0, 1}}, {0, 1, 2});
  }
  Scene load() { return load_gltf(b_.write_embedded(dir_ + "/scene.gltf"), &warnings_); }

  GltfBuilder b_;
  std::string dir_ = gltf_test::fresh_test_dir();
  std::vector<std::string> warnings_;
};

TEST_F(GltfCameraTest, PerspectiveCameraIsPlacedByItsNode) {
  const int cam = b_.add_camera({{"name", "cam"},
                                 {"type", "perspective"},
                                 {"perspective", {{"yfov", 0.6}, {"znear", 0.01}}}});
  // 90° about +y turns the camera's -z view direction to -x.
  b_.add_node({{"name", "cam_node"},
               {"camera", cam},
               {"translation", {1, 2, 3}},
               {"rotation", {0, gltf_test::kHalfSqrt2, 0, gltf_test::kHalfSqrt2}}});
  const Scene scene = load();
  EXPECT_TRUE(warnings_.empty()) << gltf_test::joined(warnings_);
  ASSERT_EQ(scene.cameras.size(), 1u);
  const Camera& c = scene.cameras[0];
  EXPECT_EQ(c.name, "cam");
  EXPECT_EQ(c.eye, glm::vec3(1, 2, 3));
  EXPECT_FLOAT_EQ(c.yfov, 0.6f);
  const glm::vec3 forward = glm::normalize(c.target - c.eye);
  EXPECT_TRUE(vec3_near(forward, glm::vec3(-1, 0, 0), 1e-6f));
  EXPECT_TRUE(vec3_near(c.up, glm::vec3(0, 1, 0), 1e-6f));
  // The target lies at the depth of the scene's centre, for orbiting.
  const float depth = glm::dot(scene_bounds(scene).center() - c.eye, forward);
  EXPECT_NEAR(glm::length(c.target - c.eye), depth, 1e-5f);
  EXPECT_EQ(find_camera(scene, "cam"), &scene.cameras[0]);
  EXPECT_EQ(default_camera(scene).eye, c.eye);
}

TEST_F(GltfCameraTest, TiltedCameraKeepsItsUpPerpendicularToItsView) {
  // −30° about x, under a parent that moves it: looks down, up leans back.
  const float s = std::sin(glm::radians(-15.0f));
  const float co = std::cos(glm::radians(-15.0f));
  const int cam =
      b_.add_camera({{"type", "perspective"}, {"perspective", {{"yfov", 0.9}, {"znear", 0.1}}}});
  const int child = b_.add_node({{"camera", cam}, {"rotation", {s, 0, 0, co}}}, false);
  b_.add_node({{"translation", {0, 4, 0}}, {"children", json::array({child})}});
  const Scene scene = load();
  ASSERT_EQ(scene.cameras.size(), 1u);
  const Camera& c = scene.cameras[0];
  EXPECT_EQ(c.name, "node" + std::to_string(child));  // unnamed camera: its node's name
  EXPECT_EQ(c.eye, glm::vec3(0, 4, 0));
  const float half = 0.5f, root3 = std::sqrt(3.0f) / 2;
  EXPECT_TRUE(vec3_near(glm::normalize(c.target - c.eye), glm::vec3(0, -half, -root3), 1e-6f));
  EXPECT_TRUE(vec3_near(c.up, glm::vec3(0, root3, -half), 1e-6f));
}

TEST_F(GltfCameraTest, OrthographicCameraIsSkippedWithAWarning) {
  const int ortho = b_.add_camera(
      {{"name", "flat"},
       {"type", "orthographic"},
       {"orthographic", {{"xmag", 1.0}, {"ymag", 1.0}, {"znear", 0.01}, {"zfar", 10.0}}}});
  const int persp =
      b_.add_camera({{"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.1}}}});
  b_.add_node({{"camera", ortho}});
  b_.add_node({{"name", "kept"}, {"camera", persp}});
  const Scene scene = load();
  ASSERT_EQ(scene.cameras.size(), 1u);
  EXPECT_EQ(scene.cameras[0].name, "kept");
  ASSERT_EQ(warnings_.size(), 1u) << gltf_test::joined(warnings_);
  EXPECT_CONTAINS(warnings_[0], "'flat'");
  EXPECT_CONTAINS(warnings_[0], "orthographic");
}

TEST_F(GltfCameraTest, PunctualLightsArePlacedByTheirNodesToo) {
  GltfBuilder& b = b_;
  const int bulb = b.add_light({{"name", "bulb"},
                                {"type", "point"},
                                {"color", {1.0, 0.5, 0.25}},
                                {"intensity", 12.0},
                                {"range", 5.0}});
  const int spot = b.add_light({{"name", "spot"},
                                {"type", "spot"},
                                {"intensity", 100.0},
                                {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.6}}}});
  b.add_node(
      {{"translation", {1, 2, 3}}, {"extensions", {{"KHR_lights_punctual", {{"light", bulb}}}}}});
  // 90° about +x turns the light's -z to +y; the parent moves it.
  const int child = b.add_node({{"translation", {-1, 4, 0}},
                                {"rotation", {gltf_test::kHalfSqrt2, 0, 0, gltf_test::kHalfSqrt2}},
                                {"extensions", {{"KHR_lights_punctual", {{"light", spot}}}}}},
                               false);
  b.add_node({{"translation", {10, 0, 0}}, {"children", json::array({child})}});
  const Scene scene = load();
  EXPECT_TRUE(warnings_.empty()) << gltf_test::joined(warnings_);
  ASSERT_EQ(scene.lights.size(), 2u);
  const Light& p = scene.lights[0];
  EXPECT_EQ(p.name, "bulb");
  EXPECT_EQ(p.type, Light::Type::point);
  EXPECT_EQ(p.position, glm::vec3(1, 2, 3));
  EXPECT_EQ(p.color, glm::vec3(1.0f, 0.5f, 0.25f));
  EXPECT_EQ(p.intensity, 12.0f);
  EXPECT_EQ(p.range, 5.0f);
  const Light& s = scene.lights[1];
  EXPECT_EQ(s.name, "spot");
  EXPECT_EQ(s.type, Light::Type::spot);
  EXPECT_TRUE(vec3_near(s.position, glm::vec3(9, 4, 0), 1e-6f));
  EXPECT_TRUE(vec3_near(s.direction, glm::vec3(0, 1, 0), 1e-6f));
  EXPECT_EQ(s.color, glm::vec3(1.0f));
  EXPECT_EQ(s.intensity, 100.0f);
  EXPECT_FLOAT_EQ(s.inner_cone, 0.2f);
  EXPECT_FLOAT_EQ(s.outer_cone, 0.6f);
}

TEST_F(GltfCameraTest, NegativeLightColourOrIntensityIsClampedWithAWarning) {
  const int light = b_.add_light(
      {{"name", "odd"}, {"type", "point"}, {"color", {1.0, -0.5, 0.25}}, {"intensity", -3.0}});
  b_.add_node({{"extensions", {{"KHR_lights_punctual", {{"light", light}}}}}});
  const Scene scene = load();
  ASSERT_EQ(scene.lights.size(), 1u);
  EXPECT_EQ(scene.lights[0].intensity, 0.0f);
  EXPECT_EQ(scene.lights[0].color, glm::vec3(1.0f, 0.0f, 0.25f));
  ASSERT_EQ(warnings_.size(), 1u) << gltf_test::joined(warnings_);
  EXPECT_CONTAINS(warnings_[0], "clamped");
}

}  // namespace
}  // namespace radlab
