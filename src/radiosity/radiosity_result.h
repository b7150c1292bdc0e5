#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "radiosity/meshing/radiosity_mesh.h"
#include "radiosity/solvers/solver.h"
#include "scene/display_mesh.h"
#include "scene/gltf/gltf_writer.h"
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

// The elements in the display mesh's order: covered ones (group 0; a translucent surface's
// front layer only), then the uncovered opaque ones (group 1), then both layers of the
// uncovered translucent ones (group 2). `end(group)` is called after each group.
template <class Element_fn, class End_fn>
void for_each_display_element(const RadiosityMesh& mesh, Element_fn&& element, End_fn&& end) {
  for (int group = 0; group < 3; ++group) {
    for (const Element& e : mesh.elements) {
      const bool translucent = mesh.patches[e.patch].twin >= 0;
      const bool in = group == 0 ? e.covered && !mesh.patches[e.patch].back
                                 : !e.covered && translucent == (group == 2);
      if (in) element(e);
    }
    end(group);
  }
}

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
