// CSG solids traced exactly: interval lists against closed forms, the set identities, the
// inside test, Embree's user geometry, and a glass lens focusing at the thin-lens length.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "raytrace/csg_intersect.h"
#include "raytrace/optics.h"
#include "raytrace/trace_scene.h"
#include "scene/csg/csg_tessellation.h"
#include "scene/csg_builder.h"
#include "scene/scene.h"

namespace radlab {
namespace {

using csg_test::CsgBuilder;

// The cube [−1, 1]³ minus a sphere: radius 1.2 about the centre cuts a round hole through it.
CsgSolid box_minus_sphere(float radius, glm::vec3 center) {
  CsgBuilder b;
  const int box = b.box(glm::vec3(-1.0f), glm::vec3(1.0f));
  const int ball = b.sphere(center, radius);
  return b.solid(b.subtract({box, ball}));
}

// A scene of one solid (with one material), for TraceScene.
Scene scene_of(CsgSolid solid, const Material& m = {}) {
  Scene scene;
  scene.materials.push_back(m);
  EXPECT_EQ(add_csg_solid(&scene, std::move(solid)), CsgAdded::added);
  return scene;
}

TEST(Csg, BoxMinusSphereShowsTheClosedFormSilhouetteAndHole) {
  // Looking down −z: the ray at (x, y) passes the hole where x² + y² < 1.2² − 1 (the sphere
  // reaches past both faces), else it meets the front face at z = 1 (facing +z).
  const float r = 1.2f;
  const CsgSolid solid = box_minus_sphere(r, glm::vec3(0.0f));
  const Scene scene = scene_of(solid);
  const TraceScene traced(scene);
  int checked = 0;
  for (int j = 0; j < 41; ++j) {
    for (int i = 0; i < 41; ++i) {
      const float x = -1.2f + 2.4f * (i + 0.5f) / 41.0f, y = -1.2f + 2.4f * (j + 0.5f) / 41.0f;
      const float rho2 = x * x + y * y;
      if (std::abs(rho2 - (r * r - 1.0f)) < 0.01f || std::abs(std::abs(x) - 1.0f) < 0.01f ||
          std::abs(std::abs(y) - 1.0f) < 0.01f)
        continue;  // on an edge of the closed form
      const bool in_square = std::abs(x) < 1.0f && std::abs(y) < 1.0f;
      const bool expected = in_square && rho2 > r * r - 1.0f;
      TraceHit hit;
      const bool found = traced.intersect(glm::vec3(x, y, 5.0f), glm::vec3(0, 0, -1), 1e30f, &hit);
      ASSERT_EQ(found, expected) << x << " " << y;
      ++checked;
      if (!found) continue;
      // The front face is at z = 1 unless the sphere eats into it (ρ² < r² − 1 + ... never
      // here: the face is cut only inside the hole's disk).
      EXPECT_NEAR(hit.t, 4.0f, 1e-5f);
      EXPECT_NEAR(hit.geometric_normal.z, 1.0f, 1e-6f);
      EXPECT_EQ(hit.triangle, -1);
    }
  }
  EXPECT_GT(checked, 1500);
}

TEST(Csg, ASubtractedSphereLeavesADimpleFacingItsCentre) {
  // A sphere of radius 0.5 about the middle of the top face: inside its disk a ray down −z
  // meets the dimple at z = 1 − √(0.25 − ρ²), the normal pointing to the sphere's centre.
  const glm::vec3 c(0.0f, 0.0f, 1.0f);
  const CsgSolid solid = box_minus_sphere(0.5f, c);
  for (float x : {0.0f, 0.1f, 0.2f, 0.3f, 0.45f}) {
    CsgHit hit;
    ASSERT_TRUE(
        intersect_csg(solid, glm::vec3(x, 0.0f, 5.0f), glm::vec3(0, 0, -1), 0.0f, 1e30f, &hit));
    const float z = 1.0f - std::sqrt(0.25f - x * x);
    EXPECT_NEAR(hit.t, 5.0f - z, 1e-5f) << x;
    const glm::vec3 p(x, 0.0f, z);
    const glm::vec3 expected = glm::normalize(c - p);
    EXPECT_NEAR(glm::dot(hit.normal, expected), 1.0f, 1e-5f) << x;
  }
  // Outside the disk: the flat top.
  CsgHit hit;
  ASSERT_TRUE(
      intersect_csg(solid, glm::vec3(0.7f, 0.0f, 5.0f), glm::vec3(0, 0, -1), 0.0f, 1e30f, &hit));
  EXPECT_NEAR(hit.t, 4.0f, 1e-5f);
}

// All hits of a solid along many random rays, for comparing solids.
std::vector<float> hit_distances(const CsgSolid& solid, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<float> out;
  for (int i = 0; i < 400; ++i) {
    const glm::vec3 o = 4.0f * glm::normalize(glm::vec3(u(rng), u(rng), u(rng)));
    const glm::vec3 target(0.8f * u(rng), 0.8f * u(rng), 0.8f * u(rng));
    CsgHit hit;
    out.push_back(intersect_csg(solid, o, glm::normalize(target - o), 0.0f, 1e30f, &hit) ? hit.t
                                                                                         : -1.0f);
  }
  return out;
}

TEST(Csg, SetIdentitiesHold) {
  const auto a = [](CsgBuilder& b) {
    return b.subtract({b.box(glm::vec3(-0.7f), glm::vec3(0.7f)), b.sphere(glm::vec3(0.3f), 0.5f)});
  };
  CsgBuilder b0;
  const std::vector<float> plain = hit_distances(b0.solid(a(b0)), 7);
  int hits = 0;
  for (float t : plain) hits += t > 0.0f;
  EXPECT_GT(hits, 100);

  CsgBuilder b1;  // A ∪ A = A
  EXPECT_EQ(hit_distances(b1.solid(b1.unite({a(b1), a(b1)})), 7), plain);
  CsgBuilder b2;  // A ∩ A = A
  EXPECT_EQ(hit_distances(b2.solid(b2.intersect({a(b2), a(b2)})), 7), plain);
  CsgBuilder b3;  // A ∩ ∅ = ∅, ∅ being two disjoint spheres' intersection
  const int empty =
      b3.intersect({b3.sphere(glm::vec3(-2, 0, 0), 0.5f), b3.sphere(glm::vec3(2, 0, 0), 0.5f)});
  for (float t : hit_distances(b3.solid(b3.intersect({a(b3), empty})), 7)) EXPECT_EQ(t, -1.0f);
  CsgBuilder b4;  // A − A = ∅
  for (float t : hit_distances(b4.solid(b4.subtract({a(b4), a(b4)})), 7)) EXPECT_EQ(t, -1.0f);
  CsgBuilder b5;  // A ∪ ∅ = A
  const int empty5 =
      b5.intersect({b5.sphere(glm::vec3(-2, 0, 0), 0.5f), b5.sphere(glm::vec3(2, 0, 0), 0.5f)});
  EXPECT_EQ(hit_distances(b5.solid(b5.unite({a(b5), empty5})), 7), plain);
}

TEST(Csg, SpansAgreeWithTheInsideTestOnANestedTree) {
  // ((box ∪ cylinder) − cone) ∩ sphere: along random rays, a point lies in a span exactly when
  // the inside test says it is in the solid (away from the spans' ends).
  CsgBuilder b;
  const int u =
      b.unite({b.box(glm::vec3(-0.6f, -0.6f, -0.6f), glm::vec3(0.6f, 0.2f, 0.6f)),
               b.cylinder(glm::vec3(0.0f, -1.0f, 0.0f), glm::vec3(0.2f, 1.0f, 0.1f), 1.8f, 0.35f)});
  const int d = b.subtract(
      {u, b.cone(glm::vec3(0.5f, 0.5f, -0.2f), glm::vec3(-1.0f, -0.5f, 0.3f), 1.2f, 0.4f)});
  const CsgSolid solid = b.solid(b.intersect({d, b.sphere(glm::vec3(0.1f), 0.95f)}));
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u01(-1.0f, 1.0f);
  int inside = 0, total = 0;
  for (int r = 0; r < 300; ++r) {
    // From around the solid towards a point near its middle.
    const glm::vec3 o(2.0f * u01(rng), 2.0f * u01(rng), 2.0f * u01(rng));
    const glm::vec3 target(0.5f * u01(rng), 0.5f * u01(rng), 0.5f * u01(rng));
    const glm::vec3 dir = glm::normalize(target - o);
    const std::vector<CsgSpan> spans = csg_spans(solid, o, dir);
    for (std::size_t k = 1; k < spans.size(); ++k) EXPECT_LT(spans[k - 1].out.t, spans[k].in.t);
    for (int s = 0; s < 100; ++s) {
      const float t = -4.0f + 8.0f * (s + 0.5f) / 100.0f;
      bool in_span = false, near_end = false;
      for (const CsgSpan& span : spans) {
        in_span = in_span || (t > span.in.t && t < span.out.t);
        near_end = near_end || std::abs(t - span.in.t) < 1e-4f || std::abs(t - span.out.t) < 1e-4f;
      }
      if (near_end) continue;
      ASSERT_EQ(in_span, csg_contains(solid, o + t * dir)) << r << " " << t;
      inside += in_span;
      ++total;
    }
  }
  EXPECT_GT(inside, total / 10);  // the test sees the solid, not only empty space
}

TEST(Csg, CylinderAndConeMeetTheirClosedForms) {
  CsgBuilder b;
  const CsgSolid cyl = b.solid(b.cylinder(glm::vec3(0, 0, 0), glm::vec3(0, 1, 0), 2.0f, 0.5f));
  CsgHit hit;
  // Down the axis onto the top cap, sideways onto the wall.
  ASSERT_TRUE(intersect_csg(cyl, glm::vec3(0.1f, 5, 0), glm::vec3(0, -1, 0), 0, 1e30f, &hit));
  EXPECT_NEAR(hit.t, 3.0f, 1e-5f);
  EXPECT_NEAR(hit.normal.y, 1.0f, 1e-6f);
  ASSERT_TRUE(intersect_csg(cyl, glm::vec3(-5, 1, 0.3f), glm::vec3(1, 0, 0), 0, 1e30f, &hit));
  EXPECT_NEAR(hit.t, 5.0f - 0.4f, 1e-5f);
  EXPECT_NEAR(hit.normal.x, -0.8f, 1e-5f);
  EXPECT_NEAR(hit.normal.z, 0.6f, 1e-5f);
  // From inside, the ray leaves through the base, its normal facing out (down).
  ASSERT_TRUE(intersect_csg(cyl, glm::vec3(0, 1, 0), glm::vec3(0, -1, 0), 0, 1e30f, &hit));
  EXPECT_NEAR(hit.t, 1.0f, 1e-5f);
  EXPECT_NEAR(hit.normal.y, -1.0f, 1e-6f);

  // A cone of half-angle 45° (radius = height): a horizontal ray at height y meets its wall at
  // |x| = 1 − y, with the normal (−1, 1, 0)/√2 on the −x side.
  CsgBuilder c;
  const CsgSolid cone = c.solid(c.cone(glm::vec3(0, 0, 0), glm::vec3(0, 1, 0), 1.0f, 1.0f));
  ASSERT_TRUE(intersect_csg(cone, glm::vec3(-5, 0.25f, 0), glm::vec3(1, 0, 0), 0, 1e30f, &hit));
  EXPECT_NEAR(hit.t, 5.0f - 0.75f, 1e-5f);
  EXPECT_NEAR(hit.normal.x, -std::sqrt(0.5f), 1e-5f);
  EXPECT_NEAR(hit.normal.y, std::sqrt(0.5f), 1e-5f);
  // Up the axis from below: the base at y = 0; it misses above the apex.
  ASSERT_TRUE(intersect_csg(cone, glm::vec3(0.2f, -3, 0), glm::vec3(0, 1, 0), 0, 1e30f, &hit));
  EXPECT_NEAR(hit.t, 3.0f, 1e-5f);
  EXPECT_NEAR(hit.normal.y, -1.0f, 1e-6f);
  EXPECT_FALSE(intersect_csg(cone, glm::vec3(-5, 1.01f, 0), glm::vec3(1, 0, 0), 0, 1e30f, &hit));
}

TEST(Csg, TheNodeTransformPlacesTheWholeTree) {
  // The hole of the box-minus-sphere, scaled by 2 and moved to x = 10: seen down −z it is
  // twice as wide, about x = 10.
  CsgBuilder b;
  const glm::mat4 world =
      glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(10, 0, 0)), glm::vec3(2.0f));
  const CsgSolid solid = b.solid(
      b.subtract({b.box(glm::vec3(-1.0f), glm::vec3(1.0f)), b.sphere(glm::vec3(0.0f), 1.2f)}),
      world);
  CsgHit hit;
  EXPECT_FALSE(intersect_csg(solid, glm::vec3(10.0f + 2.0f * 0.6f, 0, 10), glm::vec3(0, 0, -1), 0,
                             1e30f, &hit));
  ASSERT_TRUE(intersect_csg(solid, glm::vec3(10.0f + 2.0f * 0.7f, 0, 10), glm::vec3(0, 0, -1), 0,
                            1e30f, &hit));
  EXPECT_NEAR(hit.t, 8.0f, 1e-4f);
  EXPECT_NEAR(hit.normal.z, 1.0f, 1e-5f);
}

