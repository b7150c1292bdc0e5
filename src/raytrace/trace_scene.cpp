#include "raytrace/trace_scene.h"

#include "raytrace/embree_ray.h"

#include <embree3/rtcore.h>
#include <cassert>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "raytrace/csg_intersect.h"

namespace radlab {
namespace {

// An emitting triangle's emissive texture averaged over it (16 points): the radiance next-event
// estimation gives it, where a hit sees the texture itself.
glm::vec3 mean_emission_factor(const Scene& scene, const Surface& s, std::size_t triangle) {
  if (!scene.materials[s.material].emissive_texture.used()) return glm::vec3(1.0f);
  constexpr int n = 4;
  glm::vec3 sum(0.0f);
  int count = 0;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i + j < n; ++i) {
      sum += emission_texture_factor(scene, s, triangle,
                                     glm::vec2(i + 1.0f / 3, j + 1.0f / 3) / float(n));
      ++count;
      if (i + j + 1 < n) {
        sum += emission_texture_factor(scene, s, triangle,
                                       glm::vec2(i + 2.0f / 3, j + 2.0f / 3) / float(n));
        ++count;
      }
    }
  }
  return sum / static_cast<float>(count);
}

RTCGeometry triangle_geometry(RTCDevice device, const std::vector<glm::vec3>& positions,
                              const std::vector<glm::uvec3>& triangles) {
  RTCGeometry geometry = new_triangle_geometry(device, positions, triangles);
  rtcCommitGeometry(geometry);
  return geometry;
}

struct FittedSphere {
  glm::vec3 center{0.0f};
  float radius = 0.0f;
};

// The sphere through a tessellated sphere's vertices: centre of their bounds, mean distance.
FittedSphere fit_sphere(const Surface& s) {
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
  for (const glm::vec3& p : s.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  FittedSphere f;
  f.center = 0.5f * (lo + hi);
  double sum = 0.0;
  for (const glm::vec3& p : s.positions) sum += glm::length(p - f.center);
  f.radius = static_cast<float>(sum / static_cast<double>(s.positions.size()));
  return f;
}

// CSG solids as Embree user geometry: one primitive, the whole solid, intersected exactly by
// interval lists (csg_intersect.h). The hit's primID names the CSG primitive that bounds it,
// Ng its outward normal.
void csg_bounds_callback(const RTCBoundsFunctionArguments* args) {
  const auto* solid = static_cast<const CsgSolid*>(args->geometryUserPtr);
  const Bounds local = csg_bounds(*solid);
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
  for (int c = 0; c < 8; ++c) {
    const glm::vec3 corner((c & 1) ? local.max.x : local.min.x, (c & 2) ? local.max.y : local.min.y,
                           (c & 4) ? local.max.z : local.min.z);
    const glm::vec3 w = glm::vec3(solid->to_world * glm::vec4(corner, 1.0f));
    lo = glm::min(lo, w);
    hi = glm::max(hi, w);
  }
  // A little slack for the rounding of the solid's frame.
  const glm::vec3 pad = 1e-5f * (hi - lo) + 1e-7f;
  RTCBounds* b = args->bounds_o;
  b->lower_x = lo.x - pad.x, b->lower_y = lo.y - pad.y, b->lower_z = lo.z - pad.z;
  b->upper_x = hi.x + pad.x, b->upper_y = hi.y + pad.y, b->upper_z = hi.z + pad.z;
}

void csg_intersect_callback(const RTCIntersectFunctionNArguments* args) {
  const auto* solid = static_cast<const CsgSolid*>(args->geometryUserPtr);
  RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, args->N);
  RTCHitN* hits = RTCRayHitN_HitN(args->rayhit, args->N);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] == 0) continue;
    const glm::vec3 o(RTCRayN_org_x(rays, args->N, i), RTCRayN_org_y(rays, args->N, i),
                      RTCRayN_org_z(rays, args->N, i));
    const glm::vec3 d(RTCRayN_dir_x(rays, args->N, i), RTCRayN_dir_y(rays, args->N, i),
                      RTCRayN_dir_z(rays, args->N, i));
    CsgHit hit;
    if (!intersect_csg(*solid, o, d, RTCRayN_tnear(rays, args->N, i),
                       RTCRayN_tfar(rays, args->N, i), &hit))
      continue;
    RTCRayN_tfar(rays, args->N, i) = hit.t;
    RTCHitN_Ng_x(hits, args->N, i) = hit.normal.x;
    RTCHitN_Ng_y(hits, args->N, i) = hit.normal.y;
    RTCHitN_Ng_z(hits, args->N, i) = hit.normal.z;
    RTCHitN_u(hits, args->N, i) = 0.0f;
    RTCHitN_v(hits, args->N, i) = 0.0f;
    RTCHitN_primID(hits, args->N, i) = static_cast<unsigned>(hit.primitive);
    RTCHitN_geomID(hits, args->N, i) = args->geomID;
    RTCHitN_instID(hits, args->N, i, 0) = args->context->instID[0];
  }
}

