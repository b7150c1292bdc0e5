#include "gl/window.h"

// glad first: it must define the GL prototypes before GLFW looks for them.
#include "gl/gl_api.h"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "core/error.h"

namespace radlab {

struct Window::Impl {
  GLFWwindow* window = nullptr;
  std::vector<InputEvent> events;
};

namespace {

Window::Impl& impl_of(GLFWwindow* w) {
  return *static_cast<Window::Impl*>(glfwGetWindowUserPointer(w));
}

void on_key(GLFWwindow* w, int key, int, int action, int mods) {
  if (action == GLFW_REPEAT && key != GLFW_KEY_N) return;  // N may auto-repeat (step, step...)
  InputEvent e;
  e.type = InputEvent::Type::key;
  e.key = key;
  e.pressed = action != GLFW_RELEASE;
  e.mods = mods;
  impl_of(w).events.push_back(e);
}

void on_button(GLFWwindow* w, int button, int action, int mods) {
  InputEvent e;
  e.type = InputEvent::Type::mouse_button;
  e.key = button;
  e.pressed = action == GLFW_PRESS;
  e.mods = mods;
  glfwGetCursorPos(w, &e.x, &e.y);
  impl_of(w).events.push_back(e);
}

void on_cursor(GLFWwindow* w, double x, double y) {
  InputEvent e;
  e.type = InputEvent::Type::mouse_move;
  e.x = x;
  e.y = y;
  impl_of(w).events.push_back(e);
}

void on_scroll(GLFWwindow* w, double dx, double dy) {
  InputEvent e;
  e.type = InputEvent::Type::scroll;
  e.x = dx;
  e.y = dy;
  impl_of(w).events.push_back(e);
}

void on_drop(GLFWwindow* w, int count, const char** paths) {
  InputEvent e;
  e.type = InputEvent::Type::drop;
  for (int i = 0; i < count; ++i) e.paths.emplace_back(paths[i]);
  impl_of(w).events.push_back(e);
}

void on_resize(GLFWwindow* w, int width, int height) {
  InputEvent e;
  e.type = InputEvent::Type::resize;
  e.x = width;
  e.y = height;
  impl_of(w).events.push_back(e);
}

}  // namespace

Window::Window(int width, int height, const std::string& title) : impl_(std::make_unique<Impl>()) {
  if (!glfwInit()) {
    const char* reason = nullptr;
    glfwGetError(&reason);
    throw Error("GLFW", std::string("cannot open a window: ") + (reason ? reason : "no display") +
                            " (use `radlab render` without a display)");
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  impl_->window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!impl_->window) {
    const char* reason = nullptr;
    glfwGetError(&reason);
    glfwTerminate();
    throw Error("GLFW", std::string("cannot create an OpenGL 4.5 core window: ") +
                            (reason ? reason : "unknown reason"));
  }
  glfwSetWindowUserPointer(impl_->window, impl_.get());
  glfwMakeContextCurrent(impl_->window);
  if (gladLoadGL(reinterpret_cast<GLADloadfunc>(&glfwGetProcAddress)) == 0) {
    glfwDestroyWindow(impl_->window);
    glfwTerminate();
    throw Error("GLFW", "cannot load OpenGL functions");
  }
  glfwSwapInterval(1);
  glfwSetKeyCallback(impl_->window, on_key);
  glfwSetMouseButtonCallback(impl_->window, on_button);
  glfwSetCursorPosCallback(impl_->window, on_cursor);
  glfwSetScrollCallback(impl_->window, on_scroll);
  glfwSetDropCallback(impl_->window, on_drop);
  glfwSetFramebufferSizeCallback(impl_->window, on_resize);
}

Window::~Window() {
  glfwDestroyWindow(impl_->window);
  glfwTerminate();
}

void* Window::native_handle() const { return impl_->window; }

void Window::make_current() { glfwMakeContextCurrent(impl_->window); }
void Window::release() { glfwMakeContextCurrent(nullptr); }
bool Window::should_close() const { return glfwWindowShouldClose(impl_->window); }
void Window::request_close() { glfwSetWindowShouldClose(impl_->window, GLFW_TRUE); }

std::vector<InputEvent> Window::poll_events() {
  glfwPollEvents();
  std::vector<InputEvent> events;
  events.swap(impl_->events);
  return events;
}

void Window::swap_buffers() { glfwSwapBuffers(impl_->window); }
void Window::set_title(const std::string& title) {
  glfwSetWindowTitle(impl_->window, title.c_str());
}

int Window::framebuffer_width() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(impl_->window, &w, &h);
  return w;
}

int Window::framebuffer_height() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(impl_->window, &w, &h);
  return h;
}

}  // namespace radlab
