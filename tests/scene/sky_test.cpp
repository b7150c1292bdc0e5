// The sky model (scene/sky.h): its closed-form irradiance against quadrature, its defaults, the
// sun's direction.

#include "scene/sky.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

namespace radlab {
namespace {

// ∫ L(w) max(0, n·w) dω by the midpoint rule over the upper hemisphere.
double quadrature(const Sky& sky, const glm::vec3& n) {
  constexpr int kTheta = 200, kPhi = 400;
  double sum = 0.0;
  for (int i = 0; i < kTheta; ++i) {
    const double theta = (i + 0.5) / kTheta * std::numbers::pi / 2;
    for (int j = 0; j < kPhi; ++j) {
      const double phi = (j + 0.5) / kPhi * 2 * std::numbers::pi;
      const glm::vec3 w(static_cast<float>(std::sin(theta) * std::cos(phi)),
                        static_cast<float>(std::cos(theta)),
                        static_cast<float>(std::sin(theta) * std::sin(phi)));
      const double c = glm::dot(n, w);
      if (c > 0.0) sum += sky.radiance(w) * c * std::sin(theta);
    }
  }
  return sum * (std::numbers::pi / 2 / kTheta) * (2 * std::numbers::pi / kPhi);
}

TEST(Sky, AnOpenHorizontalFloorReceivesOneWattBeneathEitherDefaultSky) {
  for (SkyModel model : {SkyModel::uniform, SkyModel::overcast}) {
    Sky sky;
    sky.model = model;
    EXPECT_NEAR(sky.unoccluded_irradiance(glm::vec3(0, 1, 0)), 1.0, 1e-6) << sky_model_name(model);
  }
  // With the zenith radiance given: π L and (7/9) π L_z.
  Sky uniform{SkyModel::uniform, 2.0f};
  EXPECT_NEAR(uniform.unoccluded_irradiance(glm::vec3(0, 1, 0)), 2 * std::numbers::pi, 1e-5);
  Sky overcast{SkyModel::overcast, 2.0f};
  EXPECT_NEAR(overcast.unoccluded_irradiance(glm::vec3(0, 1, 0)), 7.0 / 9.0 * std::numbers::pi * 2,
              1e-5);
  // The overcast sky is three times as bright at the zenith as at the horizon.
  EXPECT_NEAR(overcast.radiance(glm::vec3(0, 1, 0)), 2.0f, 1e-6f);
  EXPECT_NEAR(overcast.radiance(glm::normalize(glm::vec3(1, 1e-6f, 0))), 2.0f / 3, 1e-5f);
  EXPECT_EQ(overcast.radiance(glm::vec3(0, -1, 0)), 0.0f);
  EXPECT_EQ(Sky{}.radiance(glm::vec3(0, 1, 0)), 0.0f);
}

TEST(Sky, TiltedIrradianceAgreesWithQuadrature) {
  for (SkyModel model : {SkyModel::uniform, SkyModel::overcast}) {
    Sky sky;
    sky.model = model;
    for (float tilt : {0.0f, 0.4f, 1.0f, 1.5707963f, 2.2f, 3.0f}) {
      const glm::vec3 n(std::sin(tilt), std::cos(tilt), 0.0f);
      EXPECT_NEAR(sky.unoccluded_irradiance(n), quadrature(sky, n), 2e-4)
          << sky_model_name(model) << " tilt " << tilt;
    }
    EXPECT_NEAR(sky.unoccluded_irradiance(glm::vec3(0, -1, 0)), 0.0, 1e-12);
  }
}

TEST(Sky, TheSunStandsWhereItsAnglesSay) {
  Sun sun;
  sun.azimuth_deg = 0.0f;
  sun.elevation_deg = 90.0f;
  EXPECT_NEAR(sun.direction().y, 1.0f, 1e-6f);
  sun.elevation_deg = 0.0f;
  EXPECT_NEAR(glm::distance(sun.direction(), glm::vec3(0, 0, 1)), 0.0f, 1e-6f);  // +Z
  sun.azimuth_deg = 90.0f;
  EXPECT_NEAR(glm::distance(sun.direction(), glm::vec3(1, 0, 0)), 0.0f, 1e-6f);  // towards +X
  sun.elevation_deg = 30.0f;
  EXPECT_NEAR(sun.direction().y, 0.5f, 1e-6f);
  Sky sky;
  sky.model = SkyModel::uniform;
  sky.sun = sun;
  sky.sun.on = true;
  sky.sun.irradiance = 3.0f;
  EXPECT_NEAR(sky.max_irradiance(), 4.0, 1e-6);
}

TEST(Sky, ModelNamesRoundTrip) {
  for (SkyModel model : {SkyModel::none, SkyModel::uniform, SkyModel::overcast}) {
    SkyModel parsed = SkyModel::none;
    ASSERT_TRUE(parse_sky_model(sky_model_name(model), &parsed));
    EXPECT_EQ(parsed, model);
  }
  SkyModel parsed;
  EXPECT_FALSE(parse_sky_model("cloudy", &parsed));
}

}  // namespace
}  // namespace radlab
