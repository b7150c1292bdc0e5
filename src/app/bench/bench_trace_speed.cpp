#include "app/bench/bench_trace_speed.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "app/bench/bench_process.h"
#include "app/pipeline/scene_setup.h"
#include "raytrace/trace_scene.h"
#include "raytrace/tracers/tile_renderer.h"
#include "raytrace/tracers/whitted_tracer.h"
#include "scene/camera.h"
#include "scene/gltf/gltf_writer.h"

extern char** environ;

namespace radlab {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

void write_obj(const Scene& scene, const fs::path& path) {
  std::ofstream out(path);
  std::size_t base = 1;
  for (const Surface& s : scene.surfaces) {
    for (const glm::vec3& p : s.positions) out << "v " << p.x << " " << p.y << " " << p.z << "\n";
    for (const glm::uvec3& t : s.triangles)
      out << "f " << base + t.x << " " << base + t.y << " " << base + t.z << "\n";
    base += s.positions.size();
  }
}

// Runs Embree's viewer on the scene as an OBJ; its wall time, or < 0 with the reason.
double run_embree_viewer(const Scene& scene, const fs::path& dir, const std::string& stem, int size,
                         std::string* note) {
  const fs::path obj = dir / (stem + ".obj"), ppm = dir / (stem + "-embree.ppm");
  write_obj(scene, obj);
  const Camera c = default_camera(scene);
  auto vec = [](const glm::vec3& v) {
    return std::vector<std::string>{std::to_string(v.x), std::to_string(v.y), std::to_string(v.z)};
  };
  std::vector<std::string> args = {"viewer", "-i", obj.string()};
  for (const auto& [flag, v] : {std::pair{"--vp", c.eye}, {"--vi", c.target}, {"--vu", c.up}}) {
    args.push_back(flag);
    for (const std::string& x : vec(v)) args.push_back(x);
  }
  args.insert(args.end(), {"--fov", std::to_string(c.yfov * 180.0 / std::numbers::pi), "--size",
                           std::to_string(size), std::to_string(size), "-o", ppm.string()});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  const auto start = Clock::now();
  pid_t child = -1;
  const int spawned = posix_spawnp(&child, "viewer", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    *note = "Embree's viewer is not installed (apt-get install embree-tools)";
    return -1.0;
  }
  int status = 0;
  waitpid(child, &status, 0);
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !fs::exists(ppm)) {
    *note = "Embree's viewer failed on " + obj.filename().string();
    return -1.0;
  }
  return seconds;
}

// The scene with each emitting surface put out and a point light in its place, just in front of
// its area-weighted centre, of the on-axis intensity L·A of the Lambertian emitter it replaces:
// the Cornell box lit by one point light, as issue 14 measures the Whitted view.
Scene with_emitters_as_point_lights(const Scene& authored) {
  Scene scene = authored;
  std::vector<bool> emits(scene.materials.size());
  for (std::size_t m = 0; m < scene.materials.size(); ++m)
    emits[m] = scene.materials[m].emission != glm::vec3(0.0f);
  for (const Surface& s : authored.surfaces) {
    if (!emits[s.material]) continue;
    glm::vec3 centre(0.0f), area_normal(0.0f);
    float area = 0.0f;
    for (const glm::uvec3& t : s.triangles) {
      const glm::vec3 a = s.positions[t.x], b = s.positions[t.y], c = s.positions[t.z];
      const glm::vec3 n = 0.5f * glm::cross(b - a, c - a);
      const float da = glm::length(n);
      centre += da * (a + b + c) / 3.0f;
      area_normal += n;
      area += da;
    }
    if (area <= 0.0f) continue;
    Light light;
    light.name = s.name + " as a point light";
    const float normal_length = glm::length(area_normal);
    const glm::vec3 normal =
        normal_length > 0.0f ? area_normal / normal_length : glm::vec3(0.0f, -1.0f, 0.0f);
    light.position = centre / area + 0.01f * std::sqrt(area) * normal;
    light.color = scene.materials[s.material].emission;
    light.intensity = area;
    scene.lights.push_back(light);
  }
  for (std::size_t m = 0; m < scene.materials.size(); ++m)
    if (emits[m]) scene.materials[m].emission = glm::vec3(0.0f);
  return scene;
}

