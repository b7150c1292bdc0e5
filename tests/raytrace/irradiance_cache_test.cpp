#include "raytrace/tracers/irradiance_cache.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>

#include "raytrace/low_discrepancy.h"
#include "scene/sky.h"

namespace radlab {
namespace {

IrradianceRecord record_at(glm::vec3 position, float radiance, float radius = 1.0f,
                           int surface = 0) {
  IrradianceRecord r;
  r.position = position;
  r.normal = glm::vec3(0.0f, 0.0f, 1.0f);
  r.radiance = glm::vec3(radiance);
  r.radius = radius;
  r.surface = surface;
  return r;
}

TEST(IrradianceCache, ARecordServesPointsWithinItsReachOnItsOwnSurfaceOnly) {
  IrradianceCache cache(0.25f);
  cache.add(record_at({0, 0, 0}, 2.0f));
  cache.rebuild();
  const glm::vec3 up(0, 0, 1);
  glm::vec3 l(0.0f);
  ASSERT_TRUE(cache.lookup({0.1f, 0, 0}, up, 0, &l));
  EXPECT_FLOAT_EQ(l.x, 2.0f);
  EXPECT_FALSE(cache.lookup({0.3f, 0, 0}, up, 0, &l));  // |x − xᵢ|/R = 0.3 > a
  EXPECT_FALSE(cache.lookup({0.1f, 0, 0}, up, 1, &l));  // another surface
  // Turned 30°: √(1 − cos 30°) = 0.37 > a.
  const float c = std::cos(std::numbers::pi_v<float> / 6.0f);
  EXPECT_FALSE(cache.lookup({0, 0, 0}, {std::sqrt(1.0f - c * c), 0.0f, c}, 0, &l));
}

TEST(IrradianceCache, ARecordAheadOfThePointIsLeftOut) {
  // Ward's test: a record in front of the point's tangent plane (the point lies in a dip or a
  // corner the record is outside of) sees another neighbourhood.
  IrradianceCache cache(0.25f);
  cache.add(record_at({0, 0, 0}, 1.0f));
  cache.rebuild();
  glm::vec3 l(0.0f);
  EXPECT_FALSE(cache.lookup({0.1f, 0, -0.1f}, {0, 0, 1}, 0, &l));
  EXPECT_TRUE(cache.lookup({0.1f, 0, 0.1f}, {0, 0, 1}, 0, &l));
}

TEST(IrradianceCache, TheMeanWeighsEachRecordByHowFarInsideItsReachThePointLies) {
  IrradianceCache cache(0.25f);
  cache.add(record_at({0, 0, 0}, 0.0f));
  cache.add(record_at({0.2f, 0, 0}, 1.0f));
  cache.rebuild();
  glm::vec3 l(0.0f);
  ASSERT_TRUE(cache.lookup({0.05f, 0, 0}, {0, 0, 1}, 0, &l));
  // Weights 1 − ε/a: 1 − 0.05/0.25 = 0.8 and 1 − 0.15/0.25 = 0.4.
  EXPECT_NEAR(l.x, 0.4f / 1.2f, 1e-5f);
}

TEST(IrradianceCache, AWideRecordReachesNoFartherThanANarrowNeighbourPlusTheWayToIt) {
  // Neighbour clamping: on an open wall R is large, beside a set hung on it R is small; the
  // wide record must not reach over the narrow one's neighbourhood.
  IrradianceCache cache(0.25f);
  cache.add(record_at({0, 0, 0}, 1.0f, 4.0f));
  cache.add(record_at({0.2f, 0, 0}, 1.0f, 0.1f));
  cache.rebuild();
  EXPECT_NEAR(cache.records()[0].radius, 0.3f, 1e-5f);
  glm::vec3 l(0.0f);
  EXPECT_FALSE(cache.lookup({-0.5f, 0, 0}, {0, 0, 1}, 0, &l));  // 0.5 / 0.3 > a: out of reach
}

// A record's k × k rays (a (0, 2)-net of Sobol points) about +z, each bringing radiance(w) and
// going distance(w).
template <typename Radiance, typename Distance>
std::vector<GatherSample> net_of_rays(int k, Radiance radiance, Distance distance) {
  std::vector<GatherSample> samples;
  const glm::vec3 up(0, 0, 1);
  for (int i = 0; i < k * k; ++i) {
    const glm::vec2 u = sobol_2d(static_cast<std::uint32_t>(i), 0u, 0u);
    const glm::vec3 w = cosine_weighted_direction(up, u.x, u.y);
    samples.push_back({u.x, u.y, glm::vec3(radiance(w)), distance(w)});
  }
  return samples;
}

TEST(IrradianceGradients, TurningTowardsABrighterSkyMatchesTheAnalyticRate) {
  // L(ω) = 1 + ω·x: the mean radiance about a normal n is 1 + (2/3)·n·x (∫ ω cos θ dω/π over
  // the hemisphere is (2/3)·n), so turning n from +z towards +x by α changes it at 2/3 a
  // radian, about the axis z × x = +y.
  const int k = 32;
  const auto samples = net_of_rays(
      k, [](glm::vec3 w) { return 1.0f + w.x; },
      [](glm::vec3) { return std::numeric_limits<float>::infinity(); });
  IrradianceRecord r = record_at({0, 0, 0}, 1.0f, 10.0f);
  set_gradients(&r, samples, k);
  // tan θ weighs the grazing rays heavily: within 7 % at 1 024 rays.
  EXPECT_NEAR(r.rotational[0].y, 2.0f / 3.0f, 0.05f);
  EXPECT_NEAR(r.rotational[0].x, 0.0f, 0.02f);
  // Nothing met: no translational gradient.
  EXPECT_EQ(r.translational[0], glm::vec3(0.0f));
}

TEST(IrradianceGradients, MovingUnderTheEdgeOfABrightHalfCeilingMatchesTheAnalyticRate) {
  // A ceiling at height H, radiance 1 over x > 0 and 0 beyond. From a point x₀ under it the
  // bright half's projected solid angle is (π/2)(1 + x₀/√(x₀² + H²)), so the mean radiance is
  // ½(1 + x₀/√(x₀² + H²)) and grows at 1/(2H) towards +x at x₀ = 0.
  const float h = 2.0f;
  const int k = 32;
  const auto samples = net_of_rays(
      k, [](glm::vec3 w) { return w.x > 0.0f ? 1.0f : 0.0f; },
      [h](glm::vec3 w) { return h / w.z; });
  IrradianceRecord r = record_at({0, 0, 0}, 0.5f, 1.5f * h);
  set_gradients(&r, samples, k);
  EXPECT_NEAR(r.translational[0].x, 1.0f / (2.0f * h), 0.05f / (2.0f * h));
  EXPECT_NEAR(r.translational[0].y, 0.0f, 0.02f / h);
  // The extrapolated value a little way off matches the closed form.
  const float x0 = 0.1f * h;
  EXPECT_NEAR(r.radiance_at({x0, 0, 0}, {0, 0, 1}).x,
              0.5f * (1.0f + x0 / std::sqrt(x0 * x0 + h * h)), 0.01f);
}

TEST(IrradianceGradients, ARayGrazingANeighbourAHairAwayCannotMakeTheValueSwingPastTwiceItself) {
  // A wall meets the floor beside the record: the rays that graze it go a hair's breadth, and
  // the boundary sum grows without bound.
  const int k = 16;
  const auto samples = net_of_rays(
      k, [](glm::vec3 w) { return w.x > 0.5f ? 0.0f : 1.0f; },
      [](glm::vec3 w) { return w.x > 0.5f ? 1e-6f : 10.0f; });
  IrradianceRecord r = record_at({0, 0, 0}, 0.8f, 1.0f);
  set_gradients(&r, samples, k);
  EXPECT_LE(glm::length(r.translational[0]) * r.radius, 2.0f * 0.8f + 1e-4f);
  EXPECT_GE(r.radiance_at({-0.25f, 0, 0}, {0, 0, 1}).x, 0.0f);
}

}  // namespace
}  // namespace radlab
