// Slivers, zero-area triangles and degenerate quads, as real exporters write them: every value
// the mesh, the solver and the display hold must stay finite, and a patch of zero area (which
// has no power to shoot, and would divide by its area) must never be shot.

#include <set>

#include <gtest/gtest.h>

#include "radiosity/radiosity_result.h"
#include "stress_support.h"

namespace radlab {
namespace {

using testing::add_closed_box;
using testing::add_material;

// Records the patches shot, around any back end.
class RecordingFormFactors final : public FormFactors {
 public:
  explicit RecordingFormFactors(FormFactors& inner) : inner_(inner) {}
  void from_patch(int patch, std::span<float> out) override {
    shot.insert(patch);
    inner_.from_patch(patch, out);
  }
  void to_patches(int element, std::span<float> out) override { inner_.to_patches(element, out); }
  void from_point(const glm::vec3& p, std::span<float> out) override { inner_.from_point(p, out); }
  const char* name() const override { return inner_.name(); }
  std::set<int> shot;

 private:
  FormFactors& inner_;
};

// A lit closed box with debris floating inside: a sliver 1e-7 thin, a triangle with three
// collinear corners, one with three equal corners, and quads with a repeated corner.
Scene box_with_debris(bool debris_emits) {
  Scene scene;
  const int white = add_material(&scene, glm::vec3(0.7f));
  const int lamp = add_material(&scene, glm::vec3(0.5f), glm::vec3(2.0f));
  add_closed_box(&scene, white, 1.0f, lamp);
  const int debris_material =
      debris_emits ? add_material(&scene, glm::vec3(0.6f), glm::vec3(1.0f)) : white;
  Surface s;
  s.name = "debris";
  s.material = debris_material;
  s.positions = {{0.2f, 0.5f, 0.2f},
                 {0.8f, 0.5f, 0.2f},
                 {0.5f, 0.5f, 0.2000001f},  // sliver (1e-7)
                 {0.2f, 0.3f, 0.5f},
                 {0.5f, 0.3f, 0.5f},
                 {0.8f, 0.3f, 0.5f},  // collinear
                 {0.4f, 0.6f, 0.6f},
                 {0.4f, 0.6f, 0.6f},
                 {0.4f, 0.6f, 0.6f},  // a point
                 // A quad a, b, b, c written as two triangles (a b b) and (a b c), and one a a a a.
                 {0.3f, 0.7f, 0.3f},
                 {0.6f, 0.7f, 0.3f},
                 {0.6f, 0.7f, 0.6f},
                 {0.5f, 0.2f, 0.5f}};
  s.normals.assign(s.positions.size(), glm::vec3(0.0f, 1.0f, 0.0f));
  s.triangles = {{0, 1, 2},   {3, 4, 5},    {6, 7, 8},   {9, 10, 10},
                 {9, 10, 11}, {12, 12, 12}, {12, 12, 12}};
  scene.surfaces.push_back(s);
  // A surface with no area at all (its mean radiosity must not divide by zero).
  Surface flat = s;
  flat.name = "nothing";
  flat.triangles = {{3, 4, 5}, {6, 7, 8}};
  scene.surfaces.push_back(flat);
  return scene;
}

void expect_finite_mesh(const RadiosityMesh& mesh) {
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    const Element& e = mesh.elements[i];
    ASSERT_TRUE(std::isfinite(e.area) && e.area >= 0.0f) << "element " << i;
    ASSERT_TRUE(stress::finite(e.center)) << "element " << i;
    ASSERT_TRUE(stress::finite(e.normal)) << "element " << i;
  }
  for (std::size_t p = 0; p < mesh.patches.size(); ++p) {
    const Patch& patch = mesh.patches[p];
    ASSERT_TRUE(std::isfinite(patch.area) && patch.area >= 0.0f) << "patch " << p;
    ASSERT_TRUE(stress::finite(patch.center)) << "patch " << p;
    ASSERT_TRUE(stress::finite(patch.normal)) << "patch " << p;
  }
}

TEST(DegenerateGeometryStress, MeshSolverAndDisplayStayFiniteAndZeroAreaPatchesAreNeverShot) {
  for (bool debris_emits : {false, true}) {
    const Scene scene = box_with_debris(debris_emits);
    RadiosityMesh mesh = build_radiosity_mesh(scene, {0.25f, 2});
    expect_finite_mesh(mesh);
    std::size_t zero_area = 0;
    for (const Patch& p : mesh.patches) zero_area += p.area == 0.0f;
    ASSERT_GE(zero_area, 3u);
    const auto rays = build_embree_ray_queries(scene);
    const float radius = scene_bounds(scene).radius();
    mark_covered_elements(&mesh, *rays, radius);
    for (bool raycast : {false, true}) {
      auto inner = raycast ? make_raycast_form_factors(mesh, *rays, {16, radius})
                           : make_analytic_form_factors(mesh);
      RecordingFormFactors ff(*inner);
      SolverParams params;
      params.overshooting = raycast;  // both paths of Southwell's step 1
      auto solver = make_solver(mesh, ff, params);
      for (int step = 0; step < 400 && !solver->finished(); ++step) solver->step();
      const SolverState& s = solver->state();
      SCOPED_TRACE(std::string(ff.name()) + (debris_emits ? ", emitting debris" : ""));
      EXPECT_EQ(stress::first_non_finite(s.radiosity), -1);
      EXPECT_EQ(stress::first_non_finite(s.unshot), -1);
      EXPECT_EQ(stress::first_non_finite(s.irradiance), -1);
      EXPECT_TRUE(std::isfinite(unshot_fraction(mesh, s)));
      for (int p : ff.shot) EXPECT_GT(mesh.patches[p].area, 0.0f) << "patch " << p << " shot";
      EXPECT_GT(ff.shot.size(), 10u);

      const auto shown = shown_radiosity(mesh, s, true);
      EXPECT_EQ(stress::first_non_finite(shown), -1);
      const DisplayMesh display = radiosity_display_mesh(mesh, shown);
      EXPECT_EQ(stress::first_non_finite(display.positions), -1);
      EXPECT_EQ(stress::first_non_finite(display.normals), -1);
      EXPECT_EQ(stress::first_non_finite(display.colors), -1);
      for (const auto& r : surface_radiosity(scene, mesh, shown)) {
        EXPECT_TRUE(stress::finite(r.radiosity) && stress::finite(r.min) && stress::finite(r.max))
            << r.name;
      }
      for (const BakedSurface& b : baked_surfaces(scene, mesh, shown)) {
        EXPECT_EQ(stress::first_non_finite(b.normals), -1) << b.name;
        EXPECT_EQ(stress::first_non_finite(b.colors), -1) << b.name;
      }
    }
  }
}

}  // namespace
}  // namespace radlab
