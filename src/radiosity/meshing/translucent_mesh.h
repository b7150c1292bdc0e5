#pragma once

#include "radiosity/meshing/radiosity_mesh.h"

namespace radlab {

// Diffuse transmission in radiosity (the «диффузное преломление»: transmitted light scattered
// evenly over the far hemisphere). A translucent element has two radiosities, one per side:
// with H_f and H_b the irradiance arriving on its front and its back,
//   B_front = E + ρ·H_f + τ·H_b,   B_back = ρ·H_b + τ·H_f.
// Each side is an element of its own, one-sided like every other: the back layer is a copy of
// the surface's patches and elements with the winding reversed (own vertices, so that the
// two sides' Gouraud values never mix), and Patch::twin pairs them. The form factors need no
// change (each side sees and is seen from its own hemisphere only); the solvers send τ of
// what an element receives to its twin (RadiosityMesh::transmittance, twin_of).

// Adds the back layer for every surface whose surface_transmittance is non-zero (the mesh's
// element texture scales are copied to it). Does nothing on a mesh without translucency.
void add_back_sides(RadiosityMesh* mesh);

// τ · H_twin for element i (0 on an opaque element): what reaches its side through it.
inline glm::dvec3 transmitted_irradiance(const RadiosityMesh& mesh, std::size_t i,
                                         const std::vector<glm::dvec3>& irradiance) {
  const Element& e = mesh.elements[i];
  const glm::vec3 tau = mesh.transmittance(e);
  if (tau == glm::vec3(0.0f)) return glm::dvec3(0.0);
  return glm::dvec3(tau) * irradiance[static_cast<std::size_t>(mesh.twin_of(e))];
}

}  // namespace radlab
