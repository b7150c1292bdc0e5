#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "radiosity/meshing/radiosity_mesh.h"

namespace radlab {

// One hemicube shot from a patch, as the column correction needs it.
struct HemicubeShot {
  glm::vec3 eye{0.0f};  // where it looked from: the shooting patch's (uncovered) centre
  // Its frame: the top face's two axes and the axis it looks along, the patch's normal.
  glm::dvec3 t{1, 0, 0}, b{0, 1, 0}, normal{0, 0, 1};
  // Per element: the summed delta form factor of the cells that saw it, as a fraction of the
  // whole hemicube: F(patch → element) as the hemicube's point sample measured it.
  std::span<const double> cell_sums;
};

// Turns a hemicube's F(patch → element), measured from one point of the shooting patch, into
// the column F(element → patch) that the solvers want, kept to physics where that point
// sample fails: near the shooter an element the hemicube saw gets the exact unoccluded form
// factor, elsewhere at most that, and each receiving surface still gets the power the cells
// carried to it where that is within a quarter of the exact values' total (see correct() in
// the .cpp). No GL: the hemicube that draws and sums the cells lives in src/gl.
class HemicubeColumnCorrection {
 public:
  // `resolution`: the hemicube's cells along its full top face (its sides are N × N/2).
  HemicubeColumnCorrection(const RadiosityMesh& mesh, int resolution);

  // Writes F(element → patch) for every element of the mesh into `out`.
  void correct(int patch, const HemicubeShot& shot, std::span<float> out);

 private:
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

  void create_shooters();
  bool is_near(const Element& e, const Shooter& s) const;
  double unoccluded(const Element& e, int patch, bool near) const;
  double sphere_bound(const Element& e, const Shooter& s) const;
  double cell_delta_form_factor(const HemicubeShot& shot, const glm::dvec3& w) const;
  void balance_surface(std::size_t surface, int shooter, const HemicubeShot& shot,
                       std::span<float> out);
  double unseen_room(const Element& e, int shooter, const Shooter& s, const Patch& p,
                     const HemicubeShot& shot) const;

  const RadiosityMesh& mesh_;
  int resolution_;
  std::vector<Shooter> shooters_;  // per patch, for the near field and the caps
  // Scratch for correct: per receiving surface, the power (Σ F · A) its cells carried and its
  // corrected values hold; per element, its exact value where it takes power handed on.
  std::vector<double> carried_, corrected_;
  std::vector<float> exact_;
  std::vector<std::vector<std::uint32_t>> surface_elements_;  // uncovered, of positive area
};

}  // namespace radlab
