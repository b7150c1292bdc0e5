#pragma once

#include <string>
#include <vector>

#include "app/viewer/orbit_camera.h"
#include "gl/window.h"

namespace radlab {

// What the viewer's input does, as plain state: the frame loop feeds it events and then acts
// on the requests it raised. No GL, so tests drive it with synthetic events.
struct ViewerControls {
  OrbitCamera orbit;
  bool rotating = false;
  bool panning = false;
  double cursor_x = 0.0, cursor_y = 0.0;

  // Requests for the frame loop, cleared by it once handled.
  bool quit = false;
  bool screenshot = false;
  bool toggle_running = false;          // Space
  bool step = false;                    // N
  bool reset = false;                   // Backspace
  bool raytrace = false;                // R
  int steps_requested = 0;              // the panel's "Run N steps"
  bool toggle_panels = false;           // Tab
  std::vector<std::string> open_paths;  // dropped files
};

void handle_input(ViewerControls* controls, const InputEvent& event, int viewport_height);

// Whether an event belongs to the GUI panels rather than to the viewer: presses and wheel
// turns over a panel, keys while a panel has the keyboard. Releases and motion always reach
// the viewer, so a drag that began over the scene ends cleanly even over a panel.
bool gui_takes_event(const InputEvent& event, bool gui_wants_mouse, bool gui_wants_keyboard);

}  // namespace radlab
