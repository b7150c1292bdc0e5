#pragma once

#include <span>

#include <glm/vec3.hpp>

namespace radlab {

// The form factor from a differential area at `point` (unit `normal`) to a planar convex
// polygon that emits from the side its `polygon_normal` points to: Lambert's contour formula
//   F = (1/2π) Σᵢ θᵢ · n · (Rᵢ × Rᵢ₊₁) / |Rᵢ × Rᵢ₊₁|,   Rᵢ = Vᵢ − x, θᵢ = ∠(Rᵢ, Rᵢ₊₁),
// exact for any distance, also when the polygon nearly touches the point. The polygon is first
// clipped to the half-space above the receiver's tangent plane, so a polygon that straddles it
// counts only where it can be seen. Returns 0 when the point is behind the polygon.
// No visibility: occlusion is the caller's business. At most 8 vertices.
double point_to_polygon_form_factor(const glm::dvec3& point, const glm::dvec3& normal,
                                    std::span<const glm::dvec3> polygon,
                                    const glm::dvec3& polygon_normal);

// The angle between two edge vectors from their cross product's length (> 0) and their dot
// product: std::atan2(sin_length, cosine) to about 3e-14 of itself, faster (the contour's sum
// above uses it).
double polygon_edge_angle(double sin_length, double cosine);

}  // namespace radlab
