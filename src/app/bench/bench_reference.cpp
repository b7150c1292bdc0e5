#include "app/bench/bench_reference.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/image_error.h"
#include "core/image_io.h"
#include "raytrace/trace_scene.h"
#include "raytrace/tracers/path_tracer.h"
#include "raytrace/tracers/tile_renderer.h"
#include "scene/camera.h"

namespace radlab {
namespace {

namespace fs = std::filesystem;

std::string describe(const fs::path& sidecar) {
  std::ifstream in(sidecar);
  if (!in) return "no description (" + sidecar.filename().string() + " is missing)";
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.contains("renderer")) return "no description (unreadable sidecar)";
  std::string text = j["renderer"].get<std::string>();
  if (j.contains("spp")) text += ", " + std::to_string(j["spp"].get<long long>()) + " spp";
  if (j.contains("noise_display")) {
    char noise[64];
    std::snprintf(noise, sizeof noise, ", own noise %.2f %% display-referred",
                  100.0 * j["noise_display"].get<double>());
    text += noise;
  }
  return text;
}

// The built-in path tracer, unbiased: two independent halves, so that the reference's own
// noise can be stated (the mean of two halves has about half their difference's RMSE).
Image path_traced_reference(const Scene& scene, int size, int spp, double* noise, double* seconds) {
  const auto start = std::chrono::steady_clock::now();
  const TraceScene trace_scene(scene);
  TraceParams params;
  params.max_depth = 1 << 20;
  const PathTracer tracer(trace_scene, params);
  const Camera camera = default_camera(scene);
  const int half = std::max(1, spp / 2);
  const Image a = render_image(tracer, camera, size, size, half, 1);
  const Image b = render_image(tracer, camera, size, size, half, 2);
  Image mean(size, size);
  for (std::size_t i = 0; i < mean.pixels.size(); ++i)
    mean.pixels[i] = 0.5f * (a.pixels[i] + b.pixels[i]);
  *noise = 0.5 * image_error(a, b).display_relative_rmse;
  *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return mean;
}

}  // namespace

BenchTruth find_bench_truth(const std::string& path, const Scene& scene,
                            const BenchOptions& options) {
  BenchTruth truth;
  for (const Surface& s : scene.surfaces) truth.has_analytic |= s.analytic_radiance.has_value();
  const int size = options.size;
  auto check_size = [&](const Image& image, const std::string& file) {
    if (image.width != size || image.height != size) {
      throw Error(file, "reference is " + std::to_string(image.width) + "x" +
                            std::to_string(image.height) + ", the bench renders " +
                            std::to_string(size) + "x" + std::to_string(size) + " (use --size)");
    }
  };
  if (!options.reference.empty()) {
    truth.reference = read_linear_image(options.reference);
    check_size(truth.reference, options.reference);
    truth.reference_of = options.reference;
    return truth;
  }
  if (truth.has_analytic) {
    truth.reference_of = "closed-form surface radiance (glTF extras)";
    return truth;
  }
  const fs::path scene_path(path);
  const std::string stem = scene_path.stem().string() + ".ref-" + std::to_string(size);
  const fs::path cached = scene_path.parent_path() / (stem + ".exr");
  if (fs::exists(cached) && !options.regenerate_reference) {
    truth.reference = read_linear_image(cached.string());
    check_size(truth.reference, cached.string());
    truth.reference_of =
        cached.filename().string() + ": " + describe(scene_path.parent_path() / (stem + ".json"));
    return truth;
  }
  // None cached: the path tracer makes one.
  const fs::path folder =
      options.regenerate_reference ? scene_path.parent_path() : fs::path(options.out);
  std::fprintf(stderr, "bench: path-tracing a %dx%d reference for %s at %d spp\n", size, size,
               scene_path.filename().c_str(), options.reference_spp);
  double noise = 0.0, seconds = 0.0;
  truth.reference = path_traced_reference(scene, size, options.reference_spp, &noise, &seconds);
  const fs::path out = folder / (stem + ".exr");
  write_linear_image(out.string(), truth.reference);
  nlohmann::json j;
  j["renderer"] = "radlab pathtrace (two independent halves averaged)";
  j["spp"] = 2 * std::max(1, options.reference_spp / 2);
  j["noise_display"] = noise;
  j["seconds"] = seconds;
  std::ofstream(folder / (stem + ".json")) << j.dump(2) << "\n";
  truth.reference_of = out.string() + ": " + describe(folder / (stem + ".json"));
  return truth;
}

}  // namespace radlab
