#include "app/render_traced.h"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>

#include "app/pipeline/radiosity_field.h"
#include "app/pipeline/radiosity_pipeline.h"
#include "app/pipeline/time_budget.h"
#include "core/error.h"
#include "core/stopwatch.h"
#include "raytrace/diffuse_field.h"
#include "raytrace/trace_scene.h"
#include "raytrace/tracers/path_tracer.h"
#include "raytrace/tracers/tile_renderer.h"
#include "raytrace/tracers/whitted_tracer.h"

namespace radlab {
namespace {

bool has_translucent_surface(const Scene& scene) {
  for (const Surface& s : scene.surfaces)
    if (scene.materials[s.material].transmittance != glm::vec3(0.0f)) return true;
  return false;
}

// The radiosity solution as the ray tracer's diffuse field: per-vertex radiance (exitance / π)
// over the radiosity mesh, each triangle tagged with its scene surface. `indirect`: only what
// arrived beyond the emitters' and lights' first shot (the tracer adds that part itself).
//
// With --vertex-gather, the gathered vertices' values instead: their indirect part for the
// two-pass view, their totals for the Gouraud view, and (`reflected`: --diffuse gather) what
// they reflect, which the final gather then reads where its rays land.
DiffuseField diffuse_field(const Scene& scene, const RadiosityOptions& options,
                           std::chrono::steady_clock::time_point started, bool indirect,
                           bool reflected) {
  const RadiosityOutcome solved = solve_radiosity(scene, options, started);
  if (options.vertex_gather_rays > 0) {
    GatheredVertices g = gathered_vertices(scene, options, solved);
    DiffuseField field = radiosity_field(solved.mesh, solved.shown);
    field.vertex_radiance = reflected  ? g.reflected()
                            : indirect ? std::move(g.indirect)
                                       : std::move(g.total);
    field.triangle_radiance.clear();  // element totals: not what the gathered vertices hold
    return field;
  }
  if (!indirect) return radiosity_field(solved.mesh, solved.shown);
  return radiosity_field(solved.mesh, element_indirect(scene, options, solved));
}

// `spp` passes averaged, as render_image() makes them, but with --time-limit no pass starts
// after `deadline` (the first always runs, so there is an image). Returns the passes made.
int render_passes(const Integrator& integrator, const Camera& camera, const RenderOptions& options,
                  int spp, std::uint32_t seed,
                  std::optional<std::chrono::steady_clock::time_point> deadline, RayCounts* counts,
                  Image* image) {
  const PinholeCamera pinhole(camera, options.width, options.height);
  Image sum(options.width, options.height);
  int passes = 0;
  const Clock::time_point first = Clock::now();
  for (; passes < std::max(1, spp); ++passes) {
    // No pass starts that would end past the deadline, at the passes' mean time so far.
    if (passes > 0 && deadline) {
      const Clock::time_point now = Clock::now();
      if (now + (now - first) / passes >= *deadline) break;
    }
    render_pass(integrator, pinhole, seed, passes, &sum, counts);
  }
  const float scale = 1.0f / static_cast<float>(passes);
  for (glm::vec3& p : sum.pixels) p *= scale;
  *image = std::move(sum);
  return passes;
}

}  // namespace

// --mode raytrace (Whitted, with the diffuse term --diffuse asks for) or pathtrace.
Image render_traced(const Scene& scene, const Camera& camera, const RenderOptions& options,
                    std::chrono::steady_clock::time_point started) {
  TraceParams params = options.trace;
  DiffuseField field;
  const bool whitted = options.mode == RenderMode::raytrace;
  if (whitted && params.diffuse != DiffuseMode::direct) {
    const bool gather = params.diffuse == DiffuseMode::gather;
    // The final gather over gathered vertices reads their totals (translucent surfaces keep
    // their element values, which hold no vertex totals: there, the indirect field).
    params.gather_reads_field_total =
        gather && options.radiosity.vertex_gather_rays > 0 && !has_translucent_surface(scene);
    field = diffuse_field(scene, options.radiosity, started,
                          params.diffuse == DiffuseMode::radiosity || gather,
                          params.gather_reads_field_total);
  }
  const auto traced = std::chrono::steady_clock::now();
  const TraceScene trace_scene(scene, std::move(field));
  if (whitted && params.diffuse == DiffuseMode::direct)
    params.ambient = trace_scene.default_ambient();
  std::unique_ptr<Integrator> integrator;
  if (whitted)
    integrator = std::make_unique<WhittedTracer>(trace_scene, params);
  else
    integrator = std::make_unique<PathTracer>(trace_scene, params);
  RayCounts counts;
  // --time-limit bounds the whole render: the passes get what the load and any solve left,
  // less the file's and the exit's share.
  std::optional<std::chrono::steady_clock::time_point> deadline;
  if (options.time_limit_s > 0.0) {
    const double s = options.time_limit_s - exit_margin_seconds(options.time_limit_s);
    deadline = started + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                             std::chrono::duration<double>(std::max(s, 0.0)));
  }
  Image image;
  const int spp = render_passes(*integrator, camera, options, params.spp, params.seed, deadline,
                                &counts, &image);
  // Under --time-limit alone the passes run until the time is up by design: no warning then.
  if (spp < params.spp && !options.quality_from_time_limit) {
    std::fprintf(stderr, "warning: %s: --time-limit reached after %d of %d spp\n",
                 printable(options.scene).c_str(), spp, params.spp);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - traced).count();
  std::printf("traced %d spp in %.3f s: %.2f M rays/s (camera %llu, shadow %llu, secondary %llu)\n",
              spp, seconds, static_cast<double>(counts.total()) / seconds * 1e-6,
              static_cast<unsigned long long>(counts.camera),
              static_cast<unsigned long long>(counts.shadow),
              static_cast<unsigned long long>(counts.secondary));
  if (counts.non_finite > 0) {
    std::fprintf(stderr, "warning: %llu non-finite samples dropped\n",
                 static_cast<unsigned long long>(counts.non_finite));
  }
  return image;
}

}  // namespace radlab
