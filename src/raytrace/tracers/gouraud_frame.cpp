#include "raytrace/tracers/gouraud_frame.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>
#include <glm/geometric.hpp>

#include "raytrace/embree_ray.h"
#include "raytrace/lights/area_lights.h"
#include "raytrace/optics.h"
#include "scene/supersample_pattern.h"

namespace radlab {
namespace {

constexpr int kPacket = 16;
constexpr int kTile = 8;

// A range of the mesh's triangles as one Embree geometry: a hit's primID counts from `first`.
struct TriangleRange {
  std::size_t first = 0, count = 0;
};

// The one-sided triangles' filter: a hit on a back face (seen from behind, as GL's culling of
// clockwise triangles drops it) is no hit.
struct OneSided {
  const DisplayMesh* mesh = nullptr;
  std::size_t first = 0;
};

void drop_back_faces(const RTCFilterFunctionNArguments* args) {
  const auto* sided = static_cast<const OneSided*>(args->geometryUserPtr);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
    const glm::uvec3& t = sided->mesh->triangles[sided->first + prim];
    const std::vector<glm::vec3>& p = sided->mesh->positions;
    const glm::vec3 n = glm::cross(p[t.y] - p[t.x], p[t.z] - p[t.x]);
    const glm::vec3 d(RTCRayN_dir_x(args->ray, args->N, i), RTCRayN_dir_y(args->ray, args->N, i),
                      RTCRayN_dir_z(args->ray, args->N, i));
    if (glm::dot(n, d) >= 0.0f) args->valid[i] = 0;
  }
}

// The mesh's triangles in two BVHs: `front` the plain ones (geometry 0) and the one-sided
// ones (geometry 1, back faces filtered out), `recessed` those GL draws pushed back in depth,
// which lose to anything within a depth tolerance of them.
class FrameScene {
 public:
  explicit FrameScene(const DisplayMesh& mesh) : mesh_(mesh) {
    device_ = new_embree_device();
    const std::size_t n = mesh.triangles.size();
    const std::size_t recessed = std::min(mesh.recessed_triangles, n);
    const std::size_t one_sided = std::min(mesh.one_sided_triangles, n - recessed);
    ranges_[0] = {recessed, n - recessed - one_sided};
    ranges_[1] = {n - one_sided, one_sided};
    recessed_range_ = {0, recessed};
    sided_ = {&mesh, n - one_sided};
    front_ = rtcNewScene(device_);
    rtcSetSceneFlags(front_, RTC_SCENE_FLAG_ROBUST);
    for (unsigned g = 0; g < 2; ++g) {
      if (ranges_[g].count == 0) continue;
      RTCGeometry geometry = new_geometry(ranges_[g]);
      if (g == 1) {
        rtcSetGeometryUserData(geometry, &sided_);
        rtcSetGeometryIntersectFilterFunction(geometry, drop_back_faces);
      }
      rtcCommitGeometry(geometry);
      rtcAttachGeometryByID(front_, geometry, g);
      rtcReleaseGeometry(geometry);
    }
    rtcCommitScene(front_);
    if (recessed > 0) {
      recessed_ = rtcNewScene(device_);
      rtcSetSceneFlags(recessed_, RTC_SCENE_FLAG_ROBUST);
      RTCGeometry geometry = new_geometry(recessed_range_);
      rtcCommitGeometry(geometry);
      rtcAttachGeometryByID(recessed_, geometry, 0);
      rtcReleaseGeometry(geometry);
      rtcCommitScene(recessed_);
    }
  }
  ~FrameScene() {
    if (recessed_) rtcReleaseScene(recessed_);
    if (front_) rtcReleaseScene(front_);
    if (device_) rtcReleaseDevice(device_);
  }
  FrameScene(const FrameScene&) = delete;
  FrameScene& operator=(const FrameScene&) = delete;

