#pragma once

#include <string>
#include <vector>

#include "raytrace/tracers/gouraud_frame.h"

namespace radlab {

// Where one `render --time-limit` run's time went, as its `stages:` line says.
struct RenderStages {
  bool parsed = false;
  double load = 0.0, mesh = 0.0, solve = 0.0, gather = 0.0, render = 0.0, total = 0.0;
  double predicted_render = 0.0;  // what time_budget's model had said of the render
  int supersample = 0;            // ss: ss × ss samples a pixel planned
  int samples_drawn = 0;          // of the ss², what the render's deadline let it draw
  double triangles = 0.0;
  int edge_supersample = 0;      // the emitters' edges drawn again at this × this (0: not)
  long long edge_pixels = 0;     // on this many pixels
  double drawn_triangles = 0.0;  // the display mesh's (the scene's where the line lacks it)
  // What drew the frame ("frame embree" at the line's end; GL where the line lacks it).
  FrameRenderer frame_renderer = FrameRenderer::opengl;
};

// Reads the `stages:` line out of a render's stdout; parsed stays false without one.
RenderStages parse_render_stages(const std::string& log);

// One run the cost model is fitted to: the scene and S it came from and its stages.
struct CostSample {
  std::string scene;
  double limit = 0.0;
  int width = 0, height = 0;
  RenderStages stages;
};

// The "Cost model" section of the report: time_budget's render and set-up models fitted by
// least squares (relative error, coefficients kept non-negative) to the bench's own runs of
// every scene, beside the coefficients the chooser uses, and how far each set predicts each
// scene (measured / predicted, the worst over S).
std::string cost_model_report(const std::vector<CostSample>& samples);
std::string cost_model_csv(const std::vector<CostSample>& samples);

// Non-negative least squares on the relative error: minimises Σ ((A x)_i / b_i − 1)² over x ≥ 0
// by dropping the most negative coefficient and solving again (an active set, enough for a
// handful of terms). A is row-major, rows × columns.
std::vector<double> fit_relative_nonnegative(const std::vector<double>& a,
                                             const std::vector<double>& b, int columns);

}  // namespace radlab
