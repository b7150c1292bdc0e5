// Lambert's point-to-polygon formula against closed forms from Howell's catalogue.

#include "radiosity/form_factors/polygon_form_factor.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace radlab {
namespace {

// Howell B-3: differential area to a parallel rectangle a × b whose corner is above it at
// height c.
double corner_rectangle(double a, double b, double c) {
  const double A = a / c, B = b / c;
  return (A / std::sqrt(1 + A * A) * std::atan(B / std::sqrt(1 + A * A)) +
          B / std::sqrt(1 + B * B) * std::atan(A / std::sqrt(1 + B * B))) /
         (2 * std::numbers::pi);
}

// Differential area to a perpendicular rectangle: the area at the origin facing +z, the
// rectangle in the plane y = c spanning x ∈ [0, a], z ∈ [0, b] (Howell B-4, in the form the
// contour integral gives: only the two edges parallel to x contribute).
double perpendicular_corner(double a, double b, double c) {
  const double X = a / c, Y = b / c;
  const double s = std::sqrt(1 + Y * Y);
  return (std::atan(X) - std::atan(X / s) / s) / (2 * std::numbers::pi);
}

double ff(glm::dvec3 point, glm::dvec3 normal, std::vector<glm::dvec3> polygon, glm::dvec3 n) {
  return point_to_polygon_form_factor(point, normal, polygon, n);
}

TEST(PointToPolygon, MatchesParallelRectangleAtItsCorner) {
  for (double c : {0.01, 0.3, 1.0, 7.0}) {
    // The rectangle [0,a]×[0,b] at height c, facing down at the point (0,0,0) looking up.
    const double a = 1.0, b = 2.0;
    const double f =
        ff({0, 0, 0}, {0, 0, 1}, {{0, 0, c}, {0, b, c}, {a, b, c}, {a, 0, c}}, {0, 0, -1});
    EXPECT_NEAR(f / corner_rectangle(a, b, c), 1.0, 1e-12) << c;
  }
}

TEST(PointToPolygon, CentredSquareIsFourCorners) {
  const double h = 0.5;
  const double f =
      ff({0, 0, 0}, {0, 0, 1}, {{-1, -1, h}, {-1, 1, h}, {1, 1, h}, {1, -1, h}}, {0, 0, -1});
  EXPECT_NEAR(f, 4 * corner_rectangle(1, 1, h), 1e-12);
}

TEST(PointToPolygon, PerpendicularClosedFormAgreesWithQuadrature) {
  // The closed form itself, checked against brute-force integration of cos·cos/(πr²).
  const double a = 1.5, b = 0.7, c = 0.4;
  const int n = 600;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x = (i + 0.5) / n * a, z = (j + 0.5) / n * b;
      const double r2 = x * x + c * c + z * z;
      sum += (z / std::sqrt(r2)) * (c / std::sqrt(r2)) / (std::numbers::pi * r2);
    }
  }
  EXPECT_NEAR(sum * a * b / (n * n), perpendicular_corner(a, b, c), 1e-5);
}

TEST(PointToPolygon, MatchesPerpendicularRectangle) {
  // The point at the origin facing +z; the rectangle in the plane y = c, x ∈ [0, a],
  // z ∈ [0, b], facing −y towards the point.
  const double a = 1.5, b = 0.7, c = 0.4;
  const double f =
      ff({0, 0, 0}, {0, 0, 1}, {{0, c, 0}, {0, c, b}, {a, c, b}, {a, c, 0}}, {0, -1, 0});
  EXPECT_NEAR(f / perpendicular_corner(a, b, c), 1.0, 1e-12);
}

TEST(PointToPolygon, WindingAndScaleDoNotMatter) {
  const std::vector<glm::dvec3> ccw = {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const std::vector<glm::dvec3> cw = {{0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1}};
  const double f = ff({0.2, 0.3, 0}, {0, 0, 1}, ccw, {0, 0, -1});
  EXPECT_NEAR(ff({0.2, 0.3, 0}, {0, 0, 1}, cw, {0, 0, -1}), f, 1e-15);
  std::vector<glm::dvec3> scaled;
  for (auto v : ccw) scaled.push_back(v * 1e4);
  EXPECT_NEAR(ff({2e3, 3e3, 0}, {0, 0, 1}, scaled, {0, 0, -1}), f, 1e-12);
}

TEST(PointToPolygon, BehindThePolygonOrFacingAwayIsZero) {
  const std::vector<glm::dvec3> square = {{-1, -1, 1}, {-1, 1, 1}, {1, 1, 1}, {1, -1, 1}};
  // The square emits downwards; a point above it sees its back.
  EXPECT_EQ(ff({0, 0, 2}, {0, 0, -1}, square, {0, 0, -1}), 0.0);
  // A point below it facing down sees nothing of it.
  EXPECT_EQ(ff({0, 0, 0}, {0, 0, -1}, square, {0, 0, -1}), 0.0);
}

TEST(PointToPolygon, ClipsToTheReceiversHemisphere) {
  // A vertical square straddling the receiver's tangent plane: only the upper half counts,
  // which is the perpendicular-rectangle form factor of that half.
  const double c = 0.5;
  const double full =
      ff({0, 0, 0}, {0, 0, 1}, {{0, c, -1}, {0, c, 1}, {1, c, 1}, {1, c, -1}}, {0, -1, 0});
  EXPECT_NEAR(full, perpendicular_corner(1, 1, c), 1e-12);
}

TEST(PointToPolygon, AnInfinitePlaneJustAboveIsAlmostOne) {
  // Where the hemicube's point sampling breaks down, the contour formula stays exact.
  const double L = 1e4;
  const double f = ff({0, 0, 0}, {0, 0, 1},
                      {{-L, -L, 1e-3}, {-L, L, 1e-3}, {L, L, 1e-3}, {L, -L, 1e-3}}, {0, 0, -1});
  EXPECT_NEAR(f, 4 * corner_rectangle(L, L, 1e-3), 1e-12);
  EXPECT_GT(f, 0.999999);
  EXPECT_LE(f, 1.0);
}

TEST(PolygonEdgeAngle, AgreesWithAtan2OverEveryOctantAndScale) {
  // Angles across [0, π] (both sides of each folding point: π/8, π/4, π/2, 3π/4) at lengths
  // from 1e-6 to 1e3, and the grazing ends (an edge seen nearly end-on, nearly opposite).
  double worst = 0.0;
  for (int i = 1; i < 20000; ++i) {
    const double angle = std::numbers::pi * i / 20000.0;
    for (double length : {1e-6, 1e-2, 1.0, 1e3}) {
      const double s = length * std::sin(angle), c = length * std::cos(angle);
      const double exact = std::atan2(s, c);
      worst = std::max(worst, std::fabs(polygon_edge_angle(s, c) - exact) / exact);
    }
  }
  for (double tiny : {1e-300, 1e-12, 1e-7}) {
    worst = std::max(worst, std::fabs(polygon_edge_angle(tiny, 1.0) - tiny) / tiny);
    worst = std::max(worst, std::fabs(polygon_edge_angle(tiny, -1.0) - std::atan2(tiny, -1.0)) /
                                std::numbers::pi);
  }
  EXPECT_LT(worst, 1e-13);
}

}  // namespace
}  // namespace radlab