  // Up to kPacket rays from `eye`: for each, the triangle it sees (-1: none), its barycentric
  // (u, v) and distance.
  void intersect(const glm::vec3& eye, const glm::vec3* directions, int count, int* triangle,
                 float* u, float* v, float* t) const {
    alignas(64) RTCRayHit16 query;
    alignas(64) int valid[kPacket];
    run(front_, eye, directions, count, valid, &query);
    for (int i = 0; i < count; ++i) {
      const unsigned g = query.hit.geomID[i];
      triangle[i] = g == RTC_INVALID_GEOMETRY_ID
                        ? -1
                        : static_cast<int>(ranges_[g].first + query.hit.primID[i]);
      u[i] = query.hit.u[i];
      v[i] = query.hit.v[i];
      t[i] = query.ray.tfar[i];
    }
    if (!recessed_) return;
    run(recessed_, eye, directions, count, valid, &query);
    for (int i = 0; i < count; ++i) {
      if (query.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) continue;
      // GL's polygon offset: the recessed surface shows only where it is clearly nearer.
      const float tr = query.ray.tfar[i];
      if (triangle[i] >= 0 && tr >= t[i] * (1.0f - 1e-4f)) continue;
      triangle[i] = static_cast<int>(query.hit.primID[i]);
      u[i] = query.hit.u[i];
      v[i] = query.hit.v[i];
      t[i] = tr;
    }
  }

  // intersect(), then visit(i, triangle, u, v, t) for each ray i that sees a triangle.
  template <typename Visit>
  void for_each_hit(const glm::vec3& eye, const glm::vec3* directions, int count,
                    Visit&& visit) const {
    std::array<int, kPacket> triangle;
    std::array<float, kPacket> u, v, t;
    intersect(eye, directions, count, triangle.data(), u.data(), v.data(), t.data());
    for (int i = 0; i < count; ++i) {
      if (triangle[i] >= 0)
        visit(i, mesh_.triangles[static_cast<std::size_t>(triangle[i])], u[i], v[i], t[i]);
    }
  }

 private:
  RTCGeometry new_geometry(const TriangleRange& range) const {
    return new_triangle_geometry(
        device_, mesh_.positions,
        std::span<const glm::uvec3>(mesh_.triangles.data() + range.first, range.count));
  }

  static void run(RTCScene scene, const glm::vec3& eye, const glm::vec3* directions, int count,
                  int* valid, RTCRayHit16* query) {
    for (int i = 0; i < kPacket; ++i) {
      const int k = i < count ? i : 0;  // inactive lanes copy lane 0 and are masked off
      valid[i] = i < count ? -1 : 0;
      query->ray.org_x[i] = eye.x;
      query->ray.org_y[i] = eye.y;
      query->ray.org_z[i] = eye.z;
      query->ray.dir_x[i] = directions[k].x;
      query->ray.dir_y[i] = directions[k].y;
      query->ray.dir_z[i] = directions[k].z;
      query->ray.tnear[i] = 0.0f;
      query->ray.tfar[i] = std::numeric_limits<float>::infinity();
      query->ray.time[i] = 0.0f;
      query->ray.mask[i] = 0xFFFFFFFFu;
      query->ray.id[i] = static_cast<unsigned>(i);
      query->ray.flags[i] = 0;
      query->hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
      query->hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    }
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcIntersect16(valid, scene, &context, query);
  }

  const DisplayMesh& mesh_;
  RTCDevice device_ = nullptr;
  RTCScene front_ = nullptr, recessed_ = nullptr;
  std::array<TriangleRange, 2> ranges_;
  TriangleRange recessed_range_;
  OneSided sided_;
};

template <typename T>
T interpolate(const std::vector<T>& values, const glm::uvec3& t, float u, float v) {
  return (1.0f - u - v) * values[t.x] + u * values[t.y] + v * values[t.z];
}

// Draws pixels at N × N samples each: their mean into `out`.
class SampleDrawer {
 public:
  SampleDrawer(const DisplayMesh& mesh, const FrameScene& scene, const PinholeCamera& camera)
      : mesh_(mesh), scene_(scene), camera_(camera) {
    shown_.resize(mesh.positions.size());
    for (std::size_t i = 0; i < shown_.size(); ++i)
      shown_[i] = (i < mesh.colors.size() ? mesh.colors[i] : glm::vec3(0.0f)) +
                  (i < mesh.emission.size() ? mesh.emission[i] : glm::vec3(0.0f));
  }

