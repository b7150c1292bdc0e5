#include "raytrace/embree_ray_queries.h"

#include <embree3/rtcore.h>

#include <cstring>
#include <limits>

#include <glm/geometric.hpp>

#include "core/error.h"

namespace radlab {
namespace {

class EmbreeRayQueries final : public RayQueries {
 public:
  explicit EmbreeRayQueries(const Scene& scene) : scene_(scene) {
    device_ = rtcNewDevice(nullptr);
    if (!device_) {
      throw Error("Embree", "cannot create a device (error " +
                                std::to_string(rtcGetDeviceError(nullptr)) + ")");
    }
    scene_handle_ = rtcNewScene(device_);
    // Robust traversal: rays that graze edges (coplanar surfaces, corners of a closed box)
    // must not slip through cracks between triangles.
    rtcSetSceneFlags(scene_handle_, RTC_SCENE_FLAG_ROBUST);
    for (std::size_t s = 0; s < scene.surfaces.size(); ++s) {
      const Surface& surface = scene.surfaces[s];
      RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* vertices = static_cast<float*>(
          rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                  sizeof(float) * 3, surface.positions.size()));
      std::memcpy(vertices, surface.positions.data(), sizeof(float) * 3 * surface.positions.size());
      auto* indices = static_cast<unsigned*>(
          rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                  sizeof(unsigned) * 3, surface.triangles.size()));
      std::memcpy(indices, surface.triangles.data(),
                  sizeof(unsigned) * 3 * surface.triangles.size());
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
    RTCRay ray = make_ray(origin, direction, t_min, t_max);
    rtcOccluded1(scene_handle_, &context, &ray);
    // Embree marks an occluded ray by setting tfar to −∞.
    return ray.tfar == -std::numeric_limits<float>::infinity();
  }

  bool intersect(const glm::vec3& origin, const glm::vec3& direction, float t_min, float t_max,
                 RayHit* hit) const override {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit query;
    query.ray = make_ray(origin, direction, t_min, t_max);
    query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    query.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_handle_, &context, &query);
    if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
    hit->t = query.ray.tfar;
    hit->surface = static_cast<int>(query.hit.geomID);
    hit->triangle = static_cast<int>(query.hit.primID);
    // From our own copy of the triangle, so "front" means glTF's counter-clockwise winding
    // whatever convention Embree's Ng follows.
    const Surface& s = scene_.surfaces[hit->surface];
    const glm::uvec3 t = s.triangles[hit->triangle];
    hit->geometric_normal = glm::normalize(
        glm::cross(s.positions[t.y] - s.positions[t.x], s.positions[t.z] - s.positions[t.x]));
    return true;
  }

 private:
  static RTCRay make_ray(const glm::vec3& o, const glm::vec3& d, float t_min, float t_max) {
    RTCRay ray;
    ray.org_x = o.x;
    ray.org_y = o.y;
    ray.org_z = o.z;
    ray.dir_x = d.x;
    ray.dir_y = d.y;
    ray.dir_z = d.z;
    ray.tnear = t_min;
    ray.tfar = t_max;
    ray.time = 0.0f;
    ray.mask = 0xFFFFFFFFu;
    ray.id = 0;
    ray.flags = 0;
    return ray;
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
