#include "gl/hemicube_form_factors.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <span>

#include <glm/common.hpp>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>

#include "gl/gl_api.h"
#include "gl/shader_program.h"
#include "radiosity/form_factors/hemicube_column_correction.h"

namespace radlab {
namespace {

constexpr double kFixedOne = 2147483648.0;  // 2^31: a whole hemicube in fixed point
// The share of a shooter's hemicube below which it looks from under something (from_patch).
constexpr double kHardlySeen = 0.1;

// Unit vectors completing `n` to an orthonormal basis (Duff et al. 2017).
void basis(const glm::vec3& n, glm::vec3* t, glm::vec3* b) {
  const float sign = std::copysign(1.0f, n.z);
  const float a = -1.0f / (sign + n.z);
  const float c = n.x * n.y * a;
  *t = glm::vec3(1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x);
  *b = glm::vec3(c, sign + n.y * n.y * a, -n.y);
}

class HemicubeFormFactors final : public FormFactors {
 public:
  HemicubeFormFactors(const RadiosityMesh& mesh, const HemicubeParams& params)
      : mesh_(mesh),
        params_(params),
        n_(params.resolution),
        draw_("hemicube.vert", "hemicube.frag"),
        reduce_("hemicube_reduce.comp"),
        rng_(20261213u),
        column_correction_(mesh, params.resolution),
        cell_sums_(mesh.elements.size()) {
    assert(n_ >= 16 && n_ % 2 == 0);
    create_geometry();
    create_targets();
    lo_ = glm::vec3(std::numeric_limits<float>::max());
    hi_ = glm::vec3(std::numeric_limits<float>::lowest());
    for (const glm::vec3& v : mesh.positions) {
      lo_ = glm::min(lo_, v);
      hi_ = glm::max(hi_, v);
    }
    RADLAB_CHECK_GL("HemicubeFormFactors");
  }

  ~HemicubeFormFactors() override {
    glDeleteVertexArrays(2, vertex_arrays_);
    glDeleteBuffers(3, vertex_buffers_);
    glDeleteBuffers(1, &sums_buffer_);
    release(&hemicube_);
    if (cube_.framebuffer != 0) release(&cube_);
  }

  const char* name() const override { return "hemicube"; }
  bool prefers_rows() const override { return true; }

  // The hemicube measures F(patch → element) from one point, the patch's centre: its cells,
  // summed per element, are turned into the column F(element → patch), kept to physics, by
  // HemicubeColumnCorrection (radiosity/form_factors/hemicube_column_correction.h).
  void from_patch(int patch, std::span<float> out) override {
    assert(out.size() == mesh_.elements.size());
    const Patch& p = mesh_.patches[patch];
    glm::vec3 eye = shooting_center(p);
    double seen = 0.0;
    {
      const std::vector<std::uint32_t>& sums = render(eye, p.normal, kElements);
      for (std::size_t i = 0; i < out.size(); ++i) seen += (cell_sums_[i] = sums[i] / kFixedOne);
    }
    // A partly covered patch's uncovered centroid can itself lie under what covers it (the
    // furnished room's table top under a bowl, the floor under the sideboard's edge): from
    // there the hemicube sees next to nothing, and the patch lost all it shot, 1.6 % of the
    // room's light. Then the cube moves to the uncovered element's centre nearest that point
    // (each lies outside, by the covered test), where it sees more.
    if (seen < kHardlySeen) {
      const glm::vec3 moved = nearest_uncovered_centre(p, eye);
      const glm::dvec3 t = t_, b = b_;  // the first cube's frame (jittered, maybe)
      if (moved != eye) {
        const std::vector<std::uint32_t>& sums = render(moved, p.normal, kElements);
        double seen_moved = 0.0;
        for (std::size_t i = 0; i < out.size(); ++i) seen_moved += sums[i] / kFixedOne;
        if (seen_moved > seen) {
          eye = moved;
          for (std::size_t i = 0; i < out.size(); ++i) cell_sums_[i] = sums[i] / kFixedOne;
        } else {
          t_ = t;
          b_ = b;
        }
      }
    }
    column_correction_.correct(
        patch, {.eye = eye, .t = t_, .b = b_, .normal = n_axis_, .cell_sums = cell_sums_}, out);
  }

