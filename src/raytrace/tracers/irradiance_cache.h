#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include <glm/vec3.hpp>

namespace radlab {

// One final gather made with many rays at a camera ray's first hit (Ward, Rubinstein & Clear
// 1988): the mean radiance arriving over the cosine-weighted hemisphere, and how far it may be
// reused, Ward's R (the harmonic mean of the rays' lengths: near other geometry the light
// changes over short distances).
struct IrradianceRecord {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};  // the shading normal, on the viewer's side
  glm::vec3 radiance{0.0f};            // mean incoming radiance (ρ times it is what reflects)
  float radius = 0.0f;                 // R, clamped to the records' range in pixels
  int surface = -1;
  // Per colour channel, how the mean radiance changes as the point moves (translational, per
  // unit length) and as the normal turns (rotational, per radian about an axis): Ward &
  // Heckbert 1992. Zero: the record holds its value over its reach.
  std::array<glm::vec3, 3> translational{}, rotational{};
  // The value at `position` with normal `normal`: extrapolated by the gradients, never < 0.
  glm::vec3 radiance_at(const glm::vec3& position, const glm::vec3& normal) const;
};

// One gather ray of a record: its point (u1, u2) in the unit square (sin²θ = u1, φ = 2π·u2 about
// the normal, sky.h), the radiance it brought and how far it went (infinite where it met
// nothing).
struct GatherSample {
  float u1 = 0.0f, u2 = 0.0f;
  glm::vec3 radiance{0.0f};
  float distance = 0.0f;
};

// The record's gradients from its gather, k × k rays that stratify the unit square one to a
// cell (a (0, 2)-net's first k² points, k a power of two), about the record's normal with
// tangent_frame()'s tangents. The rotational gradient weighs each ray by tan θ (turning the
// normal towards a ray raises its cosine by that share); the translational one sums, over the
// cells' boundaries, the difference of the radiance on either side times how fast the
// boundary sweeps over the hemisphere as the point moves, which the nearer of the two rays'
// distances sets.
void set_gradients(IrradianceRecord* record, std::span<const GatherSample> samples, int k);

// The records of one view, looked up by position: a point takes the weighted mean of the
// records on its own surface whose error estimate ε = |x − xᵢ|/Rᵢ + √(1 − n·nᵢ) is under the
// accuracy a, each weighted 1 − ε/a (falling smoothly to 0 at the edge of its reach, so that
// no seam shows where a record stops), and none that lies in front of it (Ward's test: a
// record ahead of the point along the normals sees a different neighbourhood).
class IrradianceCache {
 public:
  explicit IrradianceCache(float accuracy = 0.25f) : accuracy_(accuracy) {}

  // Adds records (not while lookups run); rebuild() makes them visible to lookups.
  void add(const IrradianceRecord& record) { records_.push_back(record); }
  void rebuild();

  // The cached mean radiance at `position` (normal `normal`, on `surface`); false where no
  // record reaches (the caller gathers there itself).
  bool lookup(const glm::vec3& position, const glm::vec3& normal, int surface,
              glm::vec3* radiance) const;

  std::size_t size() const { return records_.size(); }
  const std::vector<IrradianceRecord>& records() const { return records_; }
  float accuracy() const { return accuracy_; }

 private:
  std::uint64_t key(int x, int y, int z) const;
  void fill_cells();  // the grid from the records' reach
  float accuracy_;
  std::vector<IrradianceRecord> records_;
  float cell_ = 1.0f;  // the hash grid's cell: about the median record's reach
  // Per cell, the records whose reach (a·R, the farthest a point can be and still take them)
  // overlaps it.
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
};

}  // namespace radlab
