#include "gl/render_targets.h"

#include <cassert>
#include <cstring>

#include "gl/gl_api.h"

namespace radlab {

RenderTargets::~RenderTargets() { release(); }

void RenderTargets::release() {
  glDeleteFramebuffers(1, &radiance_fbo_);
  glDeleteFramebuffers(1, &display_fbo_);
  glDeleteTextures(1, &radiance_texture_);
  glDeleteTextures(1, &display_texture_);
  glDeleteRenderbuffers(1, &depth_renderbuffer_);
  radiance_fbo_ = display_fbo_ = radiance_texture_ = display_texture_ = depth_renderbuffer_ = 0;
}

void RenderTargets::resize(int width, int height) {
  assert(width > 0 && height > 0);
  if (width == width_ && height == height_) return;
  release();
  width_ = width;
  height_ = height;

  glCreateTextures(GL_TEXTURE_2D, 1, &radiance_texture_);
  glTextureStorage2D(radiance_texture_, 1, GL_RGBA32F, width, height);
  glCreateRenderbuffers(1, &depth_renderbuffer_);
  glNamedRenderbufferStorage(depth_renderbuffer_, GL_DEPTH_COMPONENT32F, width, height);
  glCreateFramebuffers(1, &radiance_fbo_);
  glNamedFramebufferTexture(radiance_fbo_, GL_COLOR_ATTACHMENT0, radiance_texture_, 0);
  glNamedFramebufferRenderbuffer(radiance_fbo_, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                 depth_renderbuffer_);

  glCreateTextures(GL_TEXTURE_2D, 1, &display_texture_);
  glTextureStorage2D(display_texture_, 1, GL_RGBA8, width, height);
  glCreateFramebuffers(1, &display_fbo_);
  glNamedFramebufferTexture(display_fbo_, GL_COLOR_ATTACHMENT0, display_texture_, 0);

  assert(glCheckNamedFramebufferStatus(radiance_fbo_, GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE);
  assert(glCheckNamedFramebufferStatus(display_fbo_, GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE);
  RADLAB_CHECK_GL("RenderTargets::resize");
}

Image RenderTargets::read_radiance() const {
  Image image(width_, height_);
  std::vector<float> rgb(static_cast<size_t>(width_) * height_ * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTextureImage(radiance_texture_, 0, GL_RGB, GL_FLOAT,
                    static_cast<GLsizei>(rgb.size() * sizeof(float)), rgb.data());
  // GL's rows run bottom-up; image files' top-down.
  for (int y = 0; y < height_; ++y) {
    std::memcpy(&image.pixels[static_cast<size_t>(height_ - 1 - y) * width_],
                &rgb[static_cast<size_t>(y) * width_ * 3], sizeof(float) * 3 * width_);
  }
  RADLAB_CHECK_GL("RenderTargets::read_radiance");
  return image;
}

Image8 RenderTargets::read_display() const {
  Image8 image(width_, height_);
  std::vector<std::uint8_t> rgb(image.rgb.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTextureImage(display_texture_, 0, GL_RGB, GL_UNSIGNED_BYTE, static_cast<GLsizei>(rgb.size()),
                    rgb.data());
  const size_t row = static_cast<size_t>(width_) * 3;
  for (int y = 0; y < height_; ++y) {
    std::memcpy(&image.rgb[static_cast<size_t>(height_ - 1 - y) * row], &rgb[y * row], row);
  }
  RADLAB_CHECK_GL("RenderTargets::read_display");
  return image;
}

}  // namespace radlab
