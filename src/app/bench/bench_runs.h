#pragma once

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "app/cli_options.h"
#include "core/image.h"
#include "gl/headless_renderer.h"
#include "raytrace/trace_params.h"
#include "scene/scene.h"

namespace radlab {

// The error-against-time suite of `radlab bench`: a grid of configurations, each run from
// loading the scene to an image, with the error measured at checkpoints along the way.

// The best available truth for a scene: a reference image (Mitsuba's, or the built-in path
// tracer's), and the closed-form mean radiance of the surfaces whose glTF extras carry one.
struct BenchTruth {
  Image reference;           // empty when there is none
  std::string reference_of;  // where it came from, for the report
  bool has_analytic = false;
};

enum class BenchKind { radiosity, two_pass, pathtrace };
const char* bench_kind_name(BenchKind kind);

struct BenchConfig {
  std::string name;
  std::string family;  // the plot's series: configurations that differ only in mesh size
  BenchKind kind = BenchKind::radiosity;
  RadiosityOptions radiosity;
  // Radiosity: an image at each of these unshot (or residual) fractions, until the last.
  std::vector<double> tolerances;
  // Two-pass and path tracing: an image at each of these samples per pixel.
  std::vector<int> spp;
  // The Gouraud view: N × N samples a pixel, as `render --supersample N`, when there is a
  // reference image to match its box pixel filter.
  int supersample = 16;
  TraceParams trace;
};

// One measurement: where a configuration stood at one checkpoint.
struct BenchPoint {
  std::string scene, config, family;
  BenchKind kind = BenchKind::radiosity;
  RadiosityOptions radiosity;
  std::size_t elements = 0;
  int steps = 0;
  double tolerance = 0.0;  // the checkpoint reached (radiosity, two-pass)
  int spp = 0;
  int supersample = 1;  // the Gouraud view's samples a pixel, across
  DiffuseMode trace_diffuse =
      DiffuseMode::radiosity;  // two-pass: where its diffuse term comes from
  double seconds = 0.0;        // load → this image, everything included
  double image_seconds = 0.0;  // of which making the image from the solution (per view)
  double solve_seconds = 0.0;  // of which load, mesh and solve (view-independent)
  // Each view after the first, the solution kept: a Gouraud redraw with the mesh on the GPU,
  // a traced image (image_seconds), or a whole path-traced run.
  double view_seconds = 0.0;
  std::size_t memory_bytes = 0;  // mesh, solver state and matrix
  static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  double display_error = kNone;    // display-referred relative RMSE against the reference
  double unclamped_error = kNone;  // relative RMSE, unclamped
  double surface_error = kNone;    // largest relative error of an analytic surface's mean
};

// The grid for a scene: the full one (minutes), or a quick one for tests (seconds).
std::vector<BenchConfig> bench_grid(const Scene& scene, const BenchTruth& truth, bool quick);

// Runs one configuration on the scene at `path`, images `size` × `size` (supersampled 4 × 4 for
// the Gouraud view, to match a box pixel filter). At most `time_cap` seconds of it. The
// renderer's context serves the hemicube too.
std::vector<BenchPoint> run_bench_config(const std::string& path, const BenchConfig& config,
                                         const BenchTruth& truth, HeadlessRenderer& renderer,
                                         int size, double time_cap, std::size_t max_triangles);

}  // namespace radlab
