#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "app/pipeline/radiosity_field.h"
#include "radiosity/meshing/radiosity_mesh.h"
#include "raytrace/trace_scene.h"
#include "scene/display_mesh.h"

namespace radlab {

// The tracer's area lights as the renderer's per-pixel lights (DisplayMesh::lights): each by
// its outline, or, where it has none (holes, pieces), or one that is not convex or longer than
// the renderer takes, triangle by triangle.
std::vector<DisplayMesh::Light> display_lights(const TraceScene& scene);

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
// `vertices`: its per-vertex values (total, emission, area_direct, area_weight, area_albedo).
LightCorrectionProbe probe_light_correction(const RadiosityMesh& mesh, const TraceScene& scene,
                                            const GatheredVertices& vertices, int light_samples);

}  // namespace radlab
