#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gl/gl_context.h"

namespace radlab {

// Input as plain data, so viewer logic can be tested without a window.
struct InputEvent {
  enum class Type { key, mouse_button, mouse_move, scroll, drop, resize };
  enum Key {
    key_space = 32,
    key_escape = 256,
    key_enter = 257,
    key_tab = 258,
    key_backspace = 259,
    key_home = 268,
    key_f12 = 301,
    key_n = 'N',
    key_q = 'Q',
    key_r = 'R'
  };
  enum Mods { mod_shift = 1, mod_control = 2, mod_alt = 4 };
  enum Button { button_left = 0, button_right = 1, button_middle = 2 };

  Type type = Type::key;
  int key = 0;  // key: GLFW key code (letters are their upper-case ASCII); button: Button
  bool pressed = false;
  int mods = 0;
  double x = 0.0, y = 0.0;         // mouse_move: cursor; scroll: offsets; resize: framebuffer size
  std::vector<std::string> paths;  // drop
};

// A GLFW window with an OpenGL 4.5 core context, current on the calling thread.
// Throws Error("GLFW", ...) when there is no display or no such context.
class Window final : public GlContext {
 public:
  Window(int width, int height, const std::string& title);
  ~Window() override;

  void make_current() override;
  void release() override;
  bool should_close() const;
  void request_close();
  // Events since the last call.
  std::vector<InputEvent> poll_events();
  void swap_buffers();
  void set_title(const std::string& title);
  int framebuffer_width() const;
  int framebuffer_height() const;
  // The GLFWwindow, for the GUI overlay (src/gl only).
  void* native_handle() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace radlab
