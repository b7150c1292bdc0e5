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

#include "app/pipeline/scene_setup.h"
#include "raytrace/tile_renderer.h"
#include "raytrace/trace_scene.h"
#include "raytrace/whitted_tracer.h"
#include "scene/camera.h"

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

}  // namespace

TraceSpeed measure_trace_speed(const std::string& path, const BenchOptions& options) {
  TraceSpeed row;
  row.scene = path;
  row.size = options.quick ? 256 : 2048;
  const Scene scene = load_scene_for_command(path, options.max_triangles);
  // The best of three runs each, alternating, so that neither side gets the quieter moment.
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
    const double embree = run_embree_viewer(scene, options.out, fs::path(path).stem().string(),
                                            row.size, &row.embree_note);
    if (embree < 0.0) {
      row.embree_seconds = embree;
      continue;
    }
    if (row.embree_seconds < 0.0 || embree < row.embree_seconds) row.embree_seconds = embree;
  }
  return row;
}

std::string trace_speed_report(const std::vector<TraceSpeed>& rows) {
  std::string md =
      "# Ray tracer speed\n\nA `--diffuse direct` Whitted frame (primary rays plus a shadow ray "
      "to each light and emitter a pixel), BVH build included, against Embree's tutorial "
      "viewer on the same scene, camera and size (its whole process; it traces no shadow "
      "rays). Goal: at most 2x its time.\n\n"
      "| scene | size | radlab s | M rays/s | camera rays | shadow rays | Embree viewer s | "
      "ratio |\n|---|---|---|---|---|---|---|---|\n";
  for (const TraceSpeed& r : rows) {
    char line[512];
    std::snprintf(line, sizeof line, "| %s | %d² | %.3f | %.1f | %llu | %llu | %s | %s |\n",
                  fs::path(r.scene).filename().c_str(), r.size, r.seconds, r.rays_per_second * 1e-6,
                  r.camera_rays, r.shadow_rays,
                  r.embree_seconds < 0.0 ? r.embree_note.c_str()
                                         : std::to_string(r.embree_seconds).substr(0, 5).c_str(),
                  r.embree_seconds < 0.0
                      ? "-"
                      : (std::to_string(r.seconds / r.embree_seconds).substr(0, 4) + "x").c_str());
    md += line;
  }
  return md + "\n";
}

}  // namespace radlab