void csg_occluded_callback(const RTCOccludedFunctionNArguments* args) {
  const auto* solid = static_cast<const CsgSolid*>(args->geometryUserPtr);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] == 0) continue;
    const glm::vec3 o(RTCRayN_org_x(args->ray, args->N, i), RTCRayN_org_y(args->ray, args->N, i),
                      RTCRayN_org_z(args->ray, args->N, i));
    const glm::vec3 d(RTCRayN_dir_x(args->ray, args->N, i), RTCRayN_dir_y(args->ray, args->N, i),
                      RTCRayN_dir_z(args->ray, args->N, i));
    CsgHit hit;
    if (intersect_csg(*solid, o, d, RTCRayN_tnear(args->ray, args->N, i),
                      RTCRayN_tfar(args->ray, args->N, i), &hit))
      RTCRayN_tfar(args->ray, args->N, i) = -std::numeric_limits<float>::infinity();
  }
}

RTCGeometry csg_geometry(RTCDevice device, const CsgSolid& solid) {
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(geometry, 1);
  rtcSetGeometryUserData(geometry, const_cast<CsgSolid*>(&solid));
  rtcSetGeometryBoundsFunction(geometry, csg_bounds_callback, nullptr);
  rtcSetGeometryIntersectFunction(geometry, csg_intersect_callback);
  rtcSetGeometryOccludedFunction(geometry, csg_occluded_callback);
  rtcCommitGeometry(geometry);
  return geometry;
}

}  // namespace

struct TraceScene::Embree {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<FittedSphere> spheres;  // per surface; radius 0 unless traced as a sphere
  // Per surface, per triangle: the unit normal of glTF's counter-clockwise winding, computed
  // once here rather than at every hit.
  std::vector<std::vector<glm::vec3>> triangle_normals;
  // Per surface: some vertex normal differs from its triangles' (a curved surface), so hits
  // interpolate them; flat surfaces (the Cornell box's every wall) skip that.
  std::vector<bool> smooth;
  // The field: one BVH per scene surface and side (null where it has no field triangles), and
  // for each of its primitives the field triangle it came from.
  DiffuseField field;
  std::vector<RTCScene> field_scenes;
  std::vector<std::vector<unsigned>> field_triangles;

