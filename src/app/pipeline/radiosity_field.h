#pragma once

#include <limits>
#include <vector>

#include <glm/vec3.hpp>

#include "app/pipeline/radiosity_pipeline.h"
#include "radiosity/meshing/radiosity_mesh.h"
#include "raytrace/diffuse_field.h"
#include "raytrace/vertex_gather.h"
#include "scene/display_mesh.h"
#include "scene/scene.h"

namespace radlab {

// A radiosity solution as the ray tracer's diffuse field: per-vertex radiance (exitance / π)
// over the radiosity mesh, each triangle tagged with its scene surface. Pass the whole shown
// radiosity for --diffuse gouraud, or its indirect part (indirect_radiosity) for the two-pass
// split, where the tracer adds the direct part itself.
// `flat_elements` (per element, optional): their triangles are marked triangle_flat.
DiffuseField radiosity_field(const RadiosityMesh& mesh,
                             const std::vector<glm::dvec3>& element_radiosity,
                             const std::vector<bool>* flat_elements = nullptr);

// Vertex radiances by final gathering (raytrace/vertex_gather.h) instead of averaging the
// elements around each vertex: point values, with exact direct light, that Gouraud shading
// interpolates far more faithfully. Vertices under or inside geometry, or with no uncovered
// element, keep the element average.
struct GatheredVertices {
  std::vector<glm::vec3> total;            // per mesh position: E/π + direct + indirect (Gouraud)
  std::vector<glm::vec3> indirect;         // per mesh position: the indirect part (two-pass field)
  std::size_t gathered = 0;                // positions that took the gathered value
  int gather_rays = 0, light_samples = 0;  // what each point took (fit_gather_to_budget)
  int passes = 1;
  std::vector<glm::vec3> emission;  // per mesh position: E/π, part of total
  // Per mesh position, as GatheredRadiance has them (zero where the vertex was not gathered):
  // the area lights' part of total, and ρ/π × their visible share. With `lights`, what a
  // per-pixel direct light needs (DisplayMesh::light_weight).
  std::vector<glm::vec3> area_direct;
  std::vector<glm::vec3> area_weight;
  std::vector<glm::vec3> area_albedo;      // ρ/π alone (DisplayMesh::light_albedo)
  std::vector<DisplayMesh::Light> lights;  // the scene's area lights, as polygons
  // What the per-pixel direct light would change, relative: the RMS of its correction at the
  // elements' centres (where interpolation errs most) over that of the shown radiance there,
  // weighted by area; probed at a few thousand elements at most.
  double light_correction = 0.0;
  // The same with the lights' visible share traced at the centres, as the shadows per pixel
  // take it (DisplayMesh::light_albedo).
  double light_correction_shadows = 0.0;
  // total less emission: what a final gather's ray brings back where it lands.
  std::vector<glm::vec3> reflected() const;
};

// The gathered vertex values as `mesh`'s colours (same vertices). With `pixel_direct` and
// lights the renderer can integrate per pixel (PixelLights::fits), also what the area lights'
// per-pixel correction needs (DisplayMesh::light_weight). Returns whether it has that.
bool show_gathered_vertices(const GatheredVertices& gathered, bool pixel_direct, DisplayMesh* mesh);

// `shown` and `indirect` are per element, as shown_radiosity and indirect_radiosity give them.
// `passes` > 1: gather the indirect light again over the last pass's vertex totals, so many
// times (step 4 in radiosity_field.cpp). `rays`: the scene's ray queries where the caller has
// them (else built here, where a further pass needs them). most_passes > passes, with a
// budget: up to that many passes where the budget's pilot finds rays enough for each.
GatheredVertices gather_vertices(const Scene& scene, const RadiosityMesh& mesh,
                                 const std::vector<glm::dvec3>& shown,
                                 const std::vector<glm::dvec3>& indirect,
                                 const VertexGatherParams& params, int passes = 1,
                                 const RayQueries* rays = nullptr, int most_passes = 0);

// The solution's indirect part per element (the two-pass split), with form factors of its own
// over `rays` (the scene's ray queries; built here where null).
std::vector<glm::dvec3> element_indirect(const Scene& scene, const RadiosityOptions& options,
                                         const RadiosityOutcome& solved,
                                         const RayQueries* rays = nullptr);

// --vertex-gather for `render` and `solve --export`: gather_vertices with options'
// vertex_gather_rays, over the solution's own indirect part; says how many vertices took it.
// budget_seconds > 0 (render --time-limit): all of it, the indirect part included, within that
// (VertexGatherParams::budget_seconds), and after_most_seconds the most that what follows it
// could use beyond what the budget left out for it (VertexGatherParams::after_most_seconds).
GatheredVertices gathered_vertices(
    const Scene& scene, const RadiosityOptions& options, const RadiosityOutcome& solved,
    double budget_seconds = 0.0,
    double after_most_seconds = std::numeric_limits<double>::infinity());

}  // namespace radlab
