#pragma once

#include "core/image.h"

namespace radlab {

// The two offscreen framebuffers every frame goes through, window or headless:
//   radiance: RGBA32F colour + 32-bit float depth, linear radiance (what EXR files hold);
//   display:  RGBA8, after exposure, tone map and sRGB (what PNG files and the screen show).
// Rendering both headless and on screen through the same targets is what makes a headless
// screenshot test mean something for the window.
class RenderTargets {
 public:
  RenderTargets() = default;
  ~RenderTargets();
  RenderTargets(const RenderTargets&) = delete;
  RenderTargets& operator=(const RenderTargets&) = delete;

  // (Re)creates the targets when the size changes.
  void resize(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }

  unsigned radiance_framebuffer() const { return radiance_fbo_; }
  unsigned radiance_texture() const { return radiance_texture_; }
  unsigned display_framebuffer() const { return display_fbo_; }

  Image read_radiance() const;
  Image8 read_display() const;

 private:
  void release();

  int width_ = 0;
  int height_ = 0;
  unsigned radiance_fbo_ = 0, radiance_texture_ = 0, depth_renderbuffer_ = 0;
  unsigned display_fbo_ = 0, display_texture_ = 0;
};

}  // namespace radlab
