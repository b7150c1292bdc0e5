#include "app/viewer/viewer_controls.h"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

namespace radlab {
namespace {

Camera cornell_camera() {
  Camera c;
  c.eye = glm::vec3(0.278f, 0.273f, -0.8f);
  c.target = glm::vec3(0.278f, 0.273f, 0.28f);
  c.yfov = 0.686f;
  return c;
}

InputEvent key(int k, int mods = 0) {
  InputEvent e;
  e.type = InputEvent::Type::key;
  e.key = k;
  e.pressed = true;
  e.mods = mods;
  return e;
}

InputEvent button(int b, bool pressed, double x, double y, int mods = 0) {
  InputEvent e;
  e.type = InputEvent::Type::mouse_button;
  e.key = b;
  e.pressed = pressed;
  e.x = x;
  e.y = y;
  e.mods = mods;
  return e;
}

InputEvent move(double x, double y) {
  InputEvent e;
  e.type = InputEvent::Type::mouse_move;
  e.x = x;
  e.y = y;
  return e;
}

void expect_near(glm::vec3 a, glm::vec3 b, float tolerance = 1e-5f) {
  EXPECT_LT(glm::length(a - b), tolerance) << a.x << "," << a.y << "," << a.z;
}

TEST(OrbitCamera, StartsExactlyAtTheCameraItWasMadeFrom) {
  const Camera c = cornell_camera();
  const Camera v = orbit_view(make_orbit_camera(c));
  expect_near(v.eye, c.eye);
  expect_near(v.target, c.target);
  EXPECT_EQ(v.yfov, c.yfov);
}

TEST(ViewerControls, LeftDragOrbitsAboutThePivotKeepingDistance) {
  ViewerControls controls;
  controls.orbit = make_orbit_camera(cornell_camera());
  const float distance = glm::length(cornell_camera().eye - cornell_camera().target);
  handle_input(&controls, button(InputEvent::button_left, true, 100, 100), 600);
  handle_input(&controls, move(200, 130), 600);
  handle_input(&controls, button(InputEvent::button_left, false, 200, 130), 600);
  const Camera v = orbit_view(controls.orbit);
  EXPECT_NEAR(glm::length(v.eye - v.target), distance, 1e-5f);
  expect_near(v.target, cornell_camera().target);
  EXPECT_GT(glm::length(v.eye - cornell_camera().eye), 0.1f);
  // Motion without a button pressed changes nothing.
  handle_input(&controls, move(400, 400), 600);
  expect_near(orbit_view(controls.orbit).eye, v.eye);
}

TEST(ViewerControls, ShiftDragAndMiddleDragPanThePivot) {
  for (bool middle : {false, true}) {
    ViewerControls controls;
    controls.orbit = make_orbit_camera(cornell_camera());
    const int b = middle ? InputEvent::button_middle : InputEvent::button_left;
    handle_input(&controls, button(b, true, 0, 0, middle ? 0 : InputEvent::mod_shift), 600);
    handle_input(&controls, move(-60, 0), 600);  // drag left: the scene follows the cursor
    const Camera v = orbit_view(controls.orbit);
    // Dragging left moves the scene left on screen, so the pivot moves to the camera's right,
    // which is -x for a camera looking along +z with up +y.
    EXPECT_LT(v.target.x, cornell_camera().target.x);
    EXPECT_NEAR(v.target.y, cornell_camera().target.y, 1e-6f);
    expect_near(v.eye - v.target, cornell_camera().eye - cornell_camera().target);
  }
}

TEST(ViewerControls, WheelZoomsAndHomeResets) {
  ViewerControls controls;
  controls.orbit = make_orbit_camera(cornell_camera());
  InputEvent wheel;
  wheel.type = InputEvent::Type::scroll;
  wheel.y = 3.0;
  const float before = controls.orbit.distance;
  handle_input(&controls, wheel, 600);
  EXPECT_LT(controls.orbit.distance, before);
  handle_input(&controls, key(InputEvent::key_home), 600);
  expect_near(orbit_view(controls.orbit).eye, cornell_camera().eye);
}

TEST(ViewerControls, KeysRaiseRequests) {
  ViewerControls controls;
  controls.orbit = make_orbit_camera(cornell_camera());
  handle_input(&controls, key(InputEvent::key_q), 600);
  EXPECT_FALSE(controls.quit) << "Q alone must not quit";
  handle_input(&controls, key(InputEvent::key_q, InputEvent::mod_control), 600);
  EXPECT_TRUE(controls.quit);
  handle_input(&controls, key(InputEvent::key_f12), 600);
  EXPECT_TRUE(controls.screenshot);
  handle_input(&controls, key(InputEvent::key_space), 600);
  EXPECT_TRUE(controls.toggle_running);
  handle_input(&controls, key(InputEvent::key_n), 600);
  EXPECT_TRUE(controls.step);
  handle_input(&controls, key(InputEvent::key_backspace), 600);
  EXPECT_TRUE(controls.reset);
  handle_input(&controls, key(InputEvent::key_r), 600);
  EXPECT_TRUE(controls.raytrace);
  InputEvent drop;
  drop.type = InputEvent::Type::drop;
  drop.paths = {"a.gltf", "b.glb"};
  handle_input(&controls, drop, 600);
  EXPECT_EQ(controls.open_paths, (std::vector<std::string>{"a.gltf", "b.glb"}));
}

}  // namespace
}  // namespace radlab