  void from_point(const glm::vec3& position, std::span<float> out) override {
    assert(out.size() == mesh_.elements.size());
    const std::vector<std::uint32_t>& sums = render_cube(position);
    for (std::size_t i = 0; i < out.size(); ++i) {
      const Element& e = mesh_.elements[i];
      out[i] = (e.covered || e.area <= 0.0f)
                   ? 0.0f
                   : static_cast<float>(sums[i] / kFixedOne * 4.0 * std::numbers::pi / e.area);
    }
  }

  // Where a patch shoots from: the centre of its uncovered part, so that a patch half under a
  // box or a light does not look out from inside it (and lose all it shoots).
  glm::vec3 shooting_center(const Patch& p) const {
    glm::vec3 sum(0.0f);
    float area = 0.0f;
    for (std::uint32_t i = p.first_element; i < p.first_element + p.element_count; ++i) {
      const Element& e = mesh_.elements[i];
      if (e.covered) continue;
      sum += e.area * e.center;
      area += e.area;
    }
    const glm::vec3 centroid = area > 0.0f ? sum / area : p.center;
    if (!p.is_grouped()) return centroid;
    // A grouped patch's centroid lies off its curved surface (inside a teapot), where the
    // hemicube would see the model from within: the nearest of its own element centres.
    return nearest_uncovered_centre(p, centroid);
  }

  // The centre of the patch's uncovered element nearest `point` (`point` if it has none).
  glm::vec3 nearest_uncovered_centre(const Patch& p, const glm::vec3& point) const {
    glm::vec3 best = point;
    float best_distance = std::numeric_limits<float>::max();
    for (std::uint32_t i = p.first_element; i < p.first_element + p.element_count; ++i) {
      const Element& e = mesh_.elements[i];
      if (e.covered || e.area <= 0.0f) continue;
      const float d = glm::length(e.center - point);
      if (d < best_distance) {
        best_distance = d;
        best = e.center;
      }
    }
    return best;
  }

  // The rasteriser's limit for a shot: the five faces drawn and their ids read back.
  void draw_and_read_ids(int patch) {
    const Patch& p = mesh_.patches[patch];
    render(shooting_center(p), p.normal, kElements, /*reduce=*/false);
  }

  // A row: the hemicube at the element's own centre reads F(i → p) directly, occlusion
  // included; none of from_patch's corrections applies. The point-sample error at the
  // shooter's centre does not arise, and a row's values share one hemicube's cells, so they
  // sum to at most 1 by construction: the physical bound holds as it is. A value can still
  // exceed the exact unoccluded F(i → p) by aliasing (a patch seen edge-on in a few cells),
  // but capping that would cut the noise off on one side only: the caps took most from the
  // brightest patches (the light, seen in most rows) and, even handed on to the other
  // patches, darkened the Cornell box's blocks by 2 % under Jacobi.
  void to_patches(int element, std::span<float> out) override {
    assert(out.size() == mesh_.patches.size());
    const Element& e = mesh_.elements[element];
    const std::vector<std::uint32_t>& sums = render(e.center, e.normal, kPatches);
    for (std::size_t p = 0; p < out.size(); ++p) {
      out[p] = (e.covered || static_cast<int>(p) == e.patch)
                   ? 0.0f
                   : static_cast<float>(sums[p] / kFixedOne);
    }
  }

 private:
  enum Receivers { kElements = 0, kPatches = 1 };

