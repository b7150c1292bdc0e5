#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "app/cli_options.h"
#include "app/pipeline/radiosity_field.h"
#include "app/viewer/solve_invalidation.h"
#include "gl/gl_context.h"
#include "radiosity/form_factors/form_factors.h"
#include "radiosity/meshing/radiosity_mesh.h"
#include "radiosity/radiosity_result.h"
#include "radiosity/solvers/solver.h"
#include "scene/display_mesh.h"
#include "scene/ray_queries.h"
#include "scene/scene.h"

namespace radlab {

// One point of the live convergence plot: the unshot fraction (Southwell) or the residual
// (Gauss–Seidel, Jacobi) after `steps`, at `seconds` of solver time since the (re)start.
struct ConvergenceSample {
  int steps = 0;
  double seconds = 0.0;
  double value = 0.0;
};

// A surface's material as the viewer's panel edits it (radiosity's side of it: ρ and E).
struct SurfaceEdit {
  glm::vec3 reflectance{0.0f};
  glm::vec3 emission{0.0f};  // exitance, W/m²
};

// Progressive refinement as the viewer runs it: the solver advances inside the frame loop for
// at most a time budget per frame, so the window stays responsive while the picture converges.
// The hemicube draws in whatever context is current (the viewer's window), or in a headless
// one of its own, so the frame logic is tested without a window.
class ProgressiveSession {
 public:
  // Throws Error(scene file) when the options' limits refuse the mesh.
  ProgressiveSession(const Scene& scene, const RadiosityOptions& options);
  ~ProgressiveSession();

  // Steps until the next step would overrun `budget_seconds`, the solution converges, or
  // `max_steps` were taken (0: no limit); one step at least. Returns the number of steps
  // taken; none while paused.
  int advance(double budget_seconds, int max_steps = 0);
  // One step whatever the pause state (the N key).
  void step_once();
  // A new solve on the same mesh and form factors, lit by the scene's sky as it is now.
  void reset();

  // Applies changed options, redoing only what they invalidate (see solve_invalidation.h);
  // returns what was redone. On Error (a mesh over the limits) nothing changes.
  Invalidation apply_options(const RadiosityOptions& options);
  const RadiosityOptions& options() const { return options_; }

  // Edit and continue: the surface's new ρ and E take effect in the running solve, which goes
  // on from its current solution. Edits survive restarts and re-meshing.
  void edit_surface(int surface, const SurfaceEdit& edit);
  SurfaceEdit surface_material(int surface) const;

  bool running() const { return running_; }
  void set_running(bool running) { running_ = running; }
  bool converged() const;
  // The unshot (or residual) power passed kDivergedUnshotFraction of the emitted: the form
  // factors sum past 1 (analytic ones in a scene with shadows), and advance() stops stepping.
  bool diverged() const;
  int steps() const;
  double unshot_fraction() const;
  bool shooting() const;  // Southwell (its value is unshot power) or a gathering solver
  double solve_seconds() const { return solve_seconds_; }
  const std::vector<ConvergenceSample>& history() const { return history_; }

  // The mesh to upload after construction or a remesh, and the per-vertex radiances to
  // refresh after each advance.
  DisplayMesh display_mesh() const;
  std::vector<glm::vec3> vertex_radiance() const;
  // False colour of each vertex's unshot (or residual) power, log-scaled over four decades
  // below the largest: dark blue (none) through green to yellow (most). Display-referred.
  std::vector<glm::vec3> unshot_false_color() const;
  std::vector<SurfaceRadiosity> surface_table() const;
  // Per element, as shown: B, with the ambient term when it is on.
  std::vector<glm::dvec3> shown_radiosity() const;
  // Final gathering at the vertices over the current solution (app/pipeline/radiosity_field.h): the
  // Gouraud view's colours with exact direct light, `rays` a vertex. Kept until the solution
  // changes; a fraction of a second on the default mesh.
  const std::vector<glm::vec3>& gathered_vertex_radiance(int rays) { return gathered(rays).total; }
  // The same gather whole: with what the per-pixel direct light needs (GatheredVertices::lights,
  // area_weight, area_direct), so that the window draws what `render --vertex-gather` draws.
  const GatheredVertices& gathered(int rays);
  double gather_seconds() const { return gathered_.seconds; }
  const SolverState& state() const { return solver_->state(); }
  // What else a solver on this session's mesh needs to be lit as its own is: the scene's sky
  // and sun, and the rays their visibility is cast against.
  SolverParams lighting() const;

  const Scene& scene() const { return scene_; }
  const RadiosityMesh& mesh() const { return *mesh_; }
  FormFactors& form_factors() { return *form_factors_; }
  std::size_t element_count() const { return mesh_->elements.size(); }
  std::size_t patch_count() const { return mesh_->patches.size(); }

 private:
  void rebuild(const RadiosityOptions& options);
  void rebuild_form_factors(const RadiosityOptions& options);
  void record_sample();

  const Scene& scene_;
  RadiosityOptions options_;
  std::vector<std::pair<int, SurfaceEdit>> edits_;  // in order, re-applied after a remesh
  // The hemicube's own context when none was current (tests, scripts); declared before the
  // form factors so that it outlives their GL objects. The mesh is on the heap because the
  // form factors and the solver keep references to it.
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<RadiosityMesh> mesh_;
  std::unique_ptr<RayQueries> rays_;
  float scene_radius_ = 1.0f;
  std::unique_ptr<FormFactors> form_factors_;
  std::unique_ptr<Solver> solver_;
  bool running_ = true;
  double solve_seconds_ = 0.0;
  double step_seconds_ = 0.0;  // a running mean, to stop before a step would overrun
  std::vector<ConvergenceSample> history_;
  std::uint64_t version_ = 0;  // counts changes to the solution, for the gather's cache
  struct {
    std::uint64_t version = ~std::uint64_t{0};
    int rays = 0;
    GatheredVertices vertices;
    double seconds = 0.0;
  } gathered_;
};

}  // namespace radlab
