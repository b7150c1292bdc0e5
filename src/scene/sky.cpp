#include "scene/sky.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace radlab {

const char* sky_model_name(SkyModel model) {
  switch (model) {
    case SkyModel::none:
      return "none";
    case SkyModel::uniform:
      return "uniform";
    case SkyModel::overcast:
      return "overcast";
  }
  return "?";
}

bool parse_sky_model(const std::string& text, SkyModel* model) {
  for (SkyModel m : {SkyModel::none, SkyModel::uniform, SkyModel::overcast}) {
    if (text == sky_model_name(m)) {
      *model = m;
      return true;
    }
  }
  return false;
}

glm::vec3 Sun::direction() const {
  const float a = glm::radians(azimuth_deg), e = glm::radians(elevation_deg);
  return glm::normalize(
      glm::vec3(std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a)));
}

float default_zenith_radiance(SkyModel model) {
  switch (model) {
    case SkyModel::none:
      return 0.0f;
    case SkyModel::uniform:
      return std::numbers::inv_pi_v<float>;
    case SkyModel::overcast:
      return 9.0f / 7.0f * std::numbers::inv_pi_v<float>;
  }
  return 0.0f;
}

float Sky::zenith() const {
  return zenith_radiance > 0.0f ? zenith_radiance : default_zenith_radiance(model);
}

float Sky::radiance(const glm::vec3& w) const {
  if (!has_sky() || !(w.y > 0.0f)) return 0.0f;
  const float l = zenith();
  return model == SkyModel::overcast ? l * (1.0f + 2.0f * w.y) / 3.0f : l;
}

double Sky::unoccluded_irradiance(const glm::vec3& n) const {
  if (!has_sky()) return 0.0;
  // With α the normal's angle from the zenith, over the upper hemisphere:
  //   ∫ max(0, n·w) dω = π (1 + cos α) / 2,
  //   ∫ max(0, n·w) cos θ dω = (2/3) ((π − α) cos α + sin α),
  // the second the overlap of two cosine lobes α apart.
  const double c = std::clamp(static_cast<double>(n.y), -1.0, 1.0);
  const double pi = std::numbers::pi;
  const double lobe = pi * (1.0 + c) / 2.0;
  const double l = zenith();
  if (model == SkyModel::uniform) return l * lobe;
  const double alpha = std::acos(c);
  const double overlap = 2.0 / 3.0 * ((pi - alpha) * c + std::sin(alpha));
  return l / 3.0 * (lobe + 2.0 * overlap);
}

double Sky::max_irradiance() const {
  return unoccluded_irradiance(glm::vec3(0.0f, 1.0f, 0.0f)) + (sun.on ? sun.irradiance : 0.0);
}

bool Sky::operator==(const Sky& o) const {
  return model == o.model && zenith_radiance == o.zenith_radiance && sun.on == o.sun.on &&
         sun.azimuth_deg == o.sun.azimuth_deg && sun.elevation_deg == o.sun.elevation_deg &&
         sun.irradiance == o.sun.irradiance;
}

}  // namespace radlab