  ~Embree() {
    for (RTCScene s : field_scenes) {
      if (s) rtcReleaseScene(s);
    }
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

TraceScene::TraceScene(const Scene& scene, DiffuseField field)
    : scene_(scene), embree_(std::make_unique<Embree>()) {
  Embree& e = *embree_;
  e.device = new_embree_device();
  const float radius = std::max(scene_bounds(scene).radius(), 1e-6f);
  epsilon_ = 1e-5f * radius;

  // Step 1: the scene BVH, one geometry per surface so that geomID names the surface. Robust
  // traversal, as for the radiosity rays: nothing slips through the edges of a closed box.
  e.scene = rtcNewScene(e.device);
  rtcSetSceneFlags(e.scene, RTC_SCENE_FLAG_ROBUST);
  e.spheres.resize(scene.surfaces.size());
  e.triangle_normals.resize(scene.surfaces.size());
  e.smooth.assign(scene.surfaces.size(), false);
  for (std::size_t s = 0; s < scene.surfaces.size(); ++s) {
    const Surface& surface = scene.surfaces[s];
    RTCGeometry geometry;
    if (surface.csg_solid >= 0) {
      // The solid once, under the ID of its first surface; its other surfaces' IDs stay free.
      const CsgSolid& solid = scene.csg_solids[surface.csg_solid];
      if (solid.primitive_surface.empty() ||
          static_cast<std::size_t>(*std::min_element(solid.primitive_surface.begin(),
                                                     solid.primitive_surface.end())) != s)
        continue;
      geometry = csg_geometry(e.device, solid);
    } else if (surface.sphere && !surface.positions.empty()) {
      e.spheres[s] = fit_sphere(surface);
      geometry = rtcNewGeometry(e.device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
      auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
          geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, sizeof(float) * 4, 1));
      v[0] = e.spheres[s].center.x;
      v[1] = e.spheres[s].center.y;
      v[2] = e.spheres[s].center.z;
      v[3] = e.spheres[s].radius;
      rtcCommitGeometry(geometry);
    } else {
      geometry = triangle_geometry(e.device, surface.positions, surface.triangles);
      std::vector<glm::vec3>& normals = e.triangle_normals[s];
      normals.reserve(surface.triangles.size());
      for (const glm::uvec3& t : surface.triangles) {
        const glm::vec3 n = glm::cross(surface.positions[t.y] - surface.positions[t.x],
                                       surface.positions[t.z] - surface.positions[t.x]);
        const float len = glm::length(n);
        normals.push_back(len > 0.0f ? n / len : glm::vec3(0.0f, 0.0f, 1.0f));
        if (surface.normals.size() == surface.positions.size()) {
          for (const std::uint32_t v : {t.x, t.y, t.z})
            e.smooth[s] = e.smooth[s] || glm::dot(surface.normals[v], normals.back()) < 0.99999f;
        }
      }
    }
    rtcAttachGeometryByID(e.scene, geometry, static_cast<unsigned>(s));
    rtcReleaseGeometry(geometry);
  }
  rtcCommitScene(e.scene);

  // Step 2: the field's per-surface BVHs.
  e.field = std::move(field);
  // Per surface and side (slot 2s + 1 holds a translucent surface's back triangles).
  const std::size_t slots = 2 * scene.surfaces.size();
  e.field_scenes.assign(slots, nullptr);
  e.field_triangles.resize(slots);
  const bool sided = e.field.triangle_back.size() == e.field.triangles.size();
  for (std::size_t t = 0; t < e.field.triangles.size(); ++t) {
    const int s = e.field.triangle_surface[t];
    const std::size_t back = sided && e.field.triangle_back[t] ? 1 : 0;
    if (s >= 0 && static_cast<std::size_t>(s) < scene.surfaces.size())
      e.field_triangles[2 * s + back].push_back(static_cast<unsigned>(t));
  }
  for (std::size_t s = 0; s < slots; ++s) {
    if (e.field_triangles[s].empty()) continue;
    // Each BVH gets its own surface's field vertices only: the whole field's in every one
    // costs surfaces × vertices (water_drop.gltf's 14 216 drops: over 50 GB).
    std::vector<glm::vec3> positions;
    std::unordered_map<unsigned, unsigned> local;
    std::vector<glm::uvec3> tris;
    for (unsigned t : e.field_triangles[s]) {
      glm::uvec3 tri;
      for (int k = 0; k < 3; ++k) {
        const unsigned v = e.field.triangles[t][k];
        const auto [it, fresh] = local.try_emplace(v, static_cast<unsigned>(positions.size()));
        if (fresh) positions.push_back(e.field.positions[v]);
        tri[k] = it->second;
      }
      tris.push_back(tri);
    }
    e.field_scenes[s] = rtcNewScene(e.device);
    rtcSetSceneFlags(e.field_scenes[s], RTC_SCENE_FLAG_ROBUST);
    RTCGeometry geometry = triangle_geometry(e.device, positions, tris);
    rtcAttachGeometry(e.field_scenes[s], geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(e.field_scenes[s]);
  }

  // Step 3: emitters, their power CDF, and what kinds of rays the scene will ever need.
  double power = 0.0, total_area = 0.0;
  glm::dvec3 emitted(0.0);
  emitter_of_triangle_.resize(scene.surfaces.size());
  std::vector<int> emitter_surface;
  for (std::size_t k = 0; k < scene.surfaces.size(); ++k) {
    const Surface& s = scene.surfaces[k];
    const Material& m = scene.materials[s.material];
    has_mirrors_ = has_mirrors_ || m.metallic > 0.0f;
    has_transmission_ = has_transmission_ || m.transmission > 0.0f;
    total_area += surface_area(s);
    // An exact sphere's or CSG solid's light comes by bounces only: its mesh is not what is
    // traced.
    if (!m.emits() || e.spheres[k].radius > 0.0f || s.csg_solid >= 0) continue;
    emitter_of_triangle_[k].assign(s.triangles.size(), -1);
    for (std::size_t i = 0; i < s.triangles.size(); ++i) {
      const glm::uvec3 t = s.triangles[i];
      EmitterTriangle em{s.positions[t.x], s.positions[t.y], s.positions[t.z]};
      const glm::vec3 n = glm::cross(em.b - em.a, em.c - em.a);
      em.area = 0.5f * glm::length(n);
      if (!(em.area > 0.0f)) continue;
      em.normal = glm::normalize(n);
      em.radiance = m.emission * mean_emission_factor(scene, s, i);
      emitter_of_triangle_[k][i] = static_cast<int>(emitters_.size());
      emitters_.push_back(em);
      emitter_surface.push_back(static_cast<int>(k));
      power += static_cast<double>(em.area) * (em.radiance.x + em.radiance.y + em.radiance.z);
      emitter_cdf_.push_back(static_cast<float>(power));
      emitted += std::numbers::pi * static_cast<double>(em.area) * glm::dvec3(em.radiance);
    }
  }
  for (float& c : emitter_cdf_) c = static_cast<float>(c / power);
  area_lights_ = group_area_lights(emitters_, emitter_surface);
  punctual_lights_.reserve(scene.lights.size());
  for (const Light& l : scene.lights) punctual_lights_.push_back(make_punctual_light(l));
  if (scene.sky.sun.on) {
    // The sun: a directional light whose intensity is its irradiance (W/m² per unit colour).
    Light sun;
    sun.name = "sun";
    sun.type = Light::Type::directional;
    sun.direction = -scene.sky.sun.direction();
    sun.intensity = scene.sky.sun.irradiance;
    punctual_lights_.push_back(make_punctual_light(sun));
  }
  for (const Light& l : scene.lights) {
    if (l.type == Light::Type::directional) continue;
    const double solid_angle =
        l.type == Light::Type::point
            ? 4.0 * std::numbers::pi
            : 2.0 * std::numbers::pi * (1.0 - std::cos(0.5 * (l.inner_cone + l.outer_cone)));
    emitted += solid_angle * static_cast<double>(l.intensity) * glm::dvec3(l.color);
  }
  if (total_area > 0.0) default_ambient_ = glm::vec3(emitted / (std::numbers::pi * total_area));
}

TraceScene::~TraceScene() = default;

float TraceScene::emitter_area_pdf(const TraceHit& hit) const {
  if (hit.triangle < 0) return 0.0f;
  const std::vector<int>& map = emitter_of_triangle_[hit.surface];
  if (map.empty()) return 0.0f;
  const int index = map[hit.triangle];
  if (index < 0) return 0.0f;
  const float p = emitter_cdf_[index] - (index > 0 ? emitter_cdf_[index - 1] : 0.0f);
  return p / emitters_[index].area;
}

bool TraceScene::intersect(const glm::vec3& origin, const glm::vec3& direction, float t_max,
                           TraceHit* hit, bool coherent) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  if (coherent) context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  RTCRayHit query;
  query.ray = make_embree_ray(origin, direction, 0.0f, t_max);
  query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  query.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(embree_->scene, &context, &query);
  if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;

  complete_hit(origin, direction, query.ray.tfar, query.hit.geomID, query.hit.primID, query.hit.u,
               query.hit.v, glm::vec3(query.hit.Ng_x, query.hit.Ng_y, query.hit.Ng_z), hit);
  return true;
}

glm::vec3 TraceScene::albedo_factor(const TraceHit& hit) const {
  if (hit.triangle < 0 || !textured(hit.surface)) return glm::vec3(1.0f);
  return albedo_texture_factor(scene_, scene_.surfaces[hit.surface],
                               static_cast<std::size_t>(hit.triangle), hit.bary);
}

glm::vec3 TraceScene::diffuse_at(const TraceHit& hit, const glm::vec3& diffuse) const {
  if (hit.triangle < 0 || !material(hit.surface).base_color_texture.used()) return diffuse;
  return glm::min(diffuse * albedo_factor(hit), glm::vec3(kMaxReflectance));
}

glm::vec3 TraceScene::emission_at(const TraceHit& hit) const {
  const Material& m = material(hit.surface);
  if (hit.triangle < 0 || !m.emissive_texture.used()) return m.emission;
  return m.emission * emission_texture_factor(scene_, scene_.surfaces[hit.surface],
                                              static_cast<std::size_t>(hit.triangle), hit.bary);
}

void TraceScene::complete_hit(const glm::vec3& origin, const glm::vec3& direction, float t,
                              unsigned geometry, unsigned primitive, float u, float v,
                              const glm::vec3& ng, TraceHit* hit) const {
  hit->t = t;
  hit->surface = static_cast<int>(geometry);
  hit->position = origin + hit->t * direction;
  const int csg = scene_.surfaces[hit->surface].csg_solid;
  if (csg >= 0) {
    // The CSG primitive that bounds the solid here decides the surface (its material); the
    // callback left the solid's outward normal in Ng.
    hit->surface = scene_.csg_solids[csg].primitive_surface[primitive];
    hit->triangle = -1;
    hit->geometric_normal = glm::normalize(ng);
    hit->shading_normal = hit->geometric_normal;
    return;
  }
  const FittedSphere& sphere = embree_->spheres[hit->surface];
  if (sphere.radius > 0.0f) {
    hit->triangle = -1;
    hit->geometric_normal = glm::normalize(hit->position - sphere.center);
    hit->shading_normal = hit->geometric_normal;
    return;
  }
  // Normals from our own copy of the triangle, so "front" means glTF's counter-clockwise
  // winding whatever convention Embree's Ng follows.
  const Surface& s = scene_.surfaces[hit->surface];
  hit->triangle = static_cast<int>(primitive);
  hit->bary = glm::vec2(u, v);
  const glm::uvec3 tri = s.triangles[hit->triangle];
  hit->geometric_normal = embree_->triangle_normals[hit->surface][hit->triangle];
  hit->shading_normal = hit->geometric_normal;
  if (embree_->smooth[hit->surface]) {
    const glm::vec3 n =
        (1.0f - u - v) * s.normals[tri.x] + u * s.normals[tri.y] + v * s.normals[tri.z];
    const float len = glm::length(n);
    if (len > 0.0f && glm::dot(n, hit->geometric_normal) > 0.0f) hit->shading_normal = n / len;
  }
}

void TraceScene::intersect_packet(const glm::vec3* origins, const glm::vec3* directions, int count,
                                  TraceHit* hits, bool* found) const {
  assert(count >= 1 && count <= kPacketSize);
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  alignas(64) int valid[kPacketSize];
  alignas(64) RTCRayHit16 query;
  for (int i = 0; i < kPacketSize; ++i) {
    const int k = i < count ? i : 0;  // inactive lanes copy lane 0 and are masked off
    valid[i] = i < count ? -1 : 0;
    query.ray.org_x[i] = origins[k].x;
    query.ray.org_y[i] = origins[k].y;
    query.ray.org_z[i] = origins[k].z;
    query.ray.dir_x[i] = directions[k].x;
    query.ray.dir_y[i] = directions[k].y;
    query.ray.dir_z[i] = directions[k].z;
    query.ray.tnear[i] = 0.0f;
    query.ray.tfar[i] = std::numeric_limits<float>::infinity();
    query.ray.time[i] = 0.0f;
    query.ray.mask[i] = 0xFFFFFFFFu;
    query.ray.id[i] = static_cast<unsigned>(i);
    query.ray.flags[i] = 0;
    query.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    query.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
  }
  rtcIntersect16(valid, embree_->scene, &context, &query);
  for (int i = 0; i < count; ++i) {
    found[i] = query.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
    if (found[i]) {
      complete_hit(origins[i], directions[i], query.ray.tfar[i], query.hit.geomID[i],
                   query.hit.primID[i], query.hit.u[i], query.hit.v[i],
                   glm::vec3(query.hit.Ng_x[i], query.hit.Ng_y[i], query.hit.Ng_z[i]), &hits[i]);
    }
  }
}

bool TraceScene::occluded(const glm::vec3& origin, const glm::vec3& direction, float t_max) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray = make_embree_ray(origin, direction, 0.0f, t_max);
  rtcOccluded1(embree_->scene, &context, &ray);
  // Embree marks an occluded ray by setting tfar to −∞.
  return ray.tfar == -std::numeric_limits<float>::infinity();
}

