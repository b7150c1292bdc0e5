#include "gl/renderer.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "gl/gl_api.h"
#include "gl/pixel_lights.h"
#include "gl/render_targets.h"
#include "gl/shader_program.h"
#include "scene/supersample_pattern.h"

namespace radlab {
namespace {

enum Buffer { kPositions, kNormals, kColors, kEmission, kIndices };

template <typename T>
void upload(GLuint buffer, const std::vector<T>& data) {
  // Immutable storage would forbid resizing; a scene change re-creates the mesh anyway.
  glNamedBufferData(buffer, static_cast<GLsizeiptr>(data.size() * sizeof(T)),
                    data.empty() ? nullptr : data.data(), GL_STATIC_DRAW);
}

}  // namespace

Renderer::Renderer()
    : targets_(std::make_unique<RenderTargets>()),
      scene_program_(std::make_unique<ShaderProgram>("scene.vert", "scene.frag")),
      light_program_(std::make_unique<ShaderProgram>("scene.vert", "scene.frag",
                                                     "#define LIGHT_CORRECTION\n")),
      display_program_(std::make_unique<ShaderProgram>("fullscreen.vert", "display.frag")),
      filtered_targets_(std::make_unique<RenderTargets>()),
      shown_(targets_.get()),
      window_samples_(std::make_unique<RenderTargets>()),
      window_filtered_(std::make_unique<RenderTargets>()),
      box_filter_program_(std::make_unique<ShaderProgram>("fullscreen.vert", "box_filter.frag")) {
  glCreateBuffers(5, buffers_);
  glCreateVertexArrays(1, &vertex_array_);
  glCreateVertexArrays(1, &empty_vertex_array_);
  for (GLuint attribute = 0; attribute < 4; ++attribute) {
    glVertexArrayVertexBuffer(vertex_array_, attribute, buffers_[attribute], 0, sizeof(float) * 3);
    glVertexArrayAttribFormat(vertex_array_, attribute, 3, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(vertex_array_, attribute, attribute);
    glEnableVertexArrayAttrib(vertex_array_, attribute);
  }
  glVertexArrayElementBuffer(vertex_array_, buffers_[kIndices]);
  // Textured surfaces' attributes: texture coordinates 0 and 1, ρ̄ and E per vertex; enabled
  // only while the mesh has them.
  glCreateBuffers(4, texture_buffers_);
  for (GLuint k = 0; k < 4; ++k) {
    const GLuint attribute = 4 + k;
    const GLint size = k < 2 ? 2 : 3;
    glVertexArrayVertexBuffer(vertex_array_, attribute, texture_buffers_[k], 0,
                              static_cast<GLsizei>(sizeof(float) * size));
    glVertexArrayAttribFormat(vertex_array_, attribute, size, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(vertex_array_, attribute, attribute);
  }
  pixel_lights_ = std::make_unique<PixelLights>(vertex_array_);
  correction_targets_ = std::make_unique<RenderTargets>();
  // The edge overlays share the positions and differ in their index buffers.
  glCreateBuffers(2, edge_buffers_);
  glCreateVertexArrays(2, edge_vertex_arrays_);
  for (int k = 0; k < 2; ++k) {
    glVertexArrayVertexBuffer(edge_vertex_arrays_[k], 0, buffers_[kPositions], 0,
                              sizeof(float) * 3);
    glVertexArrayAttribFormat(edge_vertex_arrays_[k], 0, 3, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(edge_vertex_arrays_[k], 0, 0);
    glEnableVertexArrayAttrib(edge_vertex_arrays_[k], 0);
    glVertexArrayElementBuffer(edge_vertex_arrays_[k], edge_buffers_[k]);
  }
  RADLAB_CHECK_GL("Renderer::Renderer");
}

Renderer::~Renderer() {
  pixel_lights_.reset();
  glDeleteVertexArrays(1, &vertex_array_);
  glDeleteVertexArrays(1, &empty_vertex_array_);
  glDeleteBuffers(5, buffers_);
  glDeleteVertexArrays(2, edge_vertex_arrays_);
  glDeleteBuffers(2, edge_buffers_);
  glDeleteBuffers(4, texture_buffers_);
  release_textures();
}

void Renderer::set_mesh(const DisplayMesh& mesh) {
  assert(mesh.normals.size() == mesh.positions.size());
  assert(mesh.colors.size() == mesh.positions.size());
  assert(mesh.emission.size() == mesh.positions.size());
  upload(buffers_[kPositions], mesh.positions);
  upload(buffers_[kNormals], mesh.normals);
  upload(buffers_[kColors], mesh.colors);
  upload(buffers_[kEmission], mesh.emission);
  upload(buffers_[kIndices], mesh.triangles);
  upload(edge_buffers_[0], mesh.element_edges);
  upload(edge_buffers_[1], mesh.patch_edges);
  edge_index_counts_[0] = mesh.element_edges.size() * 2;
  edge_index_counts_[1] = mesh.patch_edges.size() * 2;
  vertex_count_ = mesh.positions.size();
  index_count_ = mesh.triangles.size() * 3;
  recessed_index_count_ = mesh.recessed_triangles * 3;
  one_sided_index_count_ = mesh.one_sided_triangles * 3;
  upload_textures(mesh);
  pixel_lights_->set_mesh(mesh);
  RADLAB_CHECK_GL("Renderer::set_mesh");
}

void Renderer::warm_up() {
  // One triangle over the whole clip square, so that the one pixel each pass draws is covered.
  DisplayMesh one;
  one.positions = {{-1.0f, -1.0f, 0.0f}, {3.0f, -1.0f, 0.0f}, {-1.0f, 3.0f, 0.0f}};
  one.normals.assign(3, glm::vec3(0.0f, 0.0f, 1.0f));
  one.colors.assign(3, glm::vec3(0.5f));
  one.emission.assign(3, glm::vec3(0.0f));
  one.triangles = {{0, 1, 2}};
  // And a light, so that the per-pixel direct light's path is drawn too.
  one.light_weight.assign(3, glm::vec3(0.1f));
  one.light_direct.assign(3, glm::vec3(0.05f));
  one.lights.push_back({{{0.0f, 0.0f, 1.0f}, {1.0f, 0.0f, 1.0f}, {0.0f, 1.0f, 1.0f}},
                        {0.0f, 0.0f, -1.0f},
                        glm::vec3(1.0f)});
  set_mesh(one);
  // A 2 × 2 grid's targets: the frame's and the filtered ones are those render() draws into.
  targets_->resize(2, 2);
  filtered_targets_->resize(1, 1);
  shown_ = filtered_targets_.get();
  compile_passes(glm::mat4(1.0f), Camera{}, ShadingSettings{}, 2, DisplaySettings{});
  set_mesh(DisplayMesh{});
}

void Renderer::set_light_correction(const std::vector<glm::vec3>& weight,
                                    const std::vector<glm::vec3>& direct,
                                    const std::vector<DisplayMesh::Light>& lights) {
  pixel_lights_->set(weight, direct, lights, vertex_count_);
  RADLAB_CHECK_GL("Renderer::set_light_correction");
}

void Renderer::set_pixel_shares(const PixelShares* shares) { pixel_lights_->set_shares(shares); }

void Renderer::set_colors(const std::vector<glm::vec3>& colors) {
  assert(colors.size() == vertex_count_);
  glNamedBufferSubData(buffers_[kColors], 0,
                       static_cast<GLsizeiptr>(colors.size() * sizeof(glm::vec3)), colors.data());
  RADLAB_CHECK_GL("Renderer::set_colors");
}

namespace {

// Pass k's shift onto its cell of the rooks pattern, for a target of width × height samples:
// (dx, dy) grid cells is 2·dx / width in normalised device coordinates.
glm::mat4 pass_nudge(int pass, int passes, int width, int height) {
  const glm::vec2 shift = rook_offset(pass, passes);
  glm::mat4 nudge(1.0f);
  nudge[3][0] = 2.0f * shift.x / static_cast<float>(width);
  nudge[3][1] = 2.0f * shift.y / static_cast<float>(height);
  return nudge;
}

}  // namespace

void Renderer::render(const Camera& camera, const Bounds& bounds, int output_width,
                      int output_height, const ShadingSettings& shading,
                      const DisplaySettings& display, int supersample,
                      std::optional<std::chrono::steady_clock::time_point> deadline) {
  assert(supersample >= 1);
  using Clock = std::chrono::steady_clock;
  SamplePlan plan = sample_plan(supersample);
  const int width = output_width * plan.grid, height = output_height * plan.grid;
  targets_->resize(width, height);
  shown_ = targets_.get();
  if (supersample > 1) filtered_targets_->resize(output_width, output_height);
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  const glm::mat4 view_projection = projection_matrix(camera, aspect, bounds) * view_matrix(camera);
  // Under a deadline, at 1, 2, 4 and 8 passes done: go on to twice as many only where the
  // passes so far say they fit. First the passes' shaders are compiled, by drawing each pass
  // into one pixel: llvmpipe compiles a shader's code for the state it is drawn with at its
  // first draw, often several passes' worth of time (the Cornell box at 128²: 20 ms, where a
  // pass takes 2), which would otherwise count as the first pass's cost and cut the render to
  // one pass (1 of 16 samples at S = 0.17 and 0.3: 9-10 % where the whole render gives 5 %).
  const bool timed = deadline && plan.passes > 1;
  if (timed) compile_passes(view_projection, camera, shading, plan.grid, display);
  auto seconds = [](Clock::duration d) { return std::chrono::duration<double>(d).count(); };
  const Clock::time_point start = Clock::now();
  int drawn = 0;
  for (int pass = 0; pass < plan.passes; ++pass) {
    if (timed && pass > 0 && (pass & (pass - 1)) == 0) {
      glFinish();
      const Clock::time_point now = Clock::now();
      const double each = seconds(now - start) / pass;
      if (static_cast<double>(pass) * each > seconds(*deadline - now)) break;
    }
    scene_pass(pass_nudge(pass, plan.passes, width, height) * view_projection, camera, shading,
               *targets_);
    if (supersample > 1) box_filter_pass(plan.grid, pass, *targets_, *filtered_targets_);
    ++drawn;
  }
  plan.passes = drawn;
  samples_drawn_ = plan.grid * plan.grid * plan.passes;
  if (supersample > 1) shown_ = filtered_targets_.get();
  draw_light_correction(view_projection, camera, shading);
  add_light_correction(nullptr);
  display_pass(display);
}

void Renderer::draw_light_correction(const glm::mat4& view_projection, const Camera& camera,
                                     const ShadingSettings& shading) {
  if (pixel_lights_->count() == 0 || shading.headlight) return;
  // Pass 1d: the correction at the pixel centres of the shown frame (its view_projection is
  // the samples' own, which have the same aspect), with its own depth buffer.
  correction_targets_->resize(shown_->width(), shown_->height());
  scene_pass(view_projection, camera, shading, *correction_targets_, static_cast<std::size_t>(-1),
             true);
}

void Renderer::add_light_correction(const PixelRect* rect) {
  if (pixel_lights_->count() == 0 || correction_targets_->width() != shown_->width() ||
      correction_targets_->height() != shown_->height())
    return;
  // Pass 1e: added into the shown radiance (the box filter at one sample a pixel, blended).
  glViewport(0, 0, shown_->width(), shown_->height());
  glBindFramebuffer(GL_FRAMEBUFFER, shown_->radiance_framebuffer());
  glDisable(GL_DEPTH_TEST);
  if (rect) {
    // Image rows run top-down, GL's bottom-up (compile_passes' own scissor is left alone).
    glEnable(GL_SCISSOR_TEST);
    glScissor(rect->x, shown_->height() - rect->y - rect->height, rect->width, rect->height);
  }
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  box_filter_program_->use();
  box_filter_program_->set("u_factor", 1);
  box_filter_program_->set("u_scale", 1.0f);
  glBindTextureUnit(0, correction_targets_->radiance_texture());
  glBindVertexArray(empty_vertex_array_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDisable(GL_BLEND);
  if (rect) glDisable(GL_SCISSOR_TEST);
  RADLAB_CHECK_GL("light correction");
}

void Renderer::compile_passes(const glm::mat4& view_projection, const Camera& camera,
                              const ShadingSettings& shading, int grid,
                              const DisplaySettings& display) {
  // One pixel of each pass (the scissor bounds clears and draws alike); render() draws them
  // all again in full, pass 0 without blending, so nothing of this stays.
  // The scene's first triangle is enough to compile its pass: a model's million would cost a
  // pass's vertex work.
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 1, 1);
  scene_pass(view_projection, camera, shading, *targets_, 1);
  box_filter_pass(grid, 0, *targets_, *filtered_targets_);
  box_filter_pass(grid, 1, *targets_, *filtered_targets_);  // the blended passes' state
  if (pixel_lights_->count() > 0 && !shading.headlight) {
    // The light correction's pass and its addition, at the same pixel.
    correction_targets_->resize(shown_->width(), shown_->height());
    scene_pass(view_projection, camera, shading, *correction_targets_, 1, true);
    add_light_correction(nullptr);
  }
  display_pass(display);
  glDisable(GL_SCISSOR_TEST);
  glFinish();
}

void Renderer::scene_pass(const glm::mat4& view_projection, const Camera& camera,
                          const ShadingSettings& shading, const RenderTargets& into,
                          std::size_t most_triangles, bool light_correction) {
  glViewport(0, 0, into.width(), into.height());

  // Pass 1: the scene's radiance. Both faces are drawn: radlab's scenes are often open boxes
  // seen from outside, and a back face still shows its own colour.
  glBindFramebuffer(GL_FRAMEBUFFER, into.radiance_framebuffer());
  const float black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  const float far_depth = 1.0f;
  glClearNamedFramebufferfv(into.radiance_framebuffer(), GL_COLOR, 0, black);
  glClearNamedFramebufferfv(into.radiance_framebuffer(), GL_DEPTH, 0, &far_depth);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  const ShaderProgram& program = light_correction ? *light_program_ : *scene_program_;
  program.use();
  program.set("u_view_projection", view_projection);
  program.set("u_eye", camera.eye);
  program.set("u_headlight", shading.headlight ? 1 : 0);
  program.set("u_flat", 0);
  program.set("u_textured", 0);
  if (light_correction) pixel_lights_->bind(program, into.width(), into.height());
  glBindVertexArray(vertex_array_);
  // A limit draws the first triangles of the mesh plainly, neither recessed nor one-sided.
  const bool limited = most_triangles < index_count_ / 3;
  const std::size_t triangles = limited ? most_triangles : index_count_ / 3;
  const std::size_t recessed = limited ? 0 : recessed_index_count_ / 3;
  if (recessed > 0) {
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 2.0f);
    draw_triangles(program, 0, recessed);
    glDisable(GL_POLYGON_OFFSET_FILL);
  }
  const std::size_t one_sided = limited ? 0 : one_sided_index_count_ / 3;
  draw_triangles(program, recessed, triangles - recessed - one_sided);
  if (one_sided > 0) {
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    draw_triangles(program, triangles - one_sided, one_sided);
    glDisable(GL_CULL_FACE);
  }
  RADLAB_CHECK_GL("scene pass");

  // Pass 1b: the edges, if asked for, in a colour that reads on dark and light walls alike.
  if (shading.edges != EdgeOverlay::none && !light_correction) {
    const int k = shading.edges == EdgeOverlay::elements ? 0 : 1;
    scene_program_->set("u_flat", 1);
    scene_program_->set("u_flat_color", glm::vec3(0.05f, 0.3f, 1.0f));
    scene_program_->set("u_depth_pull", 2e-4f);
    glDepthFunc(GL_LEQUAL);
    glBindVertexArray(edge_vertex_arrays_[k]);
    glDrawElements(GL_LINES, static_cast<GLsizei>(edge_index_counts_[k]), GL_UNSIGNED_INT, nullptr);
    glDepthFunc(GL_LESS);
    RADLAB_CHECK_GL("edge pass");
  }
}

void Renderer::box_filter_pass(int grid, int pass, const RenderTargets& samples,
                               const RenderTargets& filtered) {
  // Pass 1c: each pass's grid × grid samples to a pixel, into the small target's radiance as
  // a running mean (float blending: the mean so far times k / (k + 1), plus this pass's
  // times 1 / (k + 1)), so that the passes may stop after any one of them.
  glViewport(0, 0, filtered.width(), filtered.height());
  glBindFramebuffer(GL_FRAMEBUFFER, filtered.radiance_framebuffer());
  glDisable(GL_DEPTH_TEST);
  if (pass > 0) {
    const float kept = static_cast<float>(pass) / static_cast<float>(pass + 1);
    glEnable(GL_BLEND);
    glBlendColor(kept, kept, kept, kept);
    glBlendFunc(GL_ONE, GL_CONSTANT_COLOR);
  }
  box_filter_program_->use();
  box_filter_program_->set("u_factor", grid);
  box_filter_program_->set("u_scale", 1.0f / static_cast<float>(grid * grid * (pass + 1)));
  glBindTextureUnit(0, samples.radiance_texture());
  glBindVertexArray(empty_vertex_array_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDisable(GL_BLEND);
  RADLAB_CHECK_GL("box filter pass");
}

void Renderer::refine(const Camera& camera, const Bounds& bounds,
                      const std::vector<PixelRect>& rects, int supersample,
                      const ShadingSettings& shading, const DisplaySettings& display) {
  assert(supersample >= 1);
  const int width = shown_->width(), height = shown_->height();
  const SamplePlan plan = sample_plan(supersample);
  const glm::mat4 view_projection =
      projection_matrix(camera, static_cast<float>(width) / static_cast<float>(height), bounds) *
      view_matrix(camera);
  GLint largest = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &largest);
  bool drawn = false;
  for (const PixelRect& r : rects) {
    if (r.width <= 0 || r.height <= 0 || r.x < 0 || r.y < 0 || r.x + r.width > width ||
        r.y + r.height > height)
      continue;
    if (std::max(r.width, r.height) * plan.grid > largest) continue;  // the frame's samples stay
    window_samples_->resize(r.width * plan.grid, r.height * plan.grid);
    window_filtered_->resize(r.width, r.height);
    // The window's pixels stretched over the whole clip square: scale by W / w about the
    // window's centre in normalised device coordinates (rows top-down there, up in NDC). The
    // scale multiplies clip x and y, the shift their w, so the map holds after the divide.
    const float sx = static_cast<float>(width) / static_cast<float>(r.width);
    const float sy = static_cast<float>(height) / static_cast<float>(r.height);
    const float cx = -1.0f + 2.0f * (static_cast<float>(r.x) + 0.5f * r.width) / width;
    const float cy = 1.0f - 2.0f * (static_cast<float>(r.y) + 0.5f * r.height) / height;
    glm::mat4 window(1.0f);
    window[0][0] = sx, window[1][1] = sy;
    window[3][0] = -sx * cx, window[3][1] = -sy * cy;
    for (int pass = 0; pass < plan.passes; ++pass) {
      const glm::mat4 nudge =
          pass_nudge(pass, plan.passes, window_samples_->width(), window_samples_->height());
      scene_pass(nudge * window * view_projection, camera, shading, *window_samples_);
      box_filter_pass(plan.grid, pass, *window_samples_, *window_filtered_);
    }
    // Into the frame's radiance, whose rows run bottom-up.
    glCopyImageSubData(window_filtered_->radiance_texture(), GL_TEXTURE_2D, 0, 0, 0, 0,
                       shown_->radiance_texture(), GL_TEXTURE_2D, 0, r.x, height - r.y - r.height,
                       0, r.width, r.height, 1);
    add_light_correction(&r);  // render()'s, for these pixels too
    drawn = true;
  }
  RADLAB_CHECK_GL("Renderer::refine");
  if (drawn) display_pass(display);
}

void Renderer::show_image(const Image& radiance, const DisplaySettings& display) {
  targets_->resize(radiance.width, radiance.height);
  shown_ = targets_.get();
  // Images run top-down, GL textures bottom-up.
  std::vector<glm::vec3> rows(radiance.pixels.size());
  const std::size_t w = static_cast<std::size_t>(radiance.width);
  for (int y = 0; y < radiance.height; ++y) {
    std::copy_n(&radiance.pixels[static_cast<std::size_t>(radiance.height - 1 - y) * w], w,
                &rows[static_cast<std::size_t>(y) * w]);
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTextureSubImage2D(targets_->radiance_texture(), 0, 0, 0, radiance.width, radiance.height,
                      GL_RGB, GL_FLOAT, rows.data());
  RADLAB_CHECK_GL("Renderer::show_image");
  display_pass(display);
}

void Renderer::display_pass(const DisplaySettings& display) {
  // Pass 2: exposure, tone map and sRGB into the display target.
  glViewport(0, 0, shown_->width(), shown_->height());
  glBindFramebuffer(GL_FRAMEBUFFER, shown_->display_framebuffer());
  glDisable(GL_DEPTH_TEST);
  display_program_->use();
  display_program_->set("u_exposure_scale", std::exp2(display.exposure_ev));
  display_program_->set("u_tone_map", display.tone_map == ToneMap::reinhard ? 1 : 0);
  glBindTextureUnit(0, shown_->radiance_texture());
  glBindVertexArray(empty_vertex_array_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  RADLAB_CHECK_GL("display pass");
}

void Renderer::present(int x, int width, int height) const {
  const bool scaled = width != shown_->width() || height != shown_->height();
  if (x > 0) {
    // The strip beside the picture (where the panels are docked) starts dark each frame.
    const float dark[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    glClearNamedFramebufferfv(0, GL_COLOR, 0, dark);
  }
  glBlitNamedFramebuffer(shown_->display_framebuffer(), 0, 0, 0, shown_->width(), shown_->height(),
                         x, 0, x + width, height, GL_COLOR_BUFFER_BIT,
                         scaled ? GL_LINEAR : GL_NEAREST);
  RADLAB_CHECK_GL("present");
}

Image8 read_window_pixels(int width, int height) {
  Image8 image(width, height);
  std::vector<std::uint8_t> rows(image.rgb.size());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rows.data());
  // GL's rows run bottom-up, images' top-down.
  const std::size_t stride = static_cast<std::size_t>(width) * 3;
  for (int y = 0; y < height; ++y) {
    std::copy_n(&rows[static_cast<std::size_t>(height - 1 - y) * stride], stride, image.at(0, y));
  }
  RADLAB_CHECK_GL("read_window_pixels");
  return image;
}

Image Renderer::read_radiance() const { return shown_->read_radiance(); }
Image8 Renderer::read_display() const { return shown_->read_display(); }

}  // namespace radlab