  // The pixels of the rectangle [x0, x1) × [y0, y1) (at most kTile × kTile), each its mean over
  // the plan's samples (supersample N, SamplePlan's layout: the GL renderer's passes shift its
  // sample grid by rook_offset, in its window axes), into `image`. The rectangle's samples go
  // in full packets, whatever N: one pixel's 9 would leave 7 of 16 lanes idle.
  void pixels(int x0, int x1, int y0, int y1, int supersample, Image* image) const {
    assert((x1 - x0) * (y1 - y0) <= kTile * kTile);
    const SamplePlan plan = sample_plan(supersample);
    const float g = static_cast<float>(plan.grid);
    std::array<glm::vec3, kTile * kTile> sums;
    sums.fill(glm::vec3(0.0f));
    std::array<glm::vec3, kPacket> directions;
    std::array<int, kPacket> slot;
    int n = 0;
    auto flush = [&] {
      scene_.for_each_hit(camera_.eye(), directions.data(), n,
                          [&](int i, const glm::uvec3& tri, float u, float v, float) {
                            sums[static_cast<std::size_t>(slot[i])] +=
                                interpolate(shown_, tri, u, v);
                          });
      n = 0;
    };
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        const int k = (y - y0) * kTile + (x - x0);
        for (int pass = 0; pass < plan.passes; ++pass) {
          const glm::vec2 shift = rook_offset(pass, plan.passes);
          for (int j = 0; j < plan.grid; ++j) {
            for (int i = 0; i < plan.grid; ++i) {
              // GL's shift moves the picture by `shift` cells (right, up): the sample moves
              // the other way over it, and image rows run down.
              const float sx = static_cast<float>(x) + (static_cast<float>(i) + 0.5f - shift.x) / g;
              const float sy = static_cast<float>(y) + (static_cast<float>(j) + 0.5f + shift.y) / g;
              slot[n] = k;
              directions[n++] = camera_.direction(sx, sy);
              if (n == kPacket) flush();
            }
          }
        }
      }
    }
    if (n > 0) flush();
    const float scale = 1.0f / static_cast<float>(plan.grid * plan.grid * plan.passes);
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x)
        image->at(x, y) = scale * sums[static_cast<std::size_t>((y - y0) * kTile + (x - x0))];
    }
  }

 private:
  const DisplayMesh& mesh_;
  const FrameScene& scene_;
  const PinholeCamera& camera_;
  std::vector<glm::vec3> shown_;  // per vertex: colour plus emission, what a sample shows
};

bool has_light_correction(const DisplayMesh& mesh) {
  const std::size_t v = mesh.positions.size();
  return !mesh.lights.empty() && mesh.light_weight.size() == v && mesh.light_direct.size() == v;
}

