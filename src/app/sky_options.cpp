#include "app/sky_options.h"

#include <cmath>
#include <sstream>

#include <CLI/CLI.hpp>

namespace radlab {

void add_sky_options(CLI::App* app, SkyStrings* s) {
  app->add_option("--sky", s->sky,
                  "Light from a sky at infinity (+Y up): uniform, overcast (CIE) or none "
                  "(default: uniform when the scene has no emitter and no light, else none)");
  app->add_option("--sky-radiance", s->radiance,
                  "The sky's zenith radiance in W/(m2 sr) (default 1/pi uniform, 9/(7 pi) "
                  "overcast: an open horizontal floor receives 1 W/m2)");
  app->add_option("--sun", s->sun,
                  "A distant sun AZIMUTH,ELEVATION[,IRRADIANCE]: degrees from +Z towards +X and "
                  "above the horizon; W/m2 on a surface facing it (default 1)");
}

namespace {

// "AZ,EL" or "AZ,EL,E".
bool parse_sun(const std::string& text, Sun* sun) {
  std::istringstream in(text);
  float azimuth = 0.0f, elevation = 0.0f, irradiance = 1.0f;
  char comma = 0;
  if (!(in >> azimuth >> comma >> elevation) || comma != ',') return false;
  in >> std::ws;
  if (!in.eof()) {
    comma = 0;
    if (!(in >> comma >> irradiance) || comma != ',') return false;
    in >> std::ws;
    if (!in.eof()) return false;
  }
  if (!std::isfinite(azimuth) || std::fabs(azimuth) > 360.0f) return false;
  if (!(elevation >= 0.0f && elevation <= 90.0f)) return false;
  if (!(irradiance >= 0.0f && irradiance <= 1e6f)) return false;
  sun->on = true;
  sun->azimuth_deg = azimuth;
  sun->elevation_deg = elevation;
  sun->irradiance = irradiance;
  return true;
}

}  // namespace

std::string finish_sky_options(const SkyStrings& s, SkyOptions* o) {
  if (!s.sky.empty()) {
    SkyModel model;
    if (!parse_sky_model(s.sky, &model)) return "--sky must be uniform, overcast or none";
    o->model = model;
  }
  if (s.radiance) {
    if (!(*s.radiance > 0.0f && *s.radiance <= 1e6f))
      return "--sky-radiance must be > 0 and at most 1e6";
    o->zenith_radiance = *s.radiance;
  }
  if (!s.sun.empty() && !parse_sun(s.sun, &o->sun)) {
    return "--sun must be AZIMUTH,ELEVATION[,IRRADIANCE]: degrees within +-360, 0 to 90, and "
           "W/m2 from 0 to 1e6";
  }
  return "";
}

bool scene_has_light(const Scene& scene) {
  if (!scene.lights.empty()) return true;
  for (const Surface& s : scene.surfaces) {
    if (s.material >= 0 && s.material < static_cast<int>(scene.materials.size()) &&
        scene.materials[s.material].emits())
      return true;
  }
  return false;
}

Sky resolve_sky(const Scene& scene, const SkyOptions& options, std::string* note) {
  Sky sky;
  sky.zenith_radiance = options.zenith_radiance;
  sky.sun = options.sun;
  const bool automatic = !options.model && !scene_has_light(scene);
  sky.model = options.model ? *options.model : automatic ? SkyModel::uniform : SkyModel::none;
  if (note) {
    note->clear();
    if (automatic)
      *note = "the scene has no emitter and no light: lit by a uniform sky (--sky none: unlit)";
  }
  return sky;
}

}  // namespace radlab
