#pragma once

#include <memory>
#include <span>

#include "radiosity/meshing/radiosity_mesh.h"
#include "scene/ray_queries.h"

namespace radlab {

// The form-factor back end the solvers talk to. F(i → p) is the form factor from element i to
// patch p, the share of what leaves element i that arrives at p, evaluated at the element's
// centre. By reciprocity the power that element i receives from p is F(i → p) · B_p · A_i, so
// shooting and gathering both use it as it is. Covered elements, elements of p itself and
// elements behind p get 0. Implementations: analytic (no occlusion, for tests), ray-cast
// (below) and the GPU hemicube (src/gl).
class FormFactors {
 public:
  virtual ~FormFactors() = default;
  // A column: F(i → patch) for every element i (shooting).
  virtual void from_patch(int patch, std::span<float> per_element) = 0;
  // A row: F(element → p) for every patch p (gathering).
  virtual void to_patches(int element, std::span<float> per_patch) = 0;
  // For a point source: the solid angle each element subtends from `position`, over its area
  // (≈ cos θ / r² where visible, sr/m²), so that intensity × this is the irradiance.
  virtual void from_point(const glm::vec3& position, std::span<float> per_element) = 0;
  virtual const char* name() const = 0;
  // Whether rows are the back end's natural (accurate) unit, so that the full-matrix solvers
  // build their matrix from rows: a hemicube at each element's centre sees F(i → p) directly.
  virtual bool prefers_rows() const { return false; }
  // Whether a column F(· → p) treats the whole patch polygon as the emitter, covered parts
  // included (analytic; the hemicube, which places its cube on the patch), so that shooting
  // spreads p's power over all of p; false where only the parts a receiver can see count
  // (ray-cast visibility never reaches what lies under other geometry), so that the power
  // spreads over p's uncovered elements. Either way, no shot loses or gains light.
  virtual bool columns_include_covered_parts() const { return true; }
};

// Lambert's exact point-to-polygon formula with no occlusion at all: exact for convex scenes
// (a furnace, two plates), wrong wherever something casts a shadow.
std::unique_ptr<FormFactors> make_analytic_form_factors(const RadiosityMesh& mesh);

struct RaycastParams {
  int shadow_rays = 16;  // per element–patch pair, stratified over the patch
  float scene_radius = 1.0f;
  // Scale each column to the share of its patch's light that the patch's own rays see land
  // (what the point-sampled visibility drops: see the .cpp); off, the columns as sampled.
  bool conserve_columns = true;
};

// The analytic form factor times the visible fraction of the patch, estimated with shadow rays
// from the element's centre to stratified jittered points on the patch (Wallace et al. 1989).
// Deterministic: the jitter is seeded by the pair.
std::unique_ptr<FormFactors> make_raycast_form_factors(const RadiosityMesh& mesh,
                                                       const RayQueries& rays,
                                                       const RaycastParams& params);

}  // namespace radlab