  // Every uncovered element's triangles, with element ids and with patch ids.
  void create_geometry() {
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> element_ids, patch_ids;
    auto corner = [&](std::uint32_t vertex, const Element& e, std::uint32_t index) {
      positions.push_back(mesh_.positions[vertex]);
      element_ids.push_back(index + 1);
      patch_ids.push_back(static_cast<std::uint32_t>(e.patch) + 1);
    };
    // Emitters last, so they can be drawn without the depth offset that the others get: where
    // a light lies in a ceiling's plane (the official Cornell data) the light wins, instead of
    // speckling.
    // Translucent elements (two one-sided layers, radiosity/meshing/translucent_mesh.h) after the
    // others in each half, drawn with back faces culled: each side of the surface is seen
    // from its own hemisphere only, where the two coincident layers would otherwise fight.
    int range = 0;
    for (bool emitters : {false, true}) {
      for (bool translucent : {false, true}) {
        range_start_[range++] = static_cast<GLsizei>(positions.size());
        for (std::uint32_t i = 0; i < mesh_.elements.size(); ++i) {
          const Element& e = mesh_.elements[i];
          if (e.covered || e.area <= 0.0f) continue;  // hidden under other geometry anyway
          if ((mesh_.emission(e) != glm::vec3(0.0f)) != emitters) continue;
          if ((mesh_.patches[e.patch].twin >= 0) != translucent) continue;
          for_each_polygon(mesh_, e, [&](std::span<const std::uint32_t> v) {
            for (int c : {0, 1, 2}) corner(v[c], e, i);
            if (v.size() == 4) {
              for (int c : {0, 2, 3}) corner(v[c], e, i);
            }
          });
        }
      }
    }
    vertex_count_ = static_cast<GLsizei>(positions.size());
    range_start_[4] = vertex_count_;
    glCreateBuffers(3, vertex_buffers_);
    glNamedBufferStorage(vertex_buffers_[0], positions.size() * sizeof(glm::vec3), positions.data(),
                         0);
    glNamedBufferStorage(vertex_buffers_[1], element_ids.size() * 4, element_ids.data(), 0);
    glNamedBufferStorage(vertex_buffers_[2], patch_ids.size() * 4, patch_ids.data(), 0);
    glCreateVertexArrays(2, vertex_arrays_);
    for (int r = 0; r < 2; ++r) {
      const GLuint vao = vertex_arrays_[r];
      glVertexArrayVertexBuffer(vao, 0, vertex_buffers_[0], 0, sizeof(glm::vec3));
      glVertexArrayAttribFormat(vao, 0, 3, GL_FLOAT, GL_FALSE, 0);
      glVertexArrayAttribBinding(vao, 0, 0);
      glEnableVertexArrayAttrib(vao, 0);
      glVertexArrayVertexBuffer(vao, 1, vertex_buffers_[1 + r], 0, sizeof(std::uint32_t));
      glVertexArrayAttribIFormat(vao, 1, 1, GL_UNSIGNED_INT, 0);
      glVertexArrayAttribBinding(vao, 1, 1);
      glEnableVertexArrayAttrib(vao, 1);
    }
  }

  // An id atlas with its depth buffer and the fixed-point weight of every cell.
  struct Atlas {
    GLuint framebuffer = 0, ids = 0, depth = 0, weights = 0;
    int height = 0;
  };

