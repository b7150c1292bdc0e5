#pragma once

#include <limits>
#include <vector>

#include <glm/vec3.hpp>

#include "raytrace/trace_scene.h"

namespace radlab {

// A point on a surface where the radiance is wanted: a mesh vertex, nudged a little into its
// elements so that rays leaving it do not graze the neighbouring surfaces.
struct GatherPoint {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};  // the front of its surface
  int surface = 0;
};

struct VertexGatherParams {
  int gather_rays = 256;   // cosine-weighted rays per point, stratified
  int light_samples = 64;  // stratified shadow samples per area light at the point
  std::uint32_t seed = 0;
  // Filter the indirect estimates' noise across neighbouring vertices (radiosity/gather_filter.h;
  // applied by the caller that holds the mesh).
  bool filter = true;
  // > 0: the seconds the gather may take. Where the rays asked for would not fit, fewer rays and
  // light samples a point (fit_gather_to_budget), the same at every point.
  double budget_seconds = 0.0;
  // > gather_rays: where the pilot finds that the rays asked for leave part of the budget, more
  // rays a point up to this many, in half of what they leave (the rest stays for what follows
  // the gather: under render --time-limit, the frame's samples).
  int most_gather_rays = 0;
  // With most_gather_rays: the most that what follows the gather could spend beyond what was
  // planned for it (the frame's samples up to their cap). The rays take all the time left over
  // but that, and at least half of it (infinite: half, as before).
  double after_most_seconds = std::numeric_limits<double>::infinity();
  // Where a gather ray lands, read the field's interpolated vertex values as its indirect
  // light (a field of an earlier gather's vertex values: a further gather over a first one)
  // instead of its element values (a solve's). The direct light there is a shadow ray's
  // either way: vertex values blur a small light's shadows, which the rays would carry.
  bool hits_read_vertices = false;
  // false: the indirect part alone, `direct` and its shares left 0 (a further pass, which keeps
  // the first pass's direct light: its light samples were a third of the pass).
  bool direct = true;
};

// What a point reflects, in radiance (W·m⁻²·sr⁻¹), split as the two-pass view needs it.
struct GatheredRadiance {
  glm::vec3 direct{0.0f};    // ρ/π × the irradiance from lights and emitters, shadows exact
  glm::vec3 indirect{0.0f};  // ρ/π × the irradiance from everything else
  // The area lights' part of `direct`, and ρ/π × their visible share at the point (per
  // channel): area_direct = area_weight × their exact unoccluded irradiance. Interpolated
  // between points, the share times that irradiance recomputed exactly where it is shown
  // keeps the light's smooth falloff exact however coarse the points (Renderer's per-pixel
  // direct light). Where no area light faces the point, the share is taken as 1.
  glm::vec3 area_direct{0.0f};
  glm::vec3 area_weight{0.0f};
  glm::vec3 albedo{0.0f};  // ρ/π alone, which a share found elsewhere multiplies (per pixel)
  // The standard error of `indirect` (of its channels' mean), from the spread of its rays:
  // σ/√n over the n rays, which overstates a stratified gather's (each ray varies less within
  // its cell than over the hemisphere). What the gather filter takes for noise
  // (radiosity/gather_filter.h).
  float indirect_noise = 0.0f;
  // Most gather rays met back faces: the point lies under or inside other geometry (a floor
  // vertex beneath a box), where a point value means nothing to the surface around it.
  bool enclosed = false;
};

// Final gathering at points (Cohen & Wallace 1993, §9.3; Reichert 1992), where the radiosity
// method only has element averages: the direct light by stratified shadow rays, and the
// indirect light by cosine-weighted rays that add, where they land, that point's direct light
// (one shadow ray) and the field's indirect radiance (the element's own value, which keeps
// the solution's energy). `scene`'s field must hold the indirect radiance, with
// DiffuseField::triangle_radiance. Parallel over points; deterministic for a seed.
std::vector<GatheredRadiance> gather_at_points(const TraceScene& scene,
                                               const std::vector<GatherPoint>& points,
                                               const VertexGatherParams& params);

// A point's gather rays stratify its hemisphere one to a cell of a k × k or k × (k + 1) grid
// (1, 2, 4, 6, 9, 12, 16, 20, 25, 30, 36 …): the rectangles let a budget take the rays between
// two squares, where it had fallen back to the lower (23 rays' time left 16: the teapot box at
// fixed settings, the mean of three gather seeds, 16 / 20 / 25 / 30 / 36 / 42 / 49 rays 2.80 /
// 2.72 / 2.56 / 2.46 / 2.35 / 2.25 / 2.27 %).
struct GatherGrid {
  int rows = 1, columns = 1;
  int rays() const { return rows * columns; }
};
// The grid gather_at_points casts for `rays` asked: the smallest that holds them.
GatherGrid gather_grid(int rays);
int gather_grid_rays(int rays);
// The most rays a grid has within `rays` (at least 1).
int grid_rays_within(double rays);

// The params a gather over these points takes to stay within params.budget_seconds (what is
// left of it after this call): a pilot gathers at one point in 32 and times it, and where the
// whole would take longer, the gather rays (a grid's count, as gather_at_points rounds up to
// one) and the light samples scale down together, to at least one each. The costs are
// measured, not modelled, so they hold on any scene and any load. budget_seconds ≤ 0 or few
// points: params as they are.
VertexGatherParams fit_gather_to_budget(const TraceScene& scene,
                                        const std::vector<GatherPoint>& points,
                                        VertexGatherParams params);

// A further pass's rays, from the time the pass before took at its rays (measured, where the
// first pass's came from a pilot's estimate, which ran 1.3-1.5 times over what the pass then
// took: the teapot box's gather at S = 1 stopped at 36 rays with a third of its time unspent).
// `left`: what the passes still to run (`passes`, this one first) may take. As
// fit_gather_to_budget: the time about proportional to the rays (this pass casts no direct
// light, so it overestimates), the rays growing up to params.most_gather_rays into what is left
// but what follows the gather may still use (params.after_most_seconds: after the first
// pass's pilot, which kept at most half of its spare time for it, all of it where it is short:
// at S = 0.25 the Cornell box's further pass took the time of its per-pixel shadows), and
// fewer where `left` is short.
int refit_gather_rays(const VertexGatherParams& params, int fitted_rays, int last_rays,
                      double last_seconds, double left, int passes);

}  // namespace radlab
