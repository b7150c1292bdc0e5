#include "app/render_traced.h"

#include <algorithm>
#include <cmath>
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
#include "raytrace/tracers/first_gather_cache.h"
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

// The passes so far: their sum, and when the first began.
struct Passes {
  Image sum;
  int done = 0;
  Clock::time_point first{};
};

// Adds passes (at `visibility` camera rays a pixel each, render_pass) until `until` have been
// made, but with --time-limit no pass starts that would end past `deadline`, at the passes'
// mean time so far (the first always runs, so there is an image).
void add_passes(const Integrator& integrator, const PinholeCamera& camera, std::uint32_t seed,
                int visibility, int until,
                std::optional<std::chrono::steady_clock::time_point> deadline, RayCounts* counts,
                Passes* passes) {
  if (passes->done == 0) passes->first = Clock::now();
  for (; passes->done < std::max(1, until); ++passes->done) {
    if (passes->done > 0 && deadline) {
      const Clock::time_point now = Clock::now();
      if (now + (now - passes->first) / passes->done >= *deadline) break;
    }
    render_pass(integrator, camera, seed, passes->done, &passes->sum, counts, visibility);
  }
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
  WhittedTracer* tracer = nullptr;
  if (whitted) {
    auto w = std::make_unique<WhittedTracer>(trace_scene, params);
    tracer = w.get();
    integrator = std::move(w);
  } else {
    integrator = std::make_unique<PathTracer>(trace_scene, params);
  }
  RayCounts counts;
  // --time-limit bounds the whole render: the passes get what the load and any solve left,
  // less the file's and the exit's share.
  std::optional<std::chrono::steady_clock::time_point> deadline;
  if (options.time_limit_s > 0.0) {
    const double s = options.time_limit_s - exit_margin_seconds(options.time_limit_s);
    deadline = started + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                             std::chrono::duration<double>(std::max(s, 0.0)));
  }
  const PinholeCamera pinhole(camera, options.width, options.height);
  Passes passes{Image(options.width, options.height), 0, {}};
  int visibility = params.visibility_samples;
  IrradianceCache cache;
  const bool gathers = tracer && params.diffuse == DiffuseMode::gather;
  auto make_cache = [&](int rays, double budget_seconds, const char* why) {
    IrradianceCacheParams cache_params;
    cache_params.rays = rays;
    cache_params.budget_seconds = budget_seconds;
    const Clock::time_point start = Clock::now();
    RayCounts made;
    cache = build_irradiance_cache(*tracer, pinhole, cache_params, &made);
    tracer->use_irradiance_cache(&cache);
    counts.add(made);
    std::printf("irradiance cache: %zu records of %d rays in %.3f s%s\n", cache.size(), rays,
                seconds_since(start), why);
  };
  if (gathers && params.irradiance_cache_rays > 0)
    make_cache(params.irradiance_cache_rays, 0.0, "");
  if (gathers && options.cache_from_time_limit && deadline) {
    // The first pass says how many the time leaves, and so how many gather rays a pixel.
    add_passes(*integrator, pinhole, params.seed, visibility, 1, deadline, &counts, &passes);
    const double pass_seconds = seconds_since(passes.first);
    const double left =
        std::chrono::duration<double>(*deadline - std::chrono::steady_clock::now()).count();
    if (irradiance_cache_pays(pass_seconds, left, params.gather_rays)) {
      const double rays_a_pixel =
          predicted_gather_rays_a_pixel(pass_seconds, left, params.gather_rays);
      char why[160];
      std::snprintf(why, sizeof why,
                    " (the passes would have left about %.0f gather rays a pixel), then %d camera "
                    "rays a pixel a pass",
                    rays_a_pixel, kCachedVisibilitySamples);
      make_cache(kCacheRecordRays, kCacheTimeShare * left, why);
      visibility = kCachedVisibilitySamples;
      // The first pass only measured: its own few gather rays a pixel would stay in the mean
      // as grain (the furnished room at S = 0.5, kept: 4.2 %, dropped: 3.4 %).
      passes = Passes{Image(options.width, options.height), 0, {}};
    }
  }
  add_passes(*integrator, pinhole, params.seed, visibility, params.spp, deadline, &counts, &passes);
  const int spp = passes.done;
  Image image = std::move(passes.sum);
  const float scale = 1.0f / static_cast<float>(spp);
  for (glm::vec3& p : image.pixels) p *= scale;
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