  static Atlas create_atlas(int width, const std::vector<double>& weights) {
    Atlas a;
    a.height = static_cast<int>(weights.size() / width);
    glCreateTextures(GL_TEXTURE_2D, 1, &a.ids);
    glTextureStorage2D(a.ids, 1, GL_R32UI, width, a.height);
    glCreateRenderbuffers(1, &a.depth);
    glNamedRenderbufferStorage(a.depth, GL_DEPTH_COMPONENT32F, width, a.height);
    glCreateFramebuffers(1, &a.framebuffer);
    glNamedFramebufferTexture(a.framebuffer, GL_COLOR_ATTACHMENT0, a.ids, 0);
    glNamedFramebufferRenderbuffer(a.framebuffer, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, a.depth);
    assert(glCheckNamedFramebufferStatus(a.framebuffer, GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE);
    std::vector<std::uint32_t> fixed(weights.size());
    for (std::size_t i = 0; i < weights.size(); ++i) {
      fixed[i] = static_cast<std::uint32_t>(std::llround(weights[i] * kFixedOne));
    }
    glCreateBuffers(1, &a.weights);
    glNamedBufferStorage(a.weights, fixed.size() * 4, fixed.data(), 0);
    return a;
  }

  static void release(Atlas* a) {
    glDeleteFramebuffers(1, &a->framebuffer);
    glDeleteTextures(1, &a->ids);
    glDeleteRenderbuffers(1, &a->depth);
    glDeleteBuffers(1, &a->weights);
  }

  void create_targets() {
    hemicube_ = create_atlas(n_, hemicube_delta_form_factors(n_));
    const std::size_t receivers = std::max(mesh_.elements.size(), mesh_.patches.size());
    glCreateBuffers(1, &sums_buffer_);
    glNamedBufferStorage(sums_buffer_, std::max<std::size_t>(receivers, 1) * 4, nullptr,
                         GL_DYNAMIC_STORAGE_BIT | GL_MAP_READ_BIT);
    sums_.resize(receivers);
  }

  struct Face {
    glm::vec3 axis, up;
    glm::mat4 projection;
    GLint y;
    GLsizei height;
  };

  // Renders the five faces from just above `center` and returns the summed delta form factor
  // of every receiver, in fixed point.
  const std::vector<std::uint32_t>& render(const glm::vec3& center, const glm::vec3& normal,
                                           Receivers receivers, bool reduce = true) {
    glm::vec3 t, b;
    basis(normal, &t, &b);
    if (params_.jitter) {
      const float angle = std::uniform_real_distribution<float>(0.0f, 6.2831853f)(rng_);
      const glm::vec3 t2 = std::cos(angle) * t + std::sin(angle) * b;
      b = glm::cross(normal, t2);
      t = t2;
    }
    t_ = glm::dvec3(t);
    b_ = glm::dvec3(b);
    n_axis_ = glm::dvec3(normal);
    // Lifted off the surface so that its own plane is never hit, by far less than any gap
    // between touching surfaces worth resolving.
    const float lift = params_.scene_radius * 1e-4f;
    const float d = 0.5f * lift;  // the near plane
    const float far_plane = params_.scene_radius * 2.5f;
    const glm::mat4 top = glm::frustum(-d, d, -d, d, d, far_plane);
    const glm::mat4 side = glm::frustum(-d, d, 0.0f, d, d, far_plane);
    const int h = n_ / 2;
    const Face faces[5] = {{normal, b, top, 0, n_},
                           {t, normal, side, n_, h},
                           {-t, normal, side, n_ + h, h},
                           {b, normal, side, 2 * n_, h},
                           {-b, normal, side, 2 * n_ + h, h}};
    return draw_and_reduce(hemicube_, center + lift * normal, faces, receivers, reduce);
  }

  // Six full faces around a point light: the solid angle (over 4π) each receiver subtends.
  const std::vector<std::uint32_t>& render_cube(const glm::vec3& eye) {
    if (cube_.framebuffer == 0) cube_ = create_atlas(n_, cube_solid_angles(n_));
    // A light may stand outside the surfaces' bounds: the far plane reaches their far corner.
    float far_plane = 0.0f;
    for (int c = 0; c < 8; ++c) {
      const glm::vec3 corner((c & 1) ? hi_.x : lo_.x, (c & 2) ? hi_.y : lo_.y,
                             (c & 4) ? hi_.z : lo_.z);
      far_plane = std::max(far_plane, glm::length(corner - eye));
    }
    const float d = params_.scene_radius * 5e-5f;
    const glm::mat4 full = glm::frustum(-d, d, -d, d, d, std::max(far_plane * 1.01f, 2.0f * d));
    const glm::vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
    const Face faces[6] = {{x, y, full, 0, n_},       {-x, y, full, n_, n_},
                           {z, y, full, 2 * n_, n_},  {-z, y, full, 3 * n_, n_},
                           {y, -z, full, 4 * n_, n_}, {-y, z, full, 5 * n_, n_}};
    return draw_and_reduce(cube_, eye, faces, kElements);
  }

  template <std::size_t kFaces>
  const std::vector<std::uint32_t>& draw_and_reduce(const Atlas& atlas, const glm::vec3& eye,
                                                    const Face (&faces)[kFaces],
                                                    Receivers receivers, bool reduce = true) {
    glBindFramebuffer(GL_FRAMEBUFFER, atlas.framebuffer);
    const GLuint zero[4] = {0, 0, 0, 0};
    const float far_depth = 1.0f;
    glClearNamedFramebufferuiv(atlas.framebuffer, GL_COLOR, 0, zero);
    glClearNamedFramebufferfv(atlas.framebuffer, GL_DEPTH, 0, &far_depth);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glDisable(GL_BLEND);
    draw_.use();
    glBindVertexArray(vertex_arrays_[receivers]);
    for (const Face& f : faces) {
      glViewport(0, f.y, n_, f.height);
      draw_.set("u_view_projection", f.projection * glm::lookAt(eye, eye + f.axis, f.up));
      glPolygonOffset(1.0f, 2.0f);  // away from the eye: coplanar emitters drawn next win
      for (int r = 0; r < 4; ++r) {
        const bool emitters = r >= 2, translucent = (r % 2) == 1;
        if (range_start_[r + 1] == range_start_[r]) continue;
        if (emitters)
          glDisable(GL_POLYGON_OFFSET_FILL);
        else
          glEnable(GL_POLYGON_OFFSET_FILL);
        if (translucent)
          glEnable(GL_CULL_FACE);
        else
          glDisable(GL_CULL_FACE);
        glDrawArrays(GL_TRIANGLES, range_start_[r], range_start_[r + 1] - range_start_[r]);
      }
      glDisable(GL_POLYGON_OFFSET_FILL);
      glDisable(GL_CULL_FACE);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    RADLAB_CHECK_GL("hemicube faces");

    if (!reduce) {
      // The benchmark's bare loop: the whole id buffer back to the CPU, summed nowhere.
      ids_.resize(static_cast<std::size_t>(n_) * atlas.height);
      glGetTextureImage(atlas.ids, 0, GL_RED_INTEGER, GL_UNSIGNED_INT,
                        static_cast<GLsizei>(ids_.size() * 4), ids_.data());
      return ids_;
    }
    // The reduction: Σ ΔF per id, on the GPU.
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT);
    glClearNamedBufferData(sums_buffer_, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, zero);
    reduce_.use();
    reduce_.set("u_size", glm::ivec2(n_, atlas.height));
    glBindImageTexture(0, atlas.ids, 0, GL_FALSE, 0, GL_READ_ONLY, GL_R32UI);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, atlas.weights);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, sums_buffer_);
    constexpr int kStrip = 16, kGroup = 8;  // as in shaders/hemicube_reduce.comp
    glDispatchCompute((n_ + kStrip * kGroup - 1) / (kStrip * kGroup),
                      (atlas.height + kGroup - 1) / kGroup, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    glGetNamedBufferSubData(sums_buffer_, 0, sums_.size() * 4, sums_.data());
    RADLAB_CHECK_GL("hemicube reduction");
    return sums_;
  }