// One variant's three timings, the best of three runs each, alternating so that none of them
// gets the quieter moment.
TraceSpeed time_variant(const Scene& scene, const std::string& file, const std::string& lights,
                        const BenchOptions& options) {
  TraceSpeed row;
  row.scene = file;
  row.lights = lights;
  row.size = options.quick ? 256 : 2048;
  const std::string stem = fs::path(file).stem().string();
  const std::string size = std::to_string(row.size) + "x" + std::to_string(row.size);
  const std::string png = (fs::path(options.out) / (stem + "-whitted.png")).string();
  for (int run = 0; run < 3; ++run) {
    const auto start = Clock::now();
    const TraceScene trace_scene(scene);
    TraceParams params;
    params.diffuse = DiffuseMode::direct;
    params.light_samples = 1;
    params.ambient = trace_scene.default_ambient();
    const WhittedTracer tracer(trace_scene, params);
    RayCounts counts;
    render_image(tracer, default_camera(scene), row.size, row.size, 1, 0, &counts);
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    if (run == 0 || seconds < row.seconds) row.seconds = seconds;
    row.rays_per_second = static_cast<double>(counts.total()) / row.seconds;
    row.camera_rays = counts.camera;
    row.shadow_rays = counts.shadow;
    const double process =
        run_radlab_process({"render", file, "-o", png, "--size", size, "--mode", "raytrace",
                            "--diffuse", "direct", "--light-samples", "1"});
    if (process >= 0.0 && (row.process_seconds < 0.0 || process < row.process_seconds))
      row.process_seconds = process;
    const double embree = run_embree_viewer(scene, options.out, stem, row.size, &row.embree_note);
    if (embree < 0.0) {
      row.embree_seconds = embree;
      continue;
    }
    if (row.embree_seconds < 0.0 || embree < row.embree_seconds) row.embree_seconds = embree;
  }
  return row;
}

}  // namespace

std::vector<TraceSpeed> measure_trace_speed(const std::string& path, const BenchOptions& options) {
  const Scene scene = load_scene_for_command(path, options.max_triangles);
  std::vector<TraceSpeed> rows = {time_variant(scene, path, "as authored", options)};
  const Scene point_lit = with_emitters_as_point_lights(scene);
  if (point_lit.lights.size() > scene.lights.size()) {
    // The process reads a file: the point-lit scene is written next to the report.
    const std::string file =
        (fs::path(options.out) / (fs::path(path).stem().string() + "-point-lights.glb")).string();
    write_scene_gltf(point_lit, file);
    rows.push_back(time_variant(point_lit, file, "emitters as point lights", options));
  }
  return rows;
}

std::string trace_speed_report(const std::vector<TraceSpeed>& rows) {
  std::string md =
      "# Ray tracer speed\n\nA `--diffuse direct` Whitted frame (primary rays plus one shadow "
      "ray to each light and emitter a pixel) against Embree's tutorial viewer on the same "
      "scene, camera and size (its whole process; it traces no shadow rays). *frame*: the BVH "
      "build and the frame in this process; *process*: the whole `radlab render SCENE -o x.png "
      "--mode raytrace --diffuse direct --light-samples 1` (load, frame, PNG). Each variant also "
      "runs with its emitters replaced by point lights. Goal: at most 2x the viewer's time.\n\n"
      "| scene | lights | size | frame s | M rays/s | camera rays | shadow rays | process s | "
      "Embree viewer s | frame ratio | process ratio |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|\n";
  auto seconds = [](double s) {
    return s < 0.0 ? std::string("-") : std::to_string(s).substr(0, 5);
  };
  auto ratio = [](double a, double b) {
    return a < 0.0 || b <= 0.0 ? std::string("-") : std::to_string(a / b).substr(0, 4) + "x";
  };
  for (const TraceSpeed& r : rows) {
    char line[768];
    std::snprintf(
        line, sizeof line, "| %s | %s | %d² | %.3f | %.1f | %llu | %llu | %s | %s | %s | %s |\n",
        fs::path(r.scene).filename().c_str(), r.lights.c_str(), r.size, r.seconds,
        r.rays_per_second * 1e-6, r.camera_rays, r.shadow_rays, seconds(r.process_seconds).c_str(),
        r.embree_seconds < 0.0 ? r.embree_note.c_str() : seconds(r.embree_seconds).c_str(),
        ratio(r.seconds, r.embree_seconds).c_str(),
        ratio(r.process_seconds, r.embree_seconds).c_str());
    md += line;
  }
  return md + "\n";
}

}  // namespace radlab
