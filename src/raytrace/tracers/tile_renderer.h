#pragma once

#include <cstdint>

#include <glm/vec3.hpp>

#include "core/image.h"
#include "raytrace/tracers/integrator.h"
#include "scene/scene.h"

namespace radlab {

// Camera rays through a pinhole, as the GL renderer's view and projection matrices place them
// (glTF conventions: vertical field of view, aspect from the image, row 0 at the top).
class PinholeCamera {
 public:
  PinholeCamera(const Camera& camera, int width, int height);
  const glm::vec3& eye() const { return eye_; }
  // The unit direction through image position (x, y) in pixels, (0, 0) the top-left corner.
  glm::vec3 direction(float x, float y) const;
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  glm::vec3 eye_, forward_, right_, up_;
  float tan_half_y_ = 1.0f, aspect_ = 1.0f;
  int width_ = 1, height_ = 1;
};

// Two camera rays see the same thing, to be shaded once for both: both missed, or both met the
// same surface facing about the same way (within 25°) at about the same distance (within a
// tenth): a box's two faces, or a chair in front of a wall of its own surface, are two things.
bool same_thing_seen(bool found_a, const TraceHit& a, bool found_b, const TraceHit& b);

// Adds one sample per pixel, number `sample` (the centre for sample 0, else jittered within
// the pixel; seeded by seed, pixel and sample), to `sum`, in 8×8 tiles spread over TBB's
// threads. NaN or infinite samples count as 0 (and in counts->non_finite): they never reach the
// image. With `visibility_samples` V > 1 and an integrator that shades from hits, the sample
// is V camera rays (the pixel's samples sample·V … sample·V + V − 1), shaded once for each
// thing among them the pixel shows, each weighted by its share of the V: the edges within a
// pixel converge V times as fast for the price of camera rays. Elsewhere V is ignored.
void render_pass(const Integrator& integrator, const PinholeCamera& camera, std::uint32_t seed,
                 int sample, Image* sum, RayCounts* counts, int visibility_samples = 1);

// A whole image at `spp` samples per pixel, averaged.
Image render_image(const Integrator& integrator, const Camera& camera, int width, int height,
                   int spp, std::uint32_t seed, RayCounts* counts = nullptr);

}  // namespace radlab