  const RadiosityMesh& mesh_;
  HemicubeParams params_;
  int n_;
  ShaderProgram draw_;
  ShaderProgram reduce_;
  std::mt19937 rng_;
  GLuint vertex_arrays_[2] = {0, 0};
  GLuint vertex_buffers_[3] = {0, 0, 0};  // positions, element ids, patch ids
  GLsizei vertex_count_ = 0;
  // Where each drawing range starts: opaque, translucent, opaque emitters, translucent
  // emitters; [4] is the end.
  GLsizei range_start_[5] = {0, 0, 0, 0, 0};
  glm::vec3 lo_{0.0f}, hi_{0.0f};  // the receivers' bounds
  Atlas hemicube_;
  Atlas cube_;  // made when a point light first shoots
  GLuint sums_buffer_ = 0;
  std::vector<std::uint32_t> sums_;
  std::vector<std::uint32_t> ids_;
  // Turns from_patch's cell sums into corrected columns; cell_sums_ is its input, per element.
  HemicubeColumnCorrection column_correction_;
  std::vector<double> cell_sums_;
  glm::dvec3 t_{1, 0, 0}, b_{0, 1, 0}, n_axis_{0, 0, 1};  // the last hemicube's frame
};

}  // namespace

std::vector<double> hemicube_delta_form_factors(int n) {
  assert(n >= 2 && n % 2 == 0);
  std::vector<double> w(static_cast<std::size_t>(n) * 3 * n, 0.0);
  const double cell = 2.0 / n;  // face coordinates run over [−1, 1]
  const double area = cell * cell;
  double total = 0.0;
  // Top face: ΔF = ΔA / (π (x² + y² + 1)²).
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      const double u = (x + 0.5) * cell - 1.0, v = (y + 0.5) * cell - 1.0;
      const double d = u * u + v * v + 1.0;
      total += w[static_cast<std::size_t>(y) * n + x] = area / (std::numbers::pi * d * d);
    }
  }
  // Side faces: ΔF = z ΔA / (π (y² + z² + 1)²), z the height above the horizon.
  for (int face = 0; face < 4; ++face) {
    for (int y = 0; y < n / 2; ++y) {
      for (int x = 0; x < n; ++x) {
        const double u = (x + 0.5) * cell - 1.0, z = (y + 0.5) * cell;
        const double d = u * u + z * z + 1.0;
        const std::size_t row = static_cast<std::size_t>(n) + face * (n / 2) + y;
        total += w[row * n + x] = z * area / (std::numbers::pi * d * d);
      }
    }
  }
  for (double& v : w) v /= total;
  return w;
}

