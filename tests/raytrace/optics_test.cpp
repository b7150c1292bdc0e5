#include "raytrace/optics.h"

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace radlab {
namespace {

TEST(Optics, SnellDirectionObeysSnellsLawInThePlaneOfIncidence) {
  const glm::vec3 n(0.0f, 0.0f, 1.0f);
  for (float degrees : {0.0f, 10.0f, 30.0f, 60.0f, 85.0f}) {
    const float a = glm::radians(degrees);
    const glm::vec3 i(std::sin(a), 0.0f, -std::cos(a));
    glm::vec3 t;
    ASSERT_TRUE(refract_direction(i, n, 1.0f / 1.5f, &t));
    EXPECT_NEAR(glm::length(t), 1.0f, 1e-6f);
    EXPECT_NEAR(t.x * 1.5f, i.x, 1e-6f) << degrees;  // n1 sin θ1 = n2 sin θ2
    EXPECT_LT(t.z, 0.0f);                            // goes through
    EXPECT_NEAR(t.y, 0.0f, 1e-7f);
  }
}

TEST(Optics, TotalInternalReflectionPastTheCriticalAngle) {
  const glm::vec3 n(0.0f, 0.0f, 1.0f);  // facing the glass side the ray comes from
  const float critical = std::asin(1.0f / 1.5f);
  glm::vec3 t;
  for (float a : {critical - 0.01f, critical + 0.01f}) {
    const glm::vec3 i(std::sin(a), 0.0f, -std::cos(a));
    EXPECT_EQ(refract_direction(i, n, 1.5f, &t), a < critical);
    EXPECT_EQ(fresnel_dielectric(std::cos(a), 1.5f) == 1.0f, a >= critical);
  }
}

TEST(Optics, FresnelAtNormalIncidenceIsTheClassicalR) {
  for (float n : {1.333f, 1.5f, 2.4f}) {
    const float r = ((n - 1.0f) / (n + 1.0f)) * ((n - 1.0f) / (n + 1.0f));
    EXPECT_NEAR(fresnel_dielectric(1.0f, 1.0f / n), r, 1e-6f);
    EXPECT_NEAR(fresnel_dielectric(1.0f, n), r, 1e-6f);  // the same from inside
  }
  EXPECT_NEAR(fresnel_dielectric(0.0f, 1.0f / 1.5f), 1.0f, 1e-6f);  // grazing
}

TEST(Optics, MirrorKeepsTheAngle) {
  const glm::vec3 n(0.0f, 1.0f, 0.0f);
  const glm::vec3 i = glm::normalize(glm::vec3(1.0f, -2.0f, 0.5f));
  const glm::vec3 r = reflect_direction(i, n);
  EXPECT_NEAR(r.y, -i.y, 1e-6f);
  EXPECT_NEAR(r.x, i.x, 1e-6f);
  EXPECT_EQ(schlick(glm::vec3(0.9f), 1.0f), glm::vec3(0.9f));
}

}  // namespace
}  // namespace radlab
