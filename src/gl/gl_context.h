#pragma once

#include <memory>
#include <string>

namespace radlab {

// An OpenGL 4.5 core context, current on the calling thread, with glad's function table loaded
// for it. Two kinds exist: a headless OSMesa context (below) and a GLFW window (window.h).
// glad keeps one global table, so a process uses one kind at a time.
class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual void make_current() = 0;
  // No longer current on the calling thread, so that another thread may make it current.
  virtual void release() = 0;
  // "OpenGL 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string description() const;
};

// A context without a window or display, rendered by Mesa on the CPU (llvmpipe) through
// OSMesa. Renders go into framebuffer objects, so the context's own buffer is a token 1×1.
// Throws Error("OSMesa", ...) when no 4.5 core context can be made.
std::unique_ptr<GlContext> create_headless_context();

// Whether some OpenGL context is current on this thread (through glad's table, so after a
// context of either kind was made).
bool gl_context_is_current();

}  // namespace radlab