// The per-pixel direct light's correction at the pixel centres of [x0, x1) × [y0, y1), added
// into `image`: as scene.frag's light_correction(), each light's exact unoccluded irradiance at
// the point the centre sees, times ρ/π × the visible share (the pixel's own, where its ray hit
// this surface, else the vertices'), less the vertices' direct light.
void add_light_correction(const DisplayMesh& mesh, const FrameScene& scene,
                          const PinholeCamera& camera, const PixelShares* shares, int x0, int x1,
                          int y0, int y1, Image* image) {
  const bool with_shares = shares && !shares->empty() && shares->width == image->width &&
                           shares->height == image->height &&
                           mesh.light_albedo.size() == mesh.positions.size();
  std::array<glm::vec3, kPacket> directions;
  std::array<glm::ivec2, kPacket> pixel;
  int n = 0;
  auto flush = [&] {
    scene.for_each_hit(camera.eye(), directions.data(), n,
                       [&](int i, const glm::uvec3& tri, float u, float v, float t) {
                         glm::vec3 weight = interpolate(mesh.light_weight, tri, u, v);
                         const glm::vec3 direct = interpolate(mesh.light_direct, tri, u, v);
                         const int x = pixel[i].x, y = pixel[i].y;
                         if (with_shares) {
                           const std::size_t k = static_cast<std::size_t>(y) * shares->width + x;
                           const float d = shares->distance[k];
                           if (d > 0.0f && std::abs(d - t) <= 2e-3f * t)
                             weight = interpolate(mesh.light_albedo, tri, u, v) * shares->share[k];
                         }
                         if (!(max_component(weight) > 0.0f) && !(max_component(direct) > 0.0f))
                           return;
                         const glm::vec3 point = camera.eye() + t * directions[i];
                         glm::vec3 normal = interpolate(mesh.normals, tri, u, v);
                         const float length = glm::length(normal);
                         if (!(length > 0.0f)) return;
                         normal /= length;
                         glm::vec3 e(0.0f);
                         for (const DisplayMesh::Light& light : mesh.lights)
                           e += polygon_irradiance(light.polygon, light.normal, light.radiance,
                                                   point, normal);
                         image->at(x, y) += weight * e - direct;
                       });
    n = 0;
  };
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      pixel[n] = glm::ivec2(x, y);
      directions[n++] =
          camera.direction(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
      if (n == kPacket) flush();
    }
  }
  if (n > 0) flush();
}

}  // namespace

bool gouraud_frame_draws(const DisplayMesh& mesh) { return !mesh.textured(); }

Image render_gouraud_frame(const DisplayMesh& mesh, const PinholeCamera& camera,
                           const GouraudFrameParams& params) {
  assert(params.supersample >= 1);
  assert(mesh.normals.size() == mesh.positions.size());
  const int width = camera.width(), height = camera.height();
  Image image(width, height);
  if (mesh.triangles.empty() || width <= 0 || height <= 0) return image;
  const FrameScene scene(mesh);
  const SampleDrawer drawer(mesh, scene, camera);
  const bool correction = has_light_correction(mesh);

  // Step 1: the frame, 8 × 8 tiles over the threads.
  auto draw = [&](int x0, int x1, int y0, int y1, int supersample) {
    drawer.pixels(x0, x1, y0, y1, supersample, &image);
    if (correction)
      add_light_correction(mesh, scene, camera, params.shares, x0, x1, y0, y1, &image);
  };
  const int tiles_x = (width + kTile - 1) / kTile, tiles_y = (height + kTile - 1) / kTile;
  tbb::parallel_for(tbb::blocked_range2d<int>(0, tiles_y, 0, tiles_x), [&](const auto& range) {
    for (int ty = range.rows().begin(); ty != range.rows().end(); ++ty) {
      for (int tx = range.cols().begin(); tx != range.cols().end(); ++tx) {
        draw(tx * kTile, std::min(width, (tx + 1) * kTile), ty * kTile,
             std::min(height, (ty + 1) * kTile), params.supersample);
      }
    }
  });

  // Step 2: the rectangles drawn again at their own samples, their correction with them: one
  // pixel a task (a thousand samples at 32 × 32), each tile's rows in turn.
  if (params.refine_supersample <= 0) return image;
  for (const PixelRect& r : params.refine_rects) {
    if (r.width <= 0 || r.height <= 0 || r.x < 0 || r.y < 0 || r.x + r.width > width ||
        r.y + r.height > height)
      continue;
    tbb::parallel_for(tbb::blocked_range2d<int>(r.y, r.y + r.height, 1, r.x, r.x + r.width, 1),
                      [&](const auto& range) {
                        for (int y = range.rows().begin(); y != range.rows().end(); ++y) {
                          for (int x = range.cols().begin(); x != range.cols().end(); ++x)
                            draw(x, x + 1, y, y + 1, params.refine_supersample);
                        }
                      });
  }
  return image;
}

}  // namespace radlab
