#include "radiosity/form_factors/hemicube_column_correction.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "radiosity/form_factors/polygon_form_factor.h"

namespace radlab {
namespace {

// Where a receiver counts as near a shooting patch: its centre closer to the patch's centre
// than this many times the patch's bounding radius. There the hemicube's point sample at the
// patch centre stands for the whole patch badly (see correct).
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

}  // namespace

HemicubeColumnCorrection::HemicubeColumnCorrection(const RadiosityMesh& mesh, int resolution)
    : mesh_(mesh), resolution_(resolution) {
  create_shooters();
}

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
void HemicubeColumnCorrection::correct(int patch, const HemicubeShot& shot, std::span<float> out) {
  assert(out.size() == mesh_.elements.size());
  assert(shot.cell_sums.size() >= out.size());
  const Patch& p = mesh_.patches[patch];
  const Shooter& s = shooters_[patch];
  const std::span<const double> sums = shot.cell_sums;
  std::fill(carried_.begin(), carried_.end(), 0.0);
  std::fill(corrected_.begin(), corrected_.end(), 0.0);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Element& e = mesh_.elements[i];
    out[i] = 0.0f;
    exact_[i] = 0.0f;
    if (e.covered || e.patch == patch || e.area <= 0.0f || sums[i] == 0.0) continue;
    const double seen = sums[i] * p.area / e.area;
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
    if (carried_[surface] > 0.0) balance_surface(surface, patch, shot, out);
  }
}

// The patches' polygons in double and their bounding radii: the mesh's own `radius` where
// it has one, else (or where it is smaller) the farthest corner, or element vertex for a
// grouped patch, from the centre.
void HemicubeColumnCorrection::create_shooters() {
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
        for_each_polygon(mesh_, e, [&](std::span<const std::uint32_t> vertices) {
          for (std::uint32_t v : vertices) {
            radius = std::max(radius, glm::length(glm::dvec3(mesh_.positions[v]) - s.center));
          }
        });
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

bool HemicubeColumnCorrection::is_near(const Element& e, const Shooter& s) const {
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
double HemicubeColumnCorrection::unoccluded(const Element& e, int patch, bool near) const {
  const Shooter& s = shooters_[patch];
  const glm::dvec3 x(e.center), n(e.normal);
  const bool uncovered_only = near && s.partly_covered;
  if (s.corner_count > 0 && !uncovered_only) {
    return point_to_polygon_form_factor(
        x, n, std::span<const glm::dvec3>(s.corners.data(), s.corner_count), s.normal);
  }
  const Patch& p = mesh_.patches[patch];
  double sum = 0.0;
  for (std::uint32_t m = p.first_element; m < p.first_element + p.element_count; ++m) {
    const Element& member = mesh_.elements[m];
    if (member.area <= 0.0f) continue;
    if (uncovered_only && member.covered) continue;
    for_each_exact_polygon(mesh_, member, [&](std::span<const glm::dvec3> corners, glm::dvec3 nm) {
      sum += point_to_polygon_form_factor(x, n, corners, nm);
    });
  }
  return std::min(sum, 1.0) * (uncovered_only ? s.uncovered_scale : 1.0);
}

// An upper bound on F(e → anything inside the patch's bounding sphere): a sphere of radius
// r at distance d, its centre θ_c off the element's normal, subtends a cone of half-angle α
// (sin α = r / d) whose projected solid angle is at most sin²α · cos(max(0, θ_c − α)) (the
// exact sphere factor sin²α cos θ_c where the whole cone is above the horizon). For grouped
// patches far away, where summing their elements would cost a formula per element.
double HemicubeColumnCorrection::sphere_bound(const Element& e, const Shooter& s) const {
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

// The delta form factor of the shot's cell that direction `w` (unit, from the eye) falls in,
// by the formulas of hemicube_delta_form_factors (gl/hemicube_form_factors.h); 0 below the
// horizon.
double HemicubeColumnCorrection::cell_delta_form_factor(const HemicubeShot& shot,
                                                        const glm::dvec3& w) const {
  const double x = glm::dot(w, shot.t), y = glm::dot(w, shot.b), z = glm::dot(w, shot.normal);
  if (z <= 0.0) return 0.0;
  const double cell = 2.0 / resolution_, area = cell * cell;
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
// carried to it, as far as physics allows (see correct).
void HemicubeColumnCorrection::balance_surface(std::size_t surface, int shooter,
                                               const HemicubeShot& shot, std::span<float> out) {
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
    if (shot.cell_sums[i] == 0.0 && e.patch != shooter) {
      exact_[i] = unseen_room(e, shooter, s, p, shot);
    }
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
double HemicubeColumnCorrection::unseen_room(const Element& e, int shooter, const Shooter& s,
                                             const Patch& p, const HemicubeShot& shot) const {
  const glm::dvec3 to = glm::dvec3(e.center) - glm::dvec3(shot.eye);
  const double d2 = glm::dot(to, to);
  const double cos_p = glm::dot(to, s.normal), cos_e = -glm::dot(to, glm::dvec3(e.normal));
  if (!(d2 > 0.0) || (cos_p <= 0.0 && s.corner_count > 0)) return 0.0;  // behind it
  const bool near = is_near(e, s);
  double cell = 0.0;
  if (!near) {
    if (s.corner_count == 0 || cos_e <= 0.0) return 0.0;
    // Could the hemicube have resolved it? F(p → i) ≈ A_i cos cos / (π d²) against the
    // share of the cell it falls in (a first guess, with a factor 2 to spare).
    cell = cell_delta_form_factor(shot, to / std::sqrt(d2));
    const double share = e.area * cos_p * cos_e / (std::numbers::pi * d2 * d2);
    if (!(cell > 0.0) || share >= 2.0 * kUnresolvedCells * cell) return 0.0;
  }
  const double exact = unoccluded(e, shooter, near);
  // The same test on the exact value, by reciprocity F(p → i) = F(i → p) · A_i / A_p.
  if (!near && exact * e.area / p.area >= kUnresolvedCells * cell) return 0.0;
  return exact;
}

}  // namespace radlab
