#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>

#include "core/display_transform.h"
#include "core/image.h"
#include "scene/camera.h"
#include "scene/display_mesh.h"
#include "scene/emitter_footprint.h"
#include "scene/pixel_shares.h"
#include "scene/scene.h"

namespace radlab {

class PixelLights;
class RenderTargets;
class ShaderProgram;

enum class EdgeOverlay { none, patches, elements };

struct ShadingSettings {
  bool headlight = false;  // shade colours by |n·v| (albedo view); off for radiosity
  EdgeOverlay edges = EdgeOverlay::none;  // the mesh's edges, drawn over it as lines
};

// Pixels to draw again at more samples after a frame (Renderer::refine).
struct Refinement {
  std::vector<PixelRect> rects;
  int supersample = 0;  // samples a pixel along each axis; 0: no refinement
};

// Draws a DisplayMesh, Gouraud-shaded, through the radiance and display targets. The same code
// serves the window and headless renders; it needs a current GlContext.
class Renderer {
 public:
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws one triangle through every pass at one pixel, so that llvmpipe's compilation of the
  // shaders for each pass's state (done at their first draw: 20 ms on these 2 cores, ten
  // passes' worth at 128²) is over before any frame; leaves an empty mesh. For a renderer made
  // ahead of its use, on another thread (HeadlessRendererPreload).
  void warm_up();

  void set_mesh(const DisplayMesh& mesh);
  // Replaces only the per-vertex colours (same vertex count): how a converging solution
  // reaches the screen without re-uploading geometry.
  void set_colors(const std::vector<glm::vec3>& colors);
  // Replaces only the per-pixel direct light's data (DisplayMesh::light_weight, light_direct,
  // lights; same vertex count), as set_colors the colours; empty lights: none.
  void set_light_correction(const std::vector<glm::vec3>& weight,
                            const std::vector<glm::vec3>& direct,
                            const std::vector<DisplayMesh::Light>& lights);

  // The area lights' visible share per pixel for the frames that follow at its size (null:
  // none, the vertices' shares), where the mesh has DisplayMesh::light_albedo.
  void set_pixel_shares(const PixelShares* shares);

  // One frame into the targets, sized width × height. `bounds` sets the depth range.
  // `supersample` N > 1: N × N samples a pixel, box-filtered down on the GPU (the pixel
  // filter of path-traced references), with only the small image left to read back. For N a
  // multiple of 4 the samples lie on shifted grids with 4N distinct rows and columns (see
  // renderer.cpp), else on an N × N grid.
  // `deadline` (a time, or none): the shifted grids' 16 passes become the most of 1, 2, 4, 8
  // and 16 that the passes' times say fit before it (each such prefix of the passes is itself
  // a rooks pattern); the render still draws one pass at least.
  void render(const Camera& camera, const Bounds& bounds, int width, int height,
              const ShadingSettings& shading, const DisplaySettings& display, int supersample = 1,
              std::optional<std::chrono::steady_clock::time_point> deadline = std::nullopt);
  // Draws each rectangle of the last render()'s pixels again at supersample × supersample
  // samples (as render() lays them out) and puts them in place of what it drew, then the display
  // pass again: the pixels where many more samples pay than the frame as a whole could afford,
  // such as the emitters' edges (see emitter_pixel_rects). Each such draw is the whole scene
  // through a projection narrowed to the rectangle: a rectangle redrawn at render()'s own
  // samples gives its pixels back as they were. Rectangles outside the image, or too large for
  // a GL texture at these samples, are left as drawn.
  void refine(const Camera& camera, const Bounds& bounds, const std::vector<PixelRect>& rects,
              int supersample, const ShadingSettings& shading, const DisplaySettings& display);
  // Samples a pixel the last render() took (supersample² unless a deadline cut its passes).
  int samples_drawn() const { return samples_drawn_; }

  // An image made elsewhere (the ray tracer's radiance) through the same display pass, into
  // the targets, sized as the image.
  void show_image(const Image& radiance, const DisplaySettings& display);

