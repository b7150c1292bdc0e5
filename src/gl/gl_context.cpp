#include "gl/gl_context.h"

// glad before osmesa.h: glad's header claims GL/gl.h's include guard, and OSMesa's
// declarations only need the GL types glad defines.
#include "gl/gl_api.h"
// clang-format off
#include <GL/osmesa.h>
// clang-format on

#include <dlfcn.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <type_traits>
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

// OSMesa is opened on first use rather than linked: a linked libOSMesa makes every radlab
// process map Mesa and LLVM and run their initialisers before main(), 30 ms here (radlab
// --version took 32–41 ms, an empty program linked to it 31 ms, one not linked to it 1 ms),
// which ray-traced renders, ray-cast solves and the window (GLFW opens libGL itself) never use.
struct OsMesaApi {
  decltype(&OSMesaCreateContextAttribs) create_context_attribs = nullptr;
  decltype(&OSMesaDestroyContext) destroy_context = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc_address = nullptr;
  decltype(&OSMesaGetCurrentContext) get_current_context = nullptr;
  std::string problem;  // why it could not be loaded; empty when it was
};

std::atomic<bool> osmesa_loaded{false};

// The library, opened once: a second thread asking while the first opens it waits for it (a
// function-local static's initialisation), so HeadlessRendererPreload's thread and the main
// thread can both ask.
const OsMesaApi& osmesa() {
  static const OsMesaApi api = [] {
    OsMesaApi a;
    void* library = nullptr;
    std::string why;  // the first name's failure: the second (the -dev package's) is often absent
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"}) {
      library = dlopen(name, RTLD_NOW | RTLD_LOCAL);
      if (library) break;
      const char* error = dlerror();
      if (why.empty()) why = error ? error : "not found";
    }
    if (!library) {
      a.problem = "cannot load libOSMesa.so.8 (is libosmesa6 installed?): " + why;
      return a;
    }
    auto find = [&](auto* pointer, const char* symbol) {
      *pointer = reinterpret_cast<std::remove_pointer_t<decltype(pointer)>>(dlsym(library, symbol));
      if (!*pointer && a.problem.empty()) a.problem = std::string("libOSMesa has no ") + symbol;
    };
    find(&a.create_context_attribs, "OSMesaCreateContextAttribs");
    find(&a.destroy_context, "OSMesaDestroyContext");
    find(&a.make_current, "OSMesaMakeCurrent");
    find(&a.get_proc_address, "OSMesaGetProcAddress");
    find(&a.get_current_context, "OSMesaGetCurrentContext");
    // The library stays open for the process's life: its contexts may outlive any one user.
    if (a.problem.empty()) osmesa_loaded.store(true, std::memory_order_release);
    return a;
  }();
  return api;
}

// glad's loader takes a plain function of the name; OSMesa's own is reached through the table.
GLADapiproc osmesa_proc_address(const char* name) {
  return reinterpret_cast<GLADapiproc>(osmesa().get_proc_address(name));
}

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext() : api_(osmesa()) {
    if (!api_.problem.empty()) throw Error("OSMesa", api_.problem);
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
    context_ = api_.create_context_attribs(attributes, nullptr);
    if (!context_) {
      throw Error("OSMesa", "cannot create an OpenGL 4.5 core context (is libosmesa6 installed?)");
    }
    make_current();
    const int version = gladLoadGL(&osmesa_proc_address);
    if (version == 0 || GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 45) {
      api_.destroy_context(context_);
      throw Error("OSMesa", "the context does not provide OpenGL 4.5 core");
    }
  }

  ~OsMesaContext() override { api_.destroy_context(context_); }

  void make_current() override {
    if (!api_.make_current(context_, pixel_, GL_UNSIGNED_BYTE, 1, 1)) {
      throw Error("OSMesa", "cannot make the context current");
    }
  }

  // OSMesa's way to unbind: no context and no buffer.
  void release() override { api_.make_current(nullptr, nullptr, 0, 0, 0); }

 private:
  const OsMesaApi& api_;
  OSMesaContext context_ = nullptr;
  unsigned char pixel_[4] = {0, 0, 0, 0};
};

}  // namespace

std::unique_ptr<GlContext> create_headless_context() { return std::make_unique<OsMesaContext>(); }

bool gl_context_is_current() {
  // Not loaded yet: no headless context can exist (one is made only after the load).
  const bool headless =
      osmesa_loaded.load(std::memory_order_acquire) && osmesa().get_current_context() != nullptr;
  return headless || glfwGetCurrentContext() != nullptr;
}

}  // namespace radlab
