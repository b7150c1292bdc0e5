#include "raytrace/tracers/irradiance_cache.h"

#include <algorithm>
#include <cmath>

#include <limits>
#include <numbers>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "scene/sky.h"

namespace radlab {

glm::vec3 IrradianceRecord::radiance_at(const glm::vec3& x, const glm::vec3& n) const {
  const glm::vec3 moved = x - position, turned = glm::cross(normal, n);
  glm::vec3 l = radiance;
  for (int c = 0; c < 3; ++c)
    l[c] += glm::dot(moved, translational[c]) + glm::dot(turned, rotational[c]);
  return glm::max(l, glm::vec3(0.0f));
}

void set_gradients(IrradianceRecord* record, std::span<const GatherSample> samples, int k) {
  if (k < 2 || samples.size() != static_cast<std::size_t>(k) * static_cast<std::size_t>(k)) return;
  // Step 1: the rays by cell, j across θ (sin²θ from j/k to (j+1)/k), l across φ.
  struct Cell {
    glm::vec3 radiance{0.0f};
    float distance = std::numeric_limits<float>::infinity();
    bool filled = false;
  };
  std::vector<Cell> cells(samples.size());
  glm::vec3 t, b;
  tangent_frame(record->normal, &t, &b);
  const float two_pi = 2.0f * std::numbers::pi_v<float>;
  const float mean_weight = 1.0f / static_cast<float>(samples.size());
  std::array<glm::vec3, 3> rotational{};
  for (const GatherSample& s : samples) {
    const int j = std::min(k - 1, static_cast<int>(s.u1 * static_cast<float>(k)));
    const int l = std::min(k - 1, static_cast<int>(s.u2 * static_cast<float>(k)));
    Cell& cell = cells[static_cast<std::size_t>(j * k + l)];
    if (cell.filled) return;  // not a net: no gradients
    cell = {s.radiance, s.distance, true};
    // Rotational: a ray at (θ, φ) gains tan θ of its weight per radian that the normal turns
    // towards it, about the axis n × u(φ), the direction at φ + π/2.
    const float sin2 = std::clamp(s.u1, 0.0f, 1.0f);
    const float tan_theta = std::sqrt(sin2 / std::max(1e-6f, 1.0f - sin2));
    const float phi = two_pi * s.u2;
    const glm::vec3 axis = -std::sin(phi) * t + std::cos(phi) * b;
    for (int c = 0; c < 3; ++c) rotational[c] += mean_weight * tan_theta * s.radiance[c] * axis;
  }
  // Step 2: translational. A boundary between two cells at distance r moves over the
  // hemisphere as the point moves by δ: across θ (cells (j−1, l) and (j, l), at sin²θ = j/k),
  // moving along u(φ) shifts it by δ·cos θ·cos(φ − φ_u)/r, which sweeps cos θ sin θ of
  // projected measure a radian; across φ (cells (j, l−1) and (j, l), at φ = 2πl/k), moving
  // along its normal in the tangent plane shifts it by δ/(r sin θ). Irradiance E, then the mean
  // radiance E/π that the record holds.
  std::array<glm::vec3, 3> translational{};
  const float inv_k = 1.0f / static_cast<float>(k);
  for (int l = 0; l < k; ++l) {
    const float phi_centre = two_pi * (static_cast<float>(l) + 0.5f) * inv_k;
    const float phi_edge = two_pi * static_cast<float>(l) * inv_k;
    const glm::vec3 u_centre = std::cos(phi_centre) * t + std::sin(phi_centre) * b;
    const glm::vec3 v_edge = -std::sin(phi_edge) * t + std::cos(phi_edge) * b;
    for (int j = 0; j < k; ++j) {
      const Cell& here = cells[static_cast<std::size_t>(j * k + l)];
      if (j > 0) {
        const Cell& inner = cells[static_cast<std::size_t>((j - 1) * k + l)];
        const float r = std::min(here.distance, inner.distance);
        if (std::isfinite(r) && r > 0.0f) {
          const float sin2 = static_cast<float>(j) * inv_k;
          const float w = two_pi * inv_k * std::sqrt(sin2) * (1.0f - sin2) / r;
          for (int c = 0; c < 3; ++c)
            translational[c] += w * (here.radiance[c] - inner.radiance[c]) * u_centre;
        }
      }
      const Cell& before = cells[static_cast<std::size_t>(j * k + (l + k - 1) % k)];
      const float r = std::min(here.distance, before.distance);
      if (std::isfinite(r) && r > 0.0f) {
        const float w = (std::sqrt(static_cast<float>(j + 1) * inv_k) -
                         std::sqrt(static_cast<float>(j) * inv_k)) /
                        r;
        for (int c = 0; c < 3; ++c)
          translational[c] += w * (here.radiance[c] - before.radiance[c]) * v_edge;
      }
    }
  }
  // Step 3: no gradient that would change the value by more than twice all of it across the
  // record's R (or a radian's turn): rays that graze a neighbouring surface a hair away
  // (distance → 0 in a corner) make the sums above unbounded where nothing changes that fast.
  for (int c = 0; c < 3; ++c) {
    const float value = 2.0f * record->radiance[c];
    glm::vec3 g = translational[c] * std::numbers::inv_pi_v<float>;
    const float moved = glm::length(g) * record->radius;
    if (moved > value) g *= moved > 0.0f ? value / moved : 0.0f;
    glm::vec3 r = rotational[c];
    const float turned = glm::length(r);
    if (turned > value) r *= turned > 0.0f ? value / turned : 0.0f;
    record->translational[c] = g;
    record->rotational[c] = r;
  }
}

std::uint64_t IrradianceCache::key(int x, int y, int z) const {
  // 21 bits a coordinate, wrapped: a collision only costs a few more records to test.
  const auto part = [](int v) { return static_cast<std::uint64_t>(v) & 0x1fffffull; };
  return part(x) | part(y) << 21 | part(z) << 42;
}

void IrradianceCache::rebuild() {
  cells_.clear();
  if (records_.empty()) return;
  // Cells about the median reach: a record then spans a few cells, and a cell holds a few
  // records, whatever the scene's scale.
  std::vector<float> reach;
  reach.reserve(records_.size());
  for (const IrradianceRecord& r : records_) reach.push_back(accuracy_ * r.radius);
  std::nth_element(reach.begin(), reach.begin() + static_cast<std::ptrdiff_t>(reach.size() / 2),
                   reach.end());
  cell_ = std::max(reach[reach.size() / 2], 1e-6f);
  fill_cells();
  // Neighbour clamping (Křivánek et al. 2006): R, measured at the record's own point, may be
  // large on an open wall a little way from a television hung on it, and the record then
  // reaches over the wall round the set, where the light changes within a few centimetres.
  // No record reaches farther than a neighbour's reach plus the distance to it: Rᵢ ≤ Rⱼ +
  // |xᵢ − xⱼ| for every record j within i's reach.
  bool clamped = false;
  for (std::uint32_t i = 0; i < records_.size(); ++i) {
    IrradianceRecord& r = records_[i];
    const float d = accuracy_ * r.radius;
    const glm::ivec3 lo(glm::floor((r.position - d) / cell_));
    const glm::ivec3 hi(glm::floor((r.position + d) / cell_));
    for (int z = lo.z; z <= hi.z; ++z)
      for (int y = lo.y; y <= hi.y; ++y)
        for (int x = lo.x; x <= hi.x; ++x) {
          const auto it = cells_.find(key(x, y, z));
          if (it == cells_.end()) continue;
          for (const std::uint32_t j : it->second) {
            if (j == i) continue;
            const float between = glm::length(records_[j].position - r.position);
            if (!(between < accuracy_ * r.radius)) continue;
            const float bound = records_[j].radius + between;
            if (bound < r.radius) r.radius = bound, clamped = true;
          }
        }
  }
  if (clamped) fill_cells();
}

void IrradianceCache::fill_cells() {
  cells_.clear();
  for (std::uint32_t i = 0; i < records_.size(); ++i) {
    const IrradianceRecord& r = records_[i];
    const float d = accuracy_ * r.radius;
    const glm::ivec3 lo(glm::floor((r.position - d) / cell_));
    const glm::ivec3 hi(glm::floor((r.position + d) / cell_));
    for (int z = lo.z; z <= hi.z; ++z)
      for (int y = lo.y; y <= hi.y; ++y)
        for (int x = lo.x; x <= hi.x; ++x) cells_[key(x, y, z)].push_back(i);
  }
}

bool IrradianceCache::lookup(const glm::vec3& position, const glm::vec3& normal, int surface,
                             glm::vec3* radiance) const {
  if (cells_.empty()) return false;
  const glm::ivec3 c(glm::floor(position / cell_));
  const auto it = cells_.find(key(c.x, c.y, c.z));
  if (it == cells_.end()) return false;
  glm::vec3 sum(0.0f);
  float weights = 0.0f;
  for (const std::uint32_t i : it->second) {
    const IrradianceRecord& r = records_[i];
    if (r.surface != surface) continue;
    const glm::vec3 d = position - r.position;
    const float error = std::sqrt(glm::dot(d, d)) / r.radius +
                        std::sqrt(std::max(0.0f, 1.0f - glm::dot(normal, r.normal)));
    if (!(error < accuracy_)) continue;
    // Ahead of the point (Ward's test): it lies in front of the point's tangent plane, on a
    // step or in a corner the point is outside of.
    if (glm::dot(-d, 0.5f * (normal + r.normal)) > 0.05f * r.radius) continue;
    const float w = 1.0f - error / accuracy_;
    sum += w * r.radiance_at(position, normal);
    weights += w;
  }
  // A point at the very edge of every record's reach: too little weight to trust the mean.
  if (!(weights > 0.05f)) return false;
  *radiance = sum / weights;
  return true;
}

}  // namespace radlab
