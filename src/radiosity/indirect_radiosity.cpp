#include "radiosity/indirect_radiosity.h"

#include "radiosity/meshing/translucent_mesh.h"

#include <algorithm>
#include <cassert>

#include <glm/common.hpp>

namespace radlab {
namespace {

// The share of the ambient term spread like the indirect light (the rest stays uniform).
constexpr double kShapedAmbientShare = 0.5;

// Step 3's estimate for a covered element: the solve lights none of them, but covered is a
// majority verdict, and part of one may be in view (a book's spine between two others, the
// floor along a sofa's foot), where a final gather's rays land. Read as zero there, it
// darkened every vertex whose rays met one (5.5 % of the furnished room's gather rays). Each
// takes the indirect irradiance its patch's uncovered elements hold (area-weighted), else its
// surface's, else the whole scene's, times its own reflectance.
void light_covered_elements(const RadiosityMesh& mesh, std::vector<glm::dvec3>* indirect) {
  struct Mean {
    glm::dvec3 sum{0.0};
    double area = 0.0;
    bool empty() const { return !(area > 0.0); }
    glm::dvec3 value() const { return sum / area; }
  };
  std::vector<Mean> by_patch(mesh.patches.size()), by_surface(mesh.surface_reflectance.size());
  Mean scene_wide;
  bool any_covered = false;
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    const Element& e = mesh.elements[i];
    any_covered = any_covered || e.covered;
    const glm::dvec3 rho(mesh.reflectance(e));
    if (e.covered || !(e.area > 0.0f) || !(std::min({rho.x, rho.y, rho.z}) > 0.0)) continue;
    const glm::dvec3 irradiance = (*indirect)[i] / rho;
    for (Mean* m : {&by_patch[e.patch], &by_surface[e.surface], &scene_wide}) {
      m->sum += irradiance * static_cast<double>(e.area);
      m->area += e.area;
    }
  }
  if (!any_covered || scene_wide.empty()) return;
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    const Element& e = mesh.elements[i];
    if (!e.covered) continue;
    const Mean& m = !by_patch[e.patch].empty()       ? by_patch[e.patch]
                    : !by_surface[e.surface].empty() ? by_surface[e.surface]
                                                     : scene_wide;
    (*indirect)[i] = glm::dvec3(mesh.reflectance(e)) * m.value();
  }
}

}  // namespace

std::vector<glm::dvec3> indirect_radiosity(const RadiosityMesh& mesh, const SolverState& state,
                                           const std::vector<glm::dvec3>& radiosity,
                                           FormFactors& form_factors) {
  const std::size_t n = mesh.elements.size();
  assert(radiosity.size() == n);
  // Step 1: what the emitting patches shoot first, one form-factor column each (emitters are
  // few: the Cornell box has one patch or a handful).
  std::vector<glm::dvec3> first_shot(n, glm::dvec3(0.0));
  std::vector<float> column(n);
  for (std::size_t p = 0; p < mesh.patches.size(); ++p) {
    glm::dvec3 e(mesh.surface_emission[mesh.patches[p].surface]);
    if (!mesh.element_emission_scale.empty() && e != glm::dvec3(0.0)) {
      // A textured emitter shoots its elements' mean.
      const Patch& patch = mesh.patches[p];
      glm::dvec3 sum(0.0);
      double area = 0.0;
      for (std::uint32_t i = patch.first_element; i < patch.first_element + patch.element_count;
           ++i) {
        sum += glm::dvec3(mesh.emission(mesh.elements[i])) *
               static_cast<double>(mesh.elements[i].area);
        area += mesh.elements[i].area;
      }
      if (area > 0.0) e = sum / area;
    }
    if (e.x <= 0.0 && e.y <= 0.0 && e.z <= 0.0) continue;
    form_factors.from_patch(static_cast<int>(p), column);
    for (std::size_t i = 0; i < n; ++i) first_shot[i] += static_cast<double>(column[i]) * e;
  }
  // Step 2: subtract emission and the reflected direct light (and, on a translucent element,
  // the direct light its other side receives and passes through).
  std::vector<glm::dvec3> direct = first_shot;
  for (std::size_t i = 0; i < n && i < state.direct_irradiance.size(); ++i)
    direct[i] += state.direct_irradiance[i];
  std::vector<glm::dvec3> indirect(n, glm::dvec3(0.0)), solved(n, glm::dvec3(0.0));
  glm::dvec3 ambient_power(0.0), solved_power(0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const Element& el = mesh.elements[i];
    if (el.covered) continue;
    const glm::dvec3 first = glm::dvec3(mesh.emission(el)) +
                             glm::dvec3(mesh.reflectance(el)) * direct[i] +
                             transmitted_irradiance(mesh, i, direct);
    indirect[i] = glm::max(radiosity[i] - first, glm::dvec3(0.0));
    solved[i] = glm::max(state.radiosity[i] - first, glm::dvec3(0.0));
    const double a = el.area;
    ambient_power += (radiosity[i] - state.radiosity[i]) * a;
    solved_power += solved[i] * a;
  }
  // Step 2b: the ambient term, where `radiosity` has one (the solve stopped with light
  // unshot), half of it shaped like the indirect light the solve did carry: the same power,
  // each element's share of that half in proportion to that light. Cohen et al.'s term is
  // uniform, and where most of a scene lies in the dark it lights the dark alike: the occluded
  // box's front room, which only its doorway lights, came out 1.2-3 times too bright in its far
  // corner at 5 % unshot (the light still unshot goes, bounce after bounce, much where the light
  // shot so far went). Wholly shaped, the term takes the solve's noise with it: render
  // --time-limit 1, two runs each, uniform / half / wholly shaped: the occluded box 8.0 / 6.8 /
  // 6.8 %, but the Cornell box 1.81 / 1.90 / 2.15 %.
  for (int c = 0; c < 3; ++c) {
    if (!(ambient_power[c] > 0.0) || !(solved_power[c] > 0.0)) continue;
    const double scale = 1.0 + ambient_power[c] / solved_power[c];
    for (std::size_t i = 0; i < n; ++i) {
      indirect[i][c] =
          kShapedAmbientShare * solved[i][c] * scale + (1.0 - kShapedAmbientShare) * indirect[i][c];
    }
  }
  // Step 3: the covered elements, from what lights their surroundings.
  light_covered_elements(mesh, &indirect);
  return indirect;
}

}  // namespace radlab
