#include "raytrace/embree_ray_queries.h"

#include "raytrace/embree_ray.h"

#include <embree3/rtcore.h>

#include <limits>

#include <glm/geometric.hpp>

namespace radlab {
namespace {

class EmbreeRayQueries final : public RayQueries {
 public:
  explicit EmbreeRayQueries(const Scene& scene) : scene_(scene) {
    device_ = new_embree_device();
    scene_handle_ = rtcNewScene(device_);
    // Robust traversal: rays that graze edges (coplanar surfaces, corners of a closed box)
    // must not slip through cracks between triangles.
    rtcSetSceneFlags(scene_handle_, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
    for (std::size_t s = 0; s < scene.surfaces.size(); ++s) {
      const Surface& surface = scene.surfaces[s];
      RTCGeometry geometry = new_triangle_geometry(device_, surface.positions, surface.triangles);
      rtcCommitGeometry(geometry);
      rtcAttachGeometryByID(scene_handle_, geometry, static_cast<unsigned>(s));
      rtcReleaseGeometry(geometry);
    }
    rtcCommitScene(scene_handle_);
  }

  ~EmbreeRayQueries() override {
    rtcReleaseScene(scene_handle_);
    rtcReleaseDevice(device_);
  }

  bool occluded(const glm::vec3& origin, const glm::vec3& direction, float t_min,
                float t_max) const override {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay ray = make_embree_ray(origin, direction, t_min, t_max);
    rtcOccluded1(scene_handle_, &context, &ray);
    // Embree marks an occluded ray by setting tfar to −∞.
    return ray.tfar == -std::numeric_limits<float>::infinity();
  }

  bool intersect(const glm::vec3& origin, const glm::vec3& direction, float t_min, float t_max,
                 RayHit* hit) const override {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit query;
    query.ray = make_embree_ray(origin, direction, t_min, t_max);
    query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    query.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_handle_, &context, &query);
    if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
    *hit = make_hit(query.ray.tfar, query.hit.geomID, query.hit.primID);
    return true;
  }

  void all_hits(const glm::vec3& origin, const glm::vec3& direction, float t_min, float t_max,
                std::vector<RayHit>* hits) const override {
    // A context filter sees every candidate hit; rejecting each one makes Embree go on
    // looking, so even coincident triangles all come by.
    struct Collector {
      RTCIntersectContext context;  // first, so the filter can find the collector from it
      const EmbreeRayQueries* self;
      std::vector<RayHit>* hits;
    } collector;
    rtcInitIntersectContext(&collector.context);
    collector.context.filter = [](const RTCFilterFunctionNArguments* args) {
      auto* c = reinterpret_cast<Collector*>(args->context);
      for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] == 0) continue;
        const unsigned geom = RTCHitN_geomID(args->hit, args->N, i);
        const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
        bool seen = false;
        for (const RayHit& h : *c->hits) {
          seen =
              seen || (h.surface == static_cast<int>(geom) && h.triangle == static_cast<int>(prim));
        }
        if (!seen)
          c->hits->push_back(c->self->make_hit(RTCRayN_tfar(args->ray, args->N, i), geom, prim));
        args->valid[i] = 0;
      }
    };
    collector.self = this;
    collector.hits = hits;
    hits->clear();
    RTCRayHit query;
    query.ray = make_embree_ray(origin, direction, t_min, t_max);
    query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    query.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_handle_, &collector.context, &query);
  }

 private:
  RayHit make_hit(float t, unsigned geom, unsigned prim) const {
    RayHit hit;
    hit.t = t;
    hit.surface = static_cast<int>(geom);
    hit.triangle = static_cast<int>(prim);
    // From our own copy of the triangle, so "front" means glTF's counter-clockwise winding
    // whatever convention Embree's Ng follows.
    const Surface& s = scene_.surfaces[hit.surface];
    const glm::uvec3 tri = s.triangles[hit.triangle];
    hit.geometric_normal = glm::normalize(glm::cross(s.positions[tri.y] - s.positions[tri.x],
                                                     s.positions[tri.z] - s.positions[tri.x]));
    return hit;
  }

  const Scene& scene_;
  RTCDevice device_ = nullptr;
  RTCScene scene_handle_ = nullptr;
};

}  // namespace

std::unique_ptr<RayQueries> build_embree_ray_queries(const Scene& scene) {
  return std::make_unique<EmbreeRayQueries>(scene);
}

}  // namespace radlab