void TraceScene::occluded_packet(const glm::vec3* origins, const glm::vec3* directions,
                                 const float* t_max, const bool* active, int count,
                                 bool* occluded) const {
  assert(count >= 1 && count <= kPacketSize);
  int first = -1;
  for (int i = 0; i < count; ++i) {
    occluded[i] = false;
    if (first < 0 && active[i]) first = i;
  }
  if (first < 0) return;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  alignas(64) int valid[kPacketSize];
  alignas(64) RTCRay16 rays;
  for (int i = 0; i < kPacketSize; ++i) {
    const bool on = i < count && active[i];
    const int k = on ? i : first;  // inactive lanes copy an active one and are masked off
    valid[i] = on ? -1 : 0;
    rays.org_x[i] = origins[k].x;
    rays.org_y[i] = origins[k].y;
    rays.org_z[i] = origins[k].z;
    rays.dir_x[i] = directions[k].x;
    rays.dir_y[i] = directions[k].y;
    rays.dir_z[i] = directions[k].z;
    rays.tnear[i] = 0.0f;
    rays.tfar[i] = t_max[k];
    rays.time[i] = 0.0f;
    rays.mask[i] = 0xFFFFFFFFu;
    rays.id[i] = static_cast<unsigned>(i);
    rays.flags[i] = 0;
  }
  rtcOccluded16(valid, embree_->scene, &context, &rays);
  // Embree marks an occluded ray by setting tfar to −∞.
  for (int i = 0; i < count; ++i)
    occluded[i] = active[i] && rays.tfar[i] == -std::numeric_limits<float>::infinity();
}

