#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "radiosity/meshing/radiosity_mesh.h"
#include "raytrace/trace_scene.h"
#include "scene/display_mesh.h"

namespace radlab {

// The tracer's area lights as the renderer's per-pixel lights (DisplayMesh::lights): each by
// its outline, or, where it has none (holes, pieces), or one that is not convex or longer than
// the renderer takes, triangle by triangle.
std::vector<DisplayMesh::Light> display_lights(const TraceScene& scene);

// The vertex values a probe reads: per mesh position, as GatheredVertices holds them.
struct ProbedVertices {
  const std::vector<glm::vec3>* total;        // shown, emission included
  const std::vector<glm::vec3>* emission;     // E/π
  const std::vector<glm::vec3>* area_direct;  // the area lights' part of total
  const std::vector<glm::vec3>* area_weight;  // ρ/π × their visible share
  const std::vector<glm::vec3>* area_albedo;  // ρ/π
};

// What the per-pixel direct light would change, relative: the RMS of its correction at the
// elements' centres (where interpolation errs most) over that of the shown radiance there,
// weighted by area; probed at a few thousand elements at most, emitters left out.
struct LightCorrectionProbe {
  // The exact unoccluded falloff times the vertices' interpolated share
  // (GatheredVertices::light_correction).
  double falloff = 0.0;
  // The same with the share too traced at the centre (`light_samples` stratified samples a
  // light): what the shadows per pixel add (GatheredVertices::light_correction_shadows).
  double with_shadows = 0.0;
};
LightCorrectionProbe probe_light_correction(const RadiosityMesh& mesh, const TraceScene& scene,
                                            const ProbedVertices& vertices, int light_samples);

}  // namespace radlab
