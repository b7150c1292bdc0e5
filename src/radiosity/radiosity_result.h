#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "radiosity/radiosity_mesh.h"
#include "radiosity/solver.h"
#include "scene/display_mesh.h"
#include "scene/gltf_writer.h"
#include "scene/scene.h"

namespace radlab {

// Element radiosity as shown and reported: B, plus ρ times the ambient exitance when the
// ambient term is on.
std::vector<glm::dvec3> shown_radiosity(const RadiosityMesh& mesh, const SolverState& state,
                                        bool ambient);

// Per-vertex radiosity: the area-weighted mean of the vertex's uncovered elements (vertices
// are shared only within a surface and across gentle creases, so borders stay sharp).
std::vector<glm::vec3> vertex_radiosity(const RadiosityMesh& mesh,
                                        const std::vector<glm::dvec3>& element_radiosity);

// The same, as radiance (B/π): what the renderer and the ray tracer's field show.
std::vector<glm::vec3> vertex_radiance(const RadiosityMesh& mesh,
                                       const std::vector<glm::dvec3>& element_radiosity);

// An element's triangles, appended. With hanging vertices on its edges (adaptive meshing), a
// fan over its whole outline, so that every sub-edge of its finer neighbours is an edge here
// too: no T-junction for the rasteriser (or the ray tracer's field) to crack.
// A grouped element's triangles are its own.
void element_triangles(const RadiosityMesh& mesh, const Element& element,
                       std::vector<glm::uvec3>* triangles);

// The mesh for the renderer: per-vertex radiance B/π, Gouraud-interpolated.
DisplayMesh radiosity_display_mesh(const RadiosityMesh& mesh,
                                   const std::vector<glm::dvec3>& element_radiosity);

// The solution split back into the scene's surfaces, for `solve --export`: per-vertex radiance
// B/π, each surface with its own vertices.
// `vertex_radiance`, where given, replaces the element averages (per mesh position, as
// radiosity_display_mesh's colours).
std::vector<BakedSurface> baked_surfaces(const Scene& scene, const RadiosityMesh& mesh,
                                         const std::vector<glm::dvec3>& element_radiosity,
                                         const std::vector<glm::vec3>* vertex_radiance = nullptr);

struct SurfaceRadiosity {
  std::string name;
  double area = 0.0;         // all of it, covered parts included
  glm::dvec3 emission{0.0};  // exitance
  glm::dvec3 reflectance{0.0};
  glm::dvec3 radiosity{0.0};  // area-weighted mean over uncovered elements
  glm::dvec3 min{0.0}, max{0.0};
};

std::vector<SurfaceRadiosity> surface_radiosity(const Scene& scene, const RadiosityMesh& mesh,
                                                const std::vector<glm::dvec3>& element_radiosity);

}  // namespace radlab