bool TraceScene::has_field() const { return !embree_->field.empty(); }

void TraceScene::set_field_values(DiffuseField field) {
  DiffuseField& f = embree_->field;
  // The BVHs and the primitive-to-triangle maps were made from these.
  assert(field.positions.size() == f.positions.size());
  assert(field.triangles == f.triangles);
  assert(field.triangle_surface == f.triangle_surface);
  assert(field.triangle_back == f.triangle_back);
  assert(field.vertex_radiance.size() == f.positions.size());
  f.vertex_radiance = std::move(field.vertex_radiance);
  f.triangle_radiance = std::move(field.triangle_radiance);
  f.triangle_flat = std::move(field.triangle_flat);
}

glm::vec3 TraceScene::field_radiance(const TraceHit& hit, bool constant, bool back) const {
  const Embree& e = *embree_;
  if (hit.surface < 0) return glm::vec3(0.0f);
  // A surface without back triangles (an opaque one) shows the same field from both sides.
  std::size_t slot = 2 * static_cast<std::size_t>(hit.surface);
  if (back && e.field_scenes[slot + 1]) ++slot;
  if (!e.field_scenes[slot]) return glm::vec3(0.0f);
  RTCScene field_scene = e.field_scenes[slot];
  // The field's triangles lie on the surface (a finer mesh of it), or, for an exact sphere,
  // on the tessellation it was fitted to: a short ray through the hit along the normal finds
  // the field triangle under it (from the centre, radially, on a sphere).
  const FittedSphere& sphere = e.spheres[hit.surface];
  // A CSG solid's tessellation lies up to about a cell off the exact surface.
  const int csg = scene_.surfaces[hit.surface].csg_solid;
  const float delta = csg >= 0
                          ? std::max(200.0f * epsilon_, 1.5f * scene_.csg_solids[csg].cell_size)
                          : 200.0f * epsilon_;
  struct Probe {
    glm::vec3 origin, direction;
    float t_max;
  };
  Probe probes[2];
  int probe_count = 2;
  if (sphere.radius > 0.0f) {
    probes[0] = {sphere.center, hit.geometric_normal, 4.0f * sphere.radius};
    probe_count = 1;
  } else {
    probes[0] = {hit.position + delta * hit.geometric_normal, -hit.geometric_normal, 2.0f * delta};
    probes[1] = {hit.position - delta * hit.geometric_normal, hit.geometric_normal, 2.0f * delta};
  }
  for (int k = 0; k < probe_count; ++k) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit query;
    query.ray = make_embree_ray(probes[k].origin, probes[k].direction, 0.0f, probes[k].t_max);
    query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    query.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(field_scene, &context, &query);
    if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
    const unsigned t = e.field_triangles[slot][query.hit.primID];
    if (constant && !e.field.triangle_radiance.empty()) return e.field.triangle_radiance[t];
    if (!e.field.triangle_flat.empty() && e.field.triangle_flat[t])
      return e.field.triangle_radiance[t];
    const glm::uvec3 tri = e.field.triangles[t];
    const float u = query.hit.u, v = query.hit.v;
    return (1.0f - u - v) * e.field.vertex_radiance[tri.x] + u * e.field.vertex_radiance[tri.y] +
           v * e.field.vertex_radiance[tri.z];
  }
  return glm::vec3(0.0f);
}

}  // namespace radlab
