#include "app/solve_command.h"

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "app/pipeline/radiosity_field.h"
#include "app/pipeline/radiosity_pipeline.h"
#include "app/pipeline/scene_setup.h"
#include "core/error.h"
#include "radiosity/radiosity_result.h"

namespace radlab {
namespace {

using json = nlohmann::ordered_json;

// The process's largest resident set so far (Linux reports kilobytes).
std::size_t peak_resident_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<std::size_t>(usage.ru_maxrss) * 1024;
}

json rgb(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }

// The light from outside: the sky's model, its zenith radiance in effect, the rays an element
// its visibility took, and the sun (null without one).
json sky_report(const Sky& sky, int rays) {
  json sun = nullptr;
  if (sky.sun.on) {
    sun = {{"azimuth_deg", sky.sun.azimuth_deg},
           {"elevation_deg", sky.sun.elevation_deg},
           {"irradiance", sky.sun.irradiance}};
  }
  return {{"model", sky_model_name(sky.model)},
          {"zenith_radiance", sky.has_sky() ? sky.zenith() : 0.0f},
          {"rays", rays},
          {"sun", sun}};
}

// The report is a contract (see the README): fields may be added, never renamed or dropped.
json make_report(const SolveOptions& options, const Scene& scene, const RadiosityOutcome& out,
                 double load_s, double total_s) {
  const RadiosityOptions& r = options.radiosity;
  json report;
  report["scene"] = options.scene;
  report["method"] = solver_method_name(out.method);  // what solved it, not what was asked
  report["form_factors"] = form_factor_method_name(r.form_factors);
  report["hemicube_res"] =
      r.form_factors == FormFactorMethod::hemicube ? json(r.hemicube_resolution) : json(nullptr);
  report["hemicube_jitter"] = r.form_factors == FormFactorMethod::hemicube && r.hemicube_jitter;
  report["ambient"] = r.ambient;
  report["overshooting"] = r.solver.overshooting;
  report["patches"] = out.mesh.patches.size();
  report["elements"] = out.mesh.elements.size();
  report["covered_elements"] = out.covered_elements;
  if (r.adaptive) {
    report["adaptive"] = {{"coarse_elements", out.coarse_elements},
                          {"split_elements", out.refined_elements},
                          {"threshold", r.refinement.threshold}};
  }
  if (r.solver.method == SolverMethod::hierarchical) {
    report["links"] = out.state.links;
    report["clusters"] = out.state.clusters;
    report["hierarchical"] = {{"threshold", r.solver.hierarchical_threshold},
                              {"link_rays", r.solver.link_rays},
                              {"nodes", out.state.nodes},
                              {"memory_bytes", out.state.hierarchy_bytes}};
  }
  report["sky"] = sky_report(scene.sky, r.solver.sky_rays);
  report["memory"] = {{"peak_rss_bytes", peak_resident_bytes()}};
  report["iterations"] = out.run.iterations;
  report["converged"] = out.run.converged;
  report["stopped_by"] = out.run.stopped_by;
  report["unshot_fraction"] = out.run.unshot_fraction;
  report["time_s"] = {{"load", load_s},
                      {"mesh", out.mesh_seconds},
                      {"solve", out.solve_seconds},
                      {"total", total_s}};
  report["power"] = {{"emitted", rgb(out.power.emitted)},
                     {"absorbed", rgb(out.power.absorbed)},
                     {"unshot", rgb(out.power.unshot)},
                     {"escaped", rgb(out.power.escaped)},
                     {"sky", rgb(out.state.sky_power)}};
  json surfaces = json::array();
  for (const SurfaceRadiosity& s : surface_radiosity(scene, out.mesh, out.shown)) {
    surfaces.push_back({{"name", s.name},
                        {"area", s.area},
                        {"emission", rgb(s.emission)},
                        {"reflectance", rgb(s.reflectance)},
                        {"radiosity", rgb(s.radiosity)},
                        {"min", rgb(s.min)},
                        {"max", rgb(s.max)}});
  }
  report["surfaces"] = surfaces;
  json history = json::array();
  for (const HistoryEntry& h : out.run.history) {
    history.push_back(
        {{"iteration", h.iteration}, {"time_s", h.time_s}, {"unshot_fraction", h.unshot_fraction}});
  }
  report["history"] = history;
  return report;
}

}  // namespace

int run_solve(const SolveOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  auto since_start = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  };
  Scene scene = load_scene_for_command(options.scene, options.max_triangles);
  apply_sky_options(&scene, options.sky);
  const double load_s = since_start();
  const RadiosityOutcome out = solve_radiosity(scene, options.radiosity, started);

  const json report = make_report(options, scene, out, load_s, since_start());
  std::ofstream file(options.report);
  if (!file) throw Error(options.report, "cannot open for writing");
  file << report.dump(1) << '\n';
  if (!file) throw Error(options.report, "write failed");
  if (!options.export_path.empty()) {
    std::vector<glm::vec3> gathered;
    if (options.radiosity.vertex_gather_rays > 0)
      gathered = gathered_vertices(scene, options.radiosity, out).total;
    write_baked_gltf(
        options.export_path,
        baked_surfaces(scene, out.mesh, out.shown, gathered.empty() ? nullptr : &gathered),
        scene.textures);
    std::printf("wrote %s\n", options.export_path.c_str());
  }
  std::printf("wrote %s (%s, %zu elements, %d iterations, unshot %.2g%s)\n", options.report.c_str(),
              solver_method_name(options.radiosity.solver.method), out.mesh.elements.size(),
              out.run.iterations, out.run.unshot_fraction,
              out.run.converged ? "" : ", not converged");
  return 0;
}

}  // namespace radlab