std::vector<double> cube_solid_angles(int n) {
  std::vector<double> w(static_cast<std::size_t>(n) * 6 * n, 0.0);
  const double cell = 2.0 / n;
  double total = 0.0;
  for (int face = 0; face < 6; ++face) {
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        // dω = ΔA / (x² + y² + 1)^{3/2} on a face at distance 1.
        const double u = (x + 0.5) * cell - 1.0, v = (y + 0.5) * cell - 1.0;
        const double d = u * u + v * v + 1.0;
        const std::size_t row = static_cast<std::size_t>(face) * n + y;
        total += w[row * n + x] = cell * cell / (d * std::sqrt(d));
      }
    }
  }
  for (double& v : w) v /= total;
  return w;
}

HemicubeSpeed measure_hemicube_speed(const RadiosityMesh& mesh, const HemicubeParams& params,
                                     int shots) {
  HemicubeFormFactors hemicube(mesh, params);
  std::vector<float> column(mesh.elements.size());
  using clock = std::chrono::steady_clock;
  auto rate = [&](auto&& shot) {
    shot(0);  // warm-up: shader compilation and first allocations stay out of the timing
    glFinish();
    const auto start = clock::now();
    for (int k = 0; k < shots; ++k) shot(static_cast<int>((k * 7919u) % mesh.patches.size()));
    glFinish();
    return shots / std::chrono::duration<double>(clock::now() - start).count();
  };
  HemicubeSpeed speed;
  speed.bare_loop_per_second = rate([&](int p) { hemicube.draw_and_read_ids(p); });
  speed.shots_per_second = rate([&](int p) { hemicube.from_patch(p, column); });
  return speed;
}

std::unique_ptr<FormFactors> make_hemicube_form_factors(const RadiosityMesh& mesh,
                                                        const HemicubeParams& params) {
  return std::make_unique<HemicubeFormFactors>(mesh, params);
}

}  // namespace radlab
