#include "gl/hemicube_form_factors.h"

#include <algorithm>
#include <array>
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
#include "radiosity/polygon_form_factor.h"

namespace radlab {
namespace {

constexpr double kFixedOne = 2147483648.0;  // 2^31: a whole hemicube in fixed point

// Where a receiver counts as near a shooting patch: its centre closer to the patch's centre
// than this many times the patch's bounding radius. There the hemicube's point sample at the
// patch centre stands for the whole patch badly (see from_patch).
constexpr double kNearField = 3.0;

// A receiving element that the hemicube missed is taken for one it could not resolve, rather
// than one in shadow, when it would have covered fewer than this many cells.
constexpr double kUnresolvedCells = 2.0;

// How far above the exact values (at element centres) a receiving surface's total may go to
// keep the power that the hemicube's cells carried to it: the centre values fall a few per
// cent short next to a shared edge, where F(x → p) climbs steeply. Beyond it the cells
// carried more than the patch can give (a point sample next to the shooter), and the
// surplus is dropped.
constexpr double kExactSlack = 0.25;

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
        rng_(20261213u) {
    assert(n_ >= 16 && n_ % 2 == 0);
    create_geometry();
    create_targets();
    lo_ = glm::vec3(std::numeric_limits<float>::max());
    hi_ = glm::vec3(std::numeric_limits<float>::lowest());
    for (const glm::vec3& v : mesh.positions) {
      lo_ = glm::min(lo_, v);
      hi_ = glm::max(hi_, v);
    }
    create_shooters();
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

  // The hemicube measures F(patch → element) from one point, the patch's centre; the solvers
  // want F(element → patch), which reciprocity gives: F(i → p) = F(p → i) · A_p / A_i. Two
  // cases break that point sample, and both break the physics (Σ_p F(i → p) ≤ 1, so that no
  // element's irradiance exceeds the brightest radiosity in the scene):
  // - near the shooter (within kNearField radii), F(p → i) from the centre is nothing like its
  //   mean over the patch, so an element close under the patch gets many times what the patch
  //   can give (F(i → p) ≈ A_p / (π d²) ≫ 1). There the exact unoccluded F(i → p) (Lambert's
  //   formula at the element's centre) replaces it wherever the hemicube saw the element;
  // - elsewhere, an element smaller than what a cell covers gets a whole cell's ΔF over its
  //   own area, many times its share, or nothing: the value is capped at the exact unoccluded
  //   one.
  // Alone, both would change how much power each surface receives, which the hemicube gets
  // right where it is not blowing up (all of it, in a closed room): capping cuts the aliasing
  // noise off on one side only, and in the near field the elements that the centre saw too
  // much of had stood in for those it could not see (a block's side faces, from a floor patch
  // beside it): the Cornell box came out 5–8 % too dark, the closed furnace lost 0.6 % of its
  // light.
  // So each receiving surface keeps the power its cells carried (balance_surface): a surplus
  // of the corrected values is scaled away; a shortfall is handed on to its elements below
  // their exact value, first up to it (seen ones that were not capped, near ones that the
  // centre did not see, far ones too small for it to have resolved, kUnresolvedCells), then,
  // where that is not enough, up to (1 + kExactSlack) times it. What is left after that is
  // what physics forbids, and is dropped. Only elements that the hemicube saw, and a few
  // unseen ones of surfaces short of power, cost a formula. Grouped patches far away are
  // capped by their bounding sphere's form factor (which only blow-ups exceed) and take no
  // power handed on.
  void from_patch(int patch, std::span<float> out) override {
    assert(out.size() == mesh_.elements.size());
    const Patch& p = mesh_.patches[patch];
    const Shooter& s = shooters_[patch];
    const glm::vec3 eye = shooting_center(p);
    const std::vector<std::uint32_t>& sums = render(eye, p.normal, kElements);
    std::fill(carried_.begin(), carried_.end(), 0.0);
    std::fill(corrected_.begin(), corrected_.end(), 0.0);
    for (std::size_t i = 0; i < out.size(); ++i) {
      const Element& e = mesh_.elements[i];
      out[i] = 0.0f;
      exact_[i] = 0.0f;
      if (e.covered || e.patch == patch || e.area <= 0.0f || sums[i] == 0) continue;
      const double seen = sums[i] / kFixedOne * p.area / e.area;
      const bool near = is_near(e, s);
      double value;
      if (s.corner_count == 0 && !near) {
        value = std::min(seen, sphere_bound(e, s));  // no exact value: takes nothing handed on
      } else {
        const double exact = unoccluded(e, patch, near);
        value = near ? exact : std::min(seen, exact);
        exact_[i] = static_cast<float>(exact);
      }
      out[i] = static_cast<float>(value);
      carried_[e.surface] += seen * e.area;
      corrected_[e.surface] += value * e.area;
    }
    for (std::size_t surface = 0; surface < carried_.size(); ++surface) {
      if (carried_[surface] > 0.0) balance_surface(surface, patch, eye, sums, out);
    }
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
    return area > 0.0f ? sum / area : p.center;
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

  // What the near field, the caps and the hand-on need of a patch, computed once.
  struct Shooter {
    glm::dvec3 center{0.0};
    double near2 = 0.0;    // (kNearField · bounding radius)²: nearer receivers are "near"
    double radius = 0.0;   // of a sphere about `center` holding the whole patch
    int corner_count = 0;  // 0: grouped (the shooter is the union of its elements' polygons)
    std::array<glm::dvec3, 4> corners{};
    glm::dvec3 normal{0.0};
    // Part of the patch lies under other geometry: A_p over its uncovered area, else 1.
    double uncovered_scale = 1.0;
    bool partly_covered = false;
  };

  // The patches' polygons in double and their bounding radii: the mesh's own `radius` where
  // it has one, else (or where it is smaller) the farthest corner, or element vertex for a
  // grouped patch, from the centre.
  void create_shooters() {
    shooters_.resize(mesh_.patches.size());
    for (std::size_t k = 0; k < mesh_.patches.size(); ++k) {
      const Patch& p = mesh_.patches[k];
      Shooter& s = shooters_[k];
      s.center = glm::dvec3(p.center);
      s.normal = glm::dvec3(p.normal);
      s.corner_count = p.is_grouped() ? 0 : p.corner_count;
      double radius = std::max(0.0, static_cast<double>(p.radius));
      for (int c = 0; c < s.corner_count; ++c) {
        s.corners[c] = glm::dvec3(p.corners[c]);
        radius = std::max(radius, glm::length(s.corners[c] - s.center));
      }
      double uncovered = 0.0, all = 0.0;
      for (std::uint32_t i = p.first_element; i < p.first_element + p.element_count; ++i) {
        const Element& e = mesh_.elements[i];
        if (p.is_grouped()) {
          for (int v = 0; v < e.vertex_count; ++v) {
            radius = std::max(radius,
                              glm::length(glm::dvec3(mesh_.positions[e.vertices[v]]) - s.center));
          }
        }
        if (e.area <= 0.0f) continue;
        all += e.area;
        if (!e.covered) uncovered += e.area;
      }
      s.radius = radius;
      s.near2 = (kNearField * radius) * (kNearField * radius);
      if (uncovered > 0.0 && uncovered < all) {
        s.partly_covered = true;
        s.uncovered_scale = p.area / uncovered;
      }
    }
    carried_.assign(mesh_.surface_reflectance.size(), 0.0);
    corrected_.assign(mesh_.surface_reflectance.size(), 0.0);
    surface_elements_.assign(mesh_.surface_reflectance.size(), {});
    for (std::uint32_t i = 0; i < mesh_.elements.size(); ++i) {
      const Element& e = mesh_.elements[i];
      if (!e.covered && e.area > 0.0f) surface_elements_[e.surface].push_back(i);
    }
    exact_.assign(mesh_.elements.size(), 0.0f);
  }

  bool is_near(const Element& e, const Shooter& s) const {
    const glm::dvec3 offset = glm::dvec3(e.center) - s.center;
    return glm::dot(offset, offset) < s.near2;
  }

  // The exact unoccluded F(e → patch) at the element's centre: Lambert's formula for the
  // patch polygon, or the sum over a grouped patch's elements (exact too, as they do not
  // overlap). Near a partly covered patch only its uncovered elements count, A_p / A_uncovered
  // times: the hemicube's columns spread a shot over the whole patch area
  // (FormFactors::columns_include_covered_parts), while the light leaves from the uncovered
  // part only. Without this a block's faces beside a floor patch half under the block got
  // half their light. Far away the difference is small and the patch polygon does.
  double unoccluded(const Element& e, int patch, bool near) const {
    const Shooter& s = shooters_[patch];
    const glm::dvec3 x(e.center), n(e.normal);
    const bool uncovered_only = near && s.partly_covered;
    if (s.corner_count > 0 && !uncovered_only) {
      return point_to_polygon_form_factor(
          x, n, std::span<const glm::dvec3>(s.corners.data(), s.corner_count), s.normal);
    }
    const Patch& p = mesh_.patches[patch];
    double sum = 0.0;
    glm::dvec3 polygon[4];
    for (std::uint32_t m = p.first_element; m < p.first_element + p.element_count; ++m) {
      const Element& member = mesh_.elements[m];
      if (member.area <= 0.0f || member.vertex_count < 3) continue;
      if (uncovered_only && member.covered) continue;
      for (int v = 0; v < member.vertex_count; ++v) {
        polygon[v] = glm::dvec3(mesh_.positions[member.vertices[v]]);
      }
      sum += point_to_polygon_form_factor(x, n,
                                          std::span<const glm::dvec3>(polygon, member.vertex_count),
                                          glm::dvec3(member.normal));
    }
    return std::min(sum, 1.0) * (uncovered_only ? s.uncovered_scale : 1.0);
  }

  // An upper bound on F(e → anything inside the patch's bounding sphere): a sphere of radius
  // r at distance d, its centre θ_c off the element's normal, subtends a cone of half-angle α
  // (sin α = r / d) whose projected solid angle is at most sin²α · cos(max(0, θ_c − α)) (the
  // exact sphere factor sin²α cos θ_c where the whole cone is above the horizon). For grouped
  // patches far away, where summing their elements would cost a formula per element.
  double sphere_bound(const Element& e, const Shooter& s) const {
    const glm::dvec3 to_center = s.center - glm::dvec3(e.center);
    const double d = glm::length(to_center);
    if (d <= s.radius) return 1.0;
    const double sin_alpha = s.radius / d;
    const double alpha = std::asin(sin_alpha);
    const double cos_c = std::clamp(glm::dot(glm::dvec3(e.normal), to_center) / d, -1.0, 1.0);
    const double off_axis = std::max(0.0, std::acos(cos_c) - alpha);
    if (off_axis >= 0.5 * std::numbers::pi) return 0.0;
    return sin_alpha * sin_alpha * std::cos(off_axis);
  }

  // The delta form factor of the last hemicube's cell that direction `w` (unit, from the eye)
  // falls in, by the formulas of hemicube_delta_form_factors; 0 below the horizon.
  double cell_delta_form_factor(const glm::dvec3& w) const {
    const double x = glm::dot(w, t_), y = glm::dot(w, b_), z = glm::dot(w, n_axis_);
    if (z <= 0.0) return 0.0;
    const double cell = 2.0 / n_, area = cell * cell;
    if (z >= std::abs(x) && z >= std::abs(y)) {  // the top face
      const double u = x / z, v = y / z, d = u * u + v * v + 1.0;
      return area / (std::numbers::pi * d * d);
    }
    const double side = std::max(std::abs(x), std::abs(y));
    const double u = std::min(std::abs(x), std::abs(y)) / side, h = z / side;
    const double d = u * u + h * h + 1.0;
    return h * area / (std::numbers::pi * d * d);
  }

  // Gives the surface the power (per unit shot radiosity, Σ F · A) that the hemicube's cells
  // carried to it, as far as physics allows (see from_patch).
  void balance_surface(std::size_t surface, int shooter, const glm::vec3& eye,
                       const std::vector<std::uint32_t>& sums, std::span<float> out) {
    const std::vector<std::uint32_t>& elements = surface_elements_[surface];
    const double carried = carried_[surface], corrected = corrected_[surface];
    if (corrected >= carried) {
      const float scale = static_cast<float>(carried / corrected);
      for (std::uint32_t i : elements) out[i] *= scale;
      return;
    }
    // Short: the unseen elements that may take some get their exact value as their room.
    const Patch& p = mesh_.patches[shooter];
    const Shooter& s = shooters_[shooter];
    double room = 0.0, exact_total = 0.0;
    for (std::uint32_t i : elements) {
      const Element& e = mesh_.elements[i];
      if (sums[i] == 0 && e.patch != shooter) exact_[i] = unseen_room(e, shooter, s, p, eye);
      if (exact_[i] > out[i]) room += (exact_[i] - out[i]) * e.area;
      exact_total += exact_[i] * e.area;
    }
    const double short_by = carried - corrected;
    if (room > 0.0) {
      const double share = std::min(1.0, short_by / room);
      for (std::uint32_t i : elements) {
        if (exact_[i] > out[i]) out[i] += static_cast<float>(share * (exact_[i] - out[i]));
      }
    }
    // Still short: a little past the exact values, or, if that is not enough, not at all.
    const double left = short_by - room;
    if (left > 0.0 && left <= kExactSlack * exact_total) {
      const double share = left / exact_total;
      for (std::uint32_t i : elements) out[i] += static_cast<float>(share * exact_[i]);
    }
  }

  // The exact F(e → shooter) of an element the hemicube did not see, where it may still
  // receive: near the shooter (the centre missed what other parts of the patch see), or far
  // from it but too small to have covered kUnresolvedCells cells; 0 elsewhere (in shadow).
  double unseen_room(const Element& e, int shooter, const Shooter& s, const Patch& p,
                     const glm::vec3& eye) const {
    const glm::dvec3 to = glm::dvec3(e.center) - glm::dvec3(eye);
    const double d2 = glm::dot(to, to);
    const double cos_p = glm::dot(to, s.normal), cos_e = -glm::dot(to, glm::dvec3(e.normal));
    if (!(d2 > 0.0) || (cos_p <= 0.0 && s.corner_count > 0)) return 0.0;  // behind it
    const bool near = is_near(e, s);
    double cell = 0.0;
    if (!near) {
      if (s.corner_count == 0 || cos_e <= 0.0) return 0.0;
      // Could the hemicube have resolved it? F(p → i) ≈ A_i cos cos / (π d²) against the
      // share of the cell it falls in (a first guess, with a factor 2 to spare).
      cell = cell_delta_form_factor(to / std::sqrt(d2));
      const double share = e.area * cos_p * cos_e / (std::numbers::pi * d2 * d2);
      if (!(cell > 0.0) || share >= 2.0 * kUnresolvedCells * cell) return 0.0;
    }
    const double exact = unoccluded(e, shooter, near);
    // The same test on the exact value, by reciprocity F(p → i) = F(i → p) · A_i / A_p.
    if (!near && exact * e.area / p.area >= kUnresolvedCells * cell) return 0.0;
    return exact;
  }

  // Every uncovered element's triangles, with element ids and with patch ids.
  void create_geometry() {
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> element_ids, patch_ids;
    auto corner = [&](const Element& e, int v, std::uint32_t index) {
      positions.push_back(mesh_.positions[e.vertices[v]]);
      element_ids.push_back(index + 1);
      patch_ids.push_back(static_cast<std::uint32_t>(e.patch) + 1);
    };
    // Emitters last, so they can be drawn without the depth offset that the others get: where
    // a light lies in a ceiling's plane (the official Cornell data) the light wins, instead of
    // speckling.
    for (bool emitters : {false, true}) {
      if (emitters) first_emitter_vertex_ = static_cast<GLsizei>(positions.size());
      for (std::uint32_t i = 0; i < mesh_.elements.size(); ++i) {
        const Element& e = mesh_.elements[i];
        if (e.covered || e.area <= 0.0f) continue;  // hidden under other geometry anyway
        if ((mesh_.emission(e) != glm::vec3(0.0f)) != emitters) continue;
        for (int v : {0, 1, 2}) corner(e, v, i);
        if (e.vertex_count == 4) {
          for (int v : {0, 2, 3}) corner(e, v, i);
        }
      }
    }
    vertex_count_ = static_cast<GLsizei>(positions.size());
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
    glDisable(GL_BLEND);
    draw_.use();
    glBindVertexArray(vertex_arrays_[receivers]);
    for (const Face& f : faces) {
      glViewport(0, f.y, n_, f.height);
      draw_.set("u_view_projection", f.projection * glm::lookAt(eye, eye + f.axis, f.up));
      glEnable(GL_POLYGON_OFFSET_FILL);
      glPolygonOffset(1.0f, 2.0f);  // away from the eye: coplanar emitters drawn next win
      glDrawArrays(GL_TRIANGLES, 0, first_emitter_vertex_);
      glDisable(GL_POLYGON_OFFSET_FILL);
      glDrawArrays(GL_TRIANGLES, first_emitter_vertex_, vertex_count_ - first_emitter_vertex_);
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
  GLsizei first_emitter_vertex_ = 0;
  glm::vec3 lo_{0.0f}, hi_{0.0f};  // the receivers' bounds
  Atlas hemicube_;
  Atlas cube_;  // made when a point light first shoots
  GLuint sums_buffer_ = 0;
  std::vector<std::uint32_t> sums_;
  std::vector<std::uint32_t> ids_;
  std::vector<Shooter> shooters_;  // per patch, for the near field and the caps
  // Scratch for from_patch: per receiving surface, the power (Σ F · A) its cells carried and
  // its corrected values hold; per element, its exact value where it takes power handed on.
  std::vector<double> carried_, corrected_;
  std::vector<float> exact_;
  std::vector<std::vector<std::uint32_t>> surface_elements_;  // uncovered, of positive area
  glm::dvec3 t_{1, 0, 0}, b_{0, 1, 0}, n_axis_{0, 0, 1};      // the last hemicube's frame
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
