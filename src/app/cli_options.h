#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <glm/vec3.hpp>

#include "core/display_transform.h"
#include "core/image_compare.h"

namespace radlab {

// One options struct per command, all filled by parse_command_line() and nowhere else.
// The command line is a contract that scripts rely on: extend it, never rename.

// Which camera to render through: a named glTF camera, an explicit eye/target, or the default
// (the scene's first camera, else one that frames the scene).
struct CameraOptions {
  std::string name;
  std::optional<glm::vec3> eye;
  std::optional<glm::vec3> target;
  std::optional<float> fov_degrees;  // vertical
};

enum class RenderMode { radiosity, raytrace, pathtrace, albedo };

struct ViewOptions {
  std::string scene;
  CameraOptions camera;
  int width = 1024;
  int height = 768;
  DisplaySettings display;
  int frames = 0;          // quit after this many frames (0: run until closed); for tests
  std::string screenshot;  // write the last frame here on exit
};

struct RenderOptions {
  std::string scene;
  std::string output;
  CameraOptions camera;
  int width = 512;
  int height = 512;
  RenderMode mode = RenderMode::albedo;  // radiosity once the solver lands (issue 3)
  DisplaySettings display;
  std::string compare;  // reference image, .png or .exr/.pfm
  CompareSettings compare_settings;
};

struct ParsedCommandLine {
  std::variant<std::monostate, ViewOptions, RenderOptions> command;
  int exit_code = 0;   // meaningful when command is monostate: help/version (0), usage (2)
  std::string output;  // what to print for help, version or a usage error
};

ParsedCommandLine parse_command_line(int argc, const char* const* argv);

const char* render_mode_name(RenderMode mode);

}  // namespace radlab
