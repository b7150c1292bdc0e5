#pragma once

#include <cstdint>

#include "core/image.h"

namespace radlab {

class Window;

// Dear ImGui on the viewer's window: its GLFW and OpenGL 3 back ends, set up once. The panels
// (src/app/viewer/viewer_panels.cpp) issue ImGui calls between begin_frame() and render(); nothing
// outside these two files sees an ImGui type.
class GuiOverlay {
 public:
  explicit GuiOverlay(Window& window);
  ~GuiOverlay();
  GuiOverlay(const GuiOverlay&) = delete;
  GuiOverlay& operator=(const GuiOverlay&) = delete;

  void begin_frame();
  // Draws the panels over whatever the default framebuffer holds.
  void render();
  // Whether the panels own the mouse or keyboard this frame (a drag on a slider must not
  // orbit the camera; typing a path must not pause the solve).
  bool wants_mouse() const;
  bool wants_keyboard() const;

  // A texture for ImGui::Image (thumbnails), replacing `texture` when it is not 0.
  std::uintptr_t upload_texture(const Image8& image, std::uintptr_t texture = 0);
  void delete_texture(std::uintptr_t texture);
};

}  // namespace radlab
