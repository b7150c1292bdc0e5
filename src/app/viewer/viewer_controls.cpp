#include "app/viewer/viewer_controls.h"

namespace radlab {
namespace {

void handle_key(ViewerControls* c, const InputEvent& e) {
  if (!e.pressed) return;
  const bool control = (e.mods & InputEvent::mod_control) != 0;
  switch (e.key) {
    case InputEvent::key_q:
      c->quit = c->quit || control;
      break;
    case InputEvent::key_escape:
      c->quit = true;
      break;
    case InputEvent::key_f12:
      c->screenshot = true;
      break;
    case InputEvent::key_home:
      orbit_reset(&c->orbit);
      break;
    case InputEvent::key_space:
      c->toggle_running = true;
      break;
    case InputEvent::key_n:
      c->step = true;
      break;
    case InputEvent::key_backspace:
      c->reset = true;
      break;
    case InputEvent::key_r:
      c->raytrace = true;
      break;
    case InputEvent::key_tab:
      c->toggle_panels = true;
      break;
    default:
      break;
  }
}

void handle_button(ViewerControls* c, const InputEvent& e) {
  c->cursor_x = e.x;
  c->cursor_y = e.y;
  const bool shift = (e.mods & InputEvent::mod_shift) != 0;
  if (e.key == InputEvent::button_left) {
    // Shift-left pans, for trackpads and mice without a middle button.
    if (!e.pressed)
      c->rotating = c->panning = false;
    else if (shift)
      c->panning = true;
    else
      c->rotating = true;
  } else if (e.key == InputEvent::button_middle) {
    c->panning = e.pressed;
  }
}

void handle_motion(ViewerControls* c, const InputEvent& e, int viewport_height) {
  const auto dx = static_cast<float>(e.x - c->cursor_x);
  const auto dy = static_cast<float>(e.y - c->cursor_y);
  c->cursor_x = e.x;
  c->cursor_y = e.y;
  if (c->panning)
    orbit_pan(&c->orbit, dx, dy, viewport_height);
  else if (c->rotating)
    orbit_rotate(&c->orbit, dx, dy);
}

}  // namespace

void handle_input(ViewerControls* controls, const InputEvent& event, int viewport_height) {
  switch (event.type) {
    case InputEvent::Type::key:
      handle_key(controls, event);
      break;
    case InputEvent::Type::mouse_button:
      handle_button(controls, event);
      break;
    case InputEvent::Type::mouse_move:
      handle_motion(controls, event, viewport_height);
      break;
    case InputEvent::Type::scroll:
      orbit_zoom(&controls->orbit, static_cast<float>(event.y));
      break;
    case InputEvent::Type::drop:
      controls->open_paths.insert(controls->open_paths.end(), event.paths.begin(),
                                  event.paths.end());
      break;
    case InputEvent::Type::resize:
      break;
  }
}

bool gui_takes_event(const InputEvent& event, bool gui_wants_mouse, bool gui_wants_keyboard) {
  switch (event.type) {
    case InputEvent::Type::key:
      return gui_wants_keyboard;
    case InputEvent::Type::mouse_button:
      return gui_wants_mouse && event.pressed;
    case InputEvent::Type::scroll:
      return gui_wants_mouse;
    case InputEvent::Type::mouse_move:
    case InputEvent::Type::drop:
    case InputEvent::Type::resize:
      return false;
  }
  return false;
}

}  // namespace radlab
