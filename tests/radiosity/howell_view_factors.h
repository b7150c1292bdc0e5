#pragma once

// Closed-form view factors from Howell's catalogue (A Catalog of Radiation Heat Transfer
// Configuration Factors), the exact answers the radiosity tests compare with.

#include <cmath>
#include <numbers>

namespace radlab::testing {

// C-11: parallel, directly opposed rectangles a × b at distance c.
inline double parallel_rectangles(double a, double b, double c) {
  const double X = a / c, Y = b / c;
  return 2.0 / (std::numbers::pi * X * Y) *
         (std::log(std::sqrt((1 + X * X) * (1 + Y * Y) / (1 + X * X + Y * Y))) +
          X * std::sqrt(1 + Y * Y) * std::atan(X / std::sqrt(1 + Y * Y)) +
          Y * std::sqrt(1 + X * X) * std::atan(Y / std::sqrt(1 + X * X)) - X * std::atan(X) -
          Y * std::atan(Y));
}

// C-14: from a rectangle w × l to a perpendicular rectangle h × l sharing the edge of length l.
inline double perpendicular_rectangles(double l, double w, double h) {
  const double H = h / l, W = w / l;
  const double a = (1 + W * W) * (1 + H * H) / (1 + W * W + H * H);
  const double b = W * W * (1 + W * W + H * H) / ((1 + W * W) * (W * W + H * H));
  const double c = H * H * (1 + H * H + W * W) / ((1 + H * H) * (H * H + W * W));
  return 1.0 / (std::numbers::pi * W) *
         (W * std::atan(1 / W) + H * std::atan(1 / H) -
          std::sqrt(H * H + W * W) * std::atan(1 / std::sqrt(H * H + W * W)) +
          0.25 * std::log(a * std::pow(b, W * W) * std::pow(c, H * H)));
}

// C-41: from a disk of radius r1 to a coaxial parallel disk of radius r2 at distance h.
inline double coaxial_disks(double r1, double r2, double h) {
  const double R1 = r1 / h, R2 = r2 / h;
  const double X = 1 + (1 + R2 * R2) / (R1 * R1);
  return 0.5 * (X - std::sqrt(X * X - 4 * (R2 / R1) * (R2 / R1)));
}

// B-13: from a differential area to a parallel disk of radius r on its axis at distance h.
inline double point_to_disk(double r, double h) { return r * r / (h * h + r * r); }

// B-3: from a point to a parallel a × b rectangle at distance c, the point under a corner.
inline double point_under_corner(double a, double b, double c) {
  const double x = a / c, y = b / c;
  const double sx = std::sqrt(1 + x * x), sy = std::sqrt(1 + y * y);
  return (x / sx * std::atan(y / sx) + y / sy * std::atan(x / sy)) / (2 * std::numbers::pi);
}

}  // namespace radlab::testing