  // Copies the display target into the default framebuffer (the window), scaled to fit the
  // rectangle from (x, 0) of width × height; the rest of the window is cleared.
  void present(int window_width, int window_height) const {
    present(0, window_width, window_height);
  }
  void present(int x, int width, int height) const;

  Image read_radiance() const;
  Image8 read_display() const;

 private:
  void display_pass(const DisplaySettings& display);
  // Draws one pixel of each pass, so that the shaders' compilation is done before the passes
  // are timed.
  void compile_passes(const glm::mat4& view_projection, const Camera& camera,
                      const ShadingSettings& shading, int grid, const DisplaySettings& display);
  // most_triangles: the mesh's first triangles only, drawn plainly (compile_passes).
  // light_correction: scene.frag's correction pass of the per-pixel direct light instead of
  // the colours (and no edges).
  void scene_pass(const glm::mat4& view_projection, const Camera& camera,
                  const ShadingSettings& shading, const RenderTargets& into,
                  std::size_t most_triangles = static_cast<std::size_t>(-1),
                  bool light_correction = false);
  // The per-pixel direct light (DisplayMesh::light_weight), where the mesh has it: its
  // correction drawn once a pixel, at the pixel centres of the shown frame, and added to it.
  void draw_light_correction(const glm::mat4& view_projection, const Camera& camera,
                             const ShadingSettings& shading);
  // Adds the last drawn correction to the shown frame's radiance, within `rect` if given
  // (refine()'s rectangles, drawn again without it).
  void add_light_correction(const PixelRect* rect);
  void box_filter_pass(int grid, int pass, const RenderTargets& samples,
                       const RenderTargets& filtered);
  void draw_triangles(const ShaderProgram& program, std::size_t first, std::size_t count);
  void upload_textures(const DisplayMesh& mesh);
  void release_textures();

  std::unique_ptr<RenderTargets> targets_;
  std::unique_ptr<ShaderProgram> scene_program_;
  std::unique_ptr<ShaderProgram> light_program_;  // scene.* with LIGHT_CORRECTION
  std::unique_ptr<ShaderProgram> display_program_;
  std::unique_ptr<RenderTargets> filtered_targets_;  // a supersampled frame, box-filtered
  RenderTargets* shown_ = nullptr;  // which of the two holds the frame: read, present
  std::unique_ptr<RenderTargets> window_samples_;   // refine()'s rectangle, supersampled
  std::unique_ptr<RenderTargets> window_filtered_;  // and box-filtered
  std::unique_ptr<ShaderProgram> box_filter_program_;
  unsigned vertex_array_ = 0;
  unsigned empty_vertex_array_ = 0;          // the full-screen pass draws without attributes
  unsigned buffers_[5] = {0, 0, 0, 0, 0};    // positions, normals, colours, emission, indices
  unsigned edge_vertex_arrays_[2] = {0, 0};  // element edges, patch edges
  unsigned edge_buffers_[2] = {0, 0};
  std::size_t edge_index_counts_[2] = {0, 0};
  std::size_t vertex_count_ = 0;
  std::size_t index_count_ = 0;
  std::size_t recessed_index_count_ = 0;
  std::size_t one_sided_index_count_ = 0;  // the last ones: DisplayMesh::one_sided_triangles
  // Textured surfaces: texture coordinates (two sets), ρ̄ and E per vertex; the GL textures
  // (one per scene texture, linear half floats with mipmaps) and the ranges drawn with them.
  unsigned texture_buffers_[4] = {0, 0, 0, 0};
  std::vector<unsigned> textures_;
  std::vector<DisplayMesh::Material> materials_;
  std::vector<DisplayMesh::TexturedRange> textured_ranges_;
  std::unique_ptr<PixelLights> pixel_lights_;          // DisplayMesh::lights and light_weight
  std::unique_ptr<RenderTargets> correction_targets_;  // the shown frame's size
  int samples_drawn_ = 1;
};

// The window's default framebuffer as it is now (panels included), before the buffers swap.
Image8 read_window_pixels(int width, int height);

}  // namespace radlab
