#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "app/cli_options.h"
#include "app/viewer/progressive_session.h"
#include "app/viewer/step_comparison.h"
#include "app/viewer/viewer_controls.h"
#include "core/display_transform.h"
#include "gl/renderer.h"

namespace radlab {

// The panels' column at the window's left, beside the picture (view_command.cpp lays the
// picture out right of it): the main panel is this wide less a margin on either side.
constexpr int kPanelStripWidth = 396;

// What the panels edit. The frame loop owns it, compares it with what is in effect and acts:
// radiosity options through ProgressiveSession::apply_options (which re-solves only what they
// invalidate), display settings directly (they never re-solve).
struct ViewerUiState {
  RadiosityOptions radiosity;
  Sky sky;  // the sky and sun panel's; the scene's once the frame loop has applied it
  DisplaySettings display;
  EdgeOverlay edges = EdgeOverlay::none;
  bool false_color = false;  // unshot power instead of radiosity
  std::string open_path;     // the "Open" field
  std::string message;       // the last error or note, shown until replaced
  int steps_to_run = 10;     // the "Run N steps" button
  bool raytraced = false;    // the R key: the Whitted view instead of the Gouraud one
  int raytrace_scale = 2;    // traced at 1/scale of the window's width and height
  std::string raytrace_status;

  // The step comparison strip: requested, then shown; a selected snapshot replaces the live
  // picture until "Live" is pressed.
  bool comparison_requested = false;
  int selected_snapshot = -1;
  bool close_comparison = false;  // its window was closed

  // Material edits from the surface table, for the frame loop to hand to the session.
  std::vector<std::pair<int, SurfaceEdit>> edits;
};

struct FrameStats {
  double frame_ms = 0.0;  // mean over the last frames
  double fps = 0.0;
  double solve_ms = 0.0;  // of the last frame
  double other_ms = 0.0;  // drawing, panels, input: mean
};

// The panels for one frame: Solver, Sky and sun, Display, Stats (with the live convergence plot),
// Surfaces and Step comparison. Button presses become requests in `controls`, like keys do. Must be
// called between GuiOverlay::begin_frame() and render().
void draw_viewer_panels(ViewerUiState* ui, ViewerControls* controls,
                        const ProgressiveSession& session, const FrameStats& stats,
                        const StepComparison* comparison,
                        const std::vector<std::uintptr_t>& thumbnails, int thumbnail_width,
                        int thumbnail_height);

}  // namespace radlab