TEST(Csg, ShadowRaysStopAtTheSolidAndPassThroughItsHole) {
  const Scene scene = scene_of(box_minus_sphere(1.2f, glm::vec3(0.0f)));
  const TraceScene traced(scene);
  EXPECT_FALSE(traced.occluded(glm::vec3(0, 0, 5), glm::vec3(0, 0, -1), 10.0f));       // the hole
  EXPECT_TRUE(traced.occluded(glm::vec3(0.9f, 0.9f, 5), glm::vec3(0, 0, -1), 10.0f));  // a corner
  EXPECT_FALSE(
      traced.occluded(glm::vec3(0.9f, 0.9f, 5), glm::vec3(0, 0, -1), 3.9f));  // short of it
}

TEST(Csg, AGlassLensOfTwoSpheresFocusesAtTheThinLensLength) {
  // Two spheres of radius R intersected, 2·s thick: a biconvex lens of focal length
  // f = R / (2 (n − 1)) (thin-lens lensmaker's formula for equal radii). Parallel rays near the
  // axis, traced through it with the tracers' own refraction, converge on a screen behind it
  // at f (the thick lens's correction, 1 − (n − 1) d / (2 n R), is 0.7 % here).
  const float R = 1.0f, s = 0.02f, n = 1.5f;
  CsgBuilder b;
  const CsgSolid lens = b.solid(
      b.intersect({b.sphere(glm::vec3(0, 0, R - s), R), b.sphere(glm::vec3(0, 0, s - R), R)}));
  Material glass;
  glass.transmission = 1.0f;
  glass.metallic = 0.0f;
  glass.ior = n;
  const Scene scene = scene_of(lens, glass);
  const TraceScene traced(scene);
  const float f_thin = R / (2.0f * (n - 1.0f));

  // Rays from z = 2 down −z at heights up to a quarter of the aperture; each leaves the lens
  // at (x, z) heading `dir`; the screen at depth z collects it at x + (z − z_exit)·dx/dz.
  std::vector<std::pair<glm::vec3, glm::vec3>> exits;
  for (int i = 1; i <= 10; ++i) {
    const float h = 0.005f * i;
    glm::vec3 o(h, 0.0f, 2.0f), d(0.0f, 0.0f, -1.0f);
    for (int surface = 0; surface < 2; ++surface) {
      TraceHit hit;
      ASSERT_TRUE(traced.intersect(o, d, 1e30f, &hit)) << h;
      const bool entering = glm::dot(d, hit.geometric_normal) < 0.0f;
      ASSERT_EQ(entering, surface == 0);
      const glm::vec3 normal = entering ? hit.geometric_normal : -hit.geometric_normal;
      glm::vec3 t;
      ASSERT_TRUE(refract_direction(d, normal, entering ? 1.0f / n : n, &t));
      o = hit.position - traced.epsilon() * normal;
      d = t;
    }
    exits.emplace_back(o, d);
  }
  // The screen depth where the spot is smallest.
  float best_z = 0.0f, best_spread = 1e30f;
  for (int k = 0; k <= 4000; ++k) {
    const float z = -0.5f - 1.0f * k / 4000.0f;
    float spread = 0.0f;
    for (const auto& [p, d] : exits) spread += std::pow(p.x + (z - p.z) * d.x / d.z, 2.0f);
    if (spread < best_spread) best_spread = spread, best_z = z;
  }
  EXPECT_NEAR(-best_z / f_thin, 1.0f, 0.02f);
}

}  // namespace
}  // namespace radlab
