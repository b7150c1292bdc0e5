#include "gl/gl_context.h"

// glad before osmesa.h: glad's header claims GL/gl.h's include guard, and OSMesa's
// declarations only need the GL types glad defines.
#include "gl/gl_api.h"
// clang-format off
#include <GL/osmesa.h>
// clang-format on

#include <cstdio>
#include <cstdlib>
#include <vector>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "core/error.h"

namespace radlab {

void check_gl_errors(const char* where) {
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) {
    std::fprintf(stderr, "radlab: GL error 0x%04x after %s\n", error, where);
    std::abort();
  }
}

std::string GlContext::description() const {
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return std::string("OpenGL ") + (version ? version : "?") + ", " + (renderer ? renderer : "?");
}

namespace {

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext() {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              4,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              5,
                              0};
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context_) {
      throw Error("OSMesa", "cannot create an OpenGL 4.5 core context (is libosmesa6 installed?)");
    }
    make_current();
    const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(&OSMesaGetProcAddress));
    if (version == 0 || GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 45) {
      OSMesaDestroyContext(context_);
      throw Error("OSMesa", "the context does not provide OpenGL 4.5 core");
    }
  }

  ~OsMesaContext() override { OSMesaDestroyContext(context_); }

  void make_current() override {
    if (!OSMesaMakeCurrent(context_, pixel_, GL_UNSIGNED_BYTE, 1, 1)) {
      throw Error("OSMesa", "cannot make the context current");
    }
  }

 private:
  OSMesaContext context_ = nullptr;
  unsigned char pixel_[4] = {0, 0, 0, 0};
};

}  // namespace

std::unique_ptr<GlContext> create_headless_context() { return std::make_unique<OsMesaContext>(); }

bool gl_context_is_current() {
  return OSMesaGetCurrentContext() != nullptr || glfwGetCurrentContext() != nullptr;
}

}  // namespace radlab
