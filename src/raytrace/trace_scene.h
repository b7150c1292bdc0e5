#pragma once

#include <memory>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "raytrace/diffuse_field.h"
#include "raytrace/lights/area_lights.h"
#include "raytrace/lights/emitter_triangle.h"
#include "raytrace/lights/punctual_lights.h"
#include "scene/scene.h"

namespace radlab {

// A ray hit as the tracers shade it.
struct TraceHit {
  float t = 0.0f;
  int surface = -1;   // index into Scene::surfaces
  int triangle = -1;  // -1 on an exact sphere or a CSG solid
  glm::vec3 position{0.0f};
  // Unit; on the side glTF's counter-clockwise winding calls front (outward on a sphere).
  glm::vec3 geometric_normal{0.0f, 0.0f, 1.0f};
  // Unit, interpolated from the vertex normals, on the geometric normal's side.
  glm::vec3 shading_normal{0.0f, 0.0f, 1.0f};
  // Barycentric coordinates (b1, b2) on the triangle: where its texture coordinates are read.
  glm::vec2 bary{0.0f};
};

// Everything the tracers ask of a scene, built once: the Embree BVH (triangles, and exact
// spheres for surfaces marked so), the emitters with a power CDF for the path tracer, and the
// optional diffuse field with its own per-surface BVHs for look-ups. Embree stays behind this
// class (pimpl). Safe to query from many threads at once. The scene must outlive it.
class TraceScene {
 public:
  explicit TraceScene(const Scene& scene, DiffuseField field = {});
  ~TraceScene();
  TraceScene(const TraceScene&) = delete;
  TraceScene& operator=(const TraceScene&) = delete;

  const Scene& scene() const { return scene_; }
  const Material& material(int surface) const {
    return scene_.materials[scene_.surfaces[surface].material];
  }

  // Whether the surface's material has a texture (else the factors below are 1).
  bool textured(int surface) const { return material(surface).textured(); }
  // What the surface's base colour texture multiplies ρ by at the hit (1 without one).
  glm::vec3 albedo_factor(const TraceHit& hit) const;
  // `diffuse` (a SurfaceResponse's ρ) with the texture at the hit applied, clamped below 1.
  glm::vec3 diffuse_at(const TraceHit& hit, const glm::vec3& diffuse) const;
  // The emitted radiance at the hit: the material's, times its emissive texture there.
  glm::vec3 emission_at(const TraceHit& hit) const;

  // The nearest hit along origin + t·direction (direction unit), t in (0, t_max); callers
  // start rays epsilon() off the surface they leave.
  // `coherent` tells Embree the rays of a tile travel together (camera rays).
  bool intersect(const glm::vec3& origin, const glm::vec3& direction, float t_max, TraceHit* hit,
                 bool coherent = false) const;
  // Camera rays in a packet of up to kPacketSize, coherent, t in (0, ∞): Embree traces
  // packets of neighbouring rays together, faster than one by one. found[i] says whether
  // ray i hit anything; hits[i] is set where it did.
  static constexpr int kPacketSize = 16;
  void intersect_packet(const glm::vec3* origins, const glm::vec3* directions, int count,
                        TraceHit* hits, bool* found) const;
  // Whether anything lies on the segment (0, t_max) of the ray.
  bool occluded(const glm::vec3& origin, const glm::vec3& direction, float t_max) const;
  // Shadow rays in a packet of up to kPacketSize (neighbouring points towards one light: they
  // travel together): occluded[i] says whether anything lies on (0, t_max[i]) of ray i, for
  // the rays where active[i]; false for the others, which cost nothing. The same answers as
  // occluded() one at a time.
  void occluded_packet(const glm::vec3* origins, const glm::vec3* directions, const float* t_max,
                       const bool* active, int count, bool* occluded) const;

  bool has_field() const;
  // The field's values anew, on the same triangles (another gather pass's vertex values, say):
  // `field` must have the field's positions, triangles and sides; its BVHs stay as built.
  // Not while any query runs.
  void set_field_values(DiffuseField field);
  // The field's radiance at a hit, on the hit's own surface; 0 without a field or off it.
  // `constant`: the field triangle's own value (DiffuseField::triangle_radiance, where the
  // field has it) instead of the interpolation.
  // `back`: the radiance leaving the back (against the winding) of a translucent surface,
  // whose sides differ; the one field elsewhere.
  glm::vec3 field_radiance(const TraceHit& hit, bool constant = false, bool back = false) const;

  // The scene's point, spot and directional lights, their falloff constants worked out, and
  // the sun of the scene's sky (scene/sky.h) as one more directional light.
  const std::vector<PunctualLight>& punctual_lights() const { return punctual_lights_; }
  // The scene's sky: what a ray that escapes sees, and what the direct light samples.
  const Sky& sky() const { return scene_.sky; }
  // The sky's radiance arriving from direction w (unit), per colour channel.
  glm::vec3 sky_radiance(const glm::vec3& w) const { return glm::vec3(scene_.sky.radiance(w)); }
  const std::vector<EmitterTriangle>& emitters() const { return emitters_; }
  // The emitters grouped into planar area lights, for the Whitted tracer's direct light.
  const std::vector<AreaLight>& area_lights() const { return area_lights_; }
  // Cumulative, normalised emitted power over emitters(), for picking one by power.
  const std::vector<float>& emitter_cdf() const { return emitter_cdf_; }
  // The area-measure density with which next-event estimation picks a point on this hit's
  // triangle (P(triangle) / area), for multiple importance sampling; 0 where it never does
  // (not an emitter, or an exact sphere, whose light is found by bounces alone).
  float emitter_area_pdf(const TraceHit& hit) const;

  // How far new rays start off a surface: small against the scene, large against float error.
  float epsilon() const { return epsilon_; }
  bool has_mirrors() const { return has_mirrors_; }
  bool has_transmission() const { return has_transmission_; }

  // Emitted power over π × total area: the mean radiance a first bounce would give a white
  // surface; a fair ambient for DiffuseMode::direct.
  glm::vec3 default_ambient() const { return default_ambient_; }

 private:
  void complete_hit(const glm::vec3& origin, const glm::vec3& direction, float t, unsigned geometry,
                    unsigned primitive, float u, float v, const glm::vec3& ng, TraceHit* hit) const;

  struct Embree;
  const Scene& scene_;
  std::unique_ptr<Embree> embree_;
  std::vector<PunctualLight> punctual_lights_;
  std::vector<EmitterTriangle> emitters_;
  std::vector<AreaLight> area_lights_;
  std::vector<float> emitter_cdf_;
  std::vector<std::vector<int>> emitter_of_triangle_;  // per surface, per triangle; -1: none
  float epsilon_ = 1e-4f;
  bool has_mirrors_ = false;
  bool has_transmission_ = false;
  glm::vec3 default_ambient_{0.0f};
};

}  // namespace radlab
