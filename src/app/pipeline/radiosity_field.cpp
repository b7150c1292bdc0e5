#include "app/pipeline/radiosity_field.h"

#include "app/pipeline/pixel_light_probe.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <optional>
#include <span>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

#include "core/stopwatch.h"
#include "gl/gl_context.h"
#include "gl/pixel_lights.h"
#include "radiosity/gather_filter.h"
#include "radiosity/indirect_radiosity.h"
#include "radiosity/meshing/elements_across_geometry.h"
#include "radiosity/radiosity_result.h"
#include "raytrace/embree_ray_queries.h"

namespace radlab {

DiffuseField radiosity_field(const RadiosityMesh& mesh,
                             const std::vector<glm::dvec3>& element_radiosity,
                             const std::vector<bool>* flat_elements) {
  DiffuseField field;
  field.positions = mesh.positions;
  field.vertex_radiance = vertex_radiance(mesh, element_radiosity);
  for (const Element& e : mesh.elements) {
    element_triangles(mesh, e, &field.triangles);
    field.triangle_surface.resize(field.triangles.size(), e.surface);
    const glm::vec3 radiance =  // exitance → radiance
        glm::vec3(element_radiosity[&e - mesh.elements.data()]) * std::numbers::inv_pi_v<float>;
    field.triangle_radiance.resize(field.triangles.size(), radiance);
    if (mesh.translucent())
      field.triangle_back.resize(field.triangles.size(), mesh.patches[e.patch].back ? 1 : 0);
    if (flat_elements)
      field.triangle_flat.resize(field.triangles.size(),
                                 (*flat_elements)[&e - mesh.elements.data()] ? 1 : 0);
  }
  return field;
}

namespace {

// Equal but for float rounding: the mesh keeps exitance, π × the material's radiance.
bool same(const glm::vec3& a, const glm::vec3& b) {
  return glm::all(glm::lessThanEqual(glm::abs(a - b), 1e-6f * glm::max(glm::abs(b), 1e-30f)));
}

// The scene as the mesh has it, where the two differ: the viewer's material edits live in the
// mesh's per-surface ρ and E, which the tracer's shading must see too. Each edited surface
// gets its own material; no edit, no copy.
std::optional<Scene> scene_with_mesh_materials(const Scene& scene, const RadiosityMesh& mesh) {
  std::optional<Scene> out;
  for (std::size_t s = 0; s < scene.surfaces.size() && s < mesh.surface_reflectance.size(); ++s) {
    const Material& m = scene.materials[scene.surfaces[s].material];
    const glm::vec3 emission = mesh.surface_emission[s] * std::numbers::inv_pi_v<float>;
    if (same(mesh.surface_reflectance[s], m.reflectance) && same(emission, m.emission)) continue;
    if (!out) out = scene;
    Material edited = m;
    edited.reflectance = mesh.surface_reflectance[s];
    edited.emission = emission;
    out->materials.push_back(edited);
    out->surfaces[s].material = static_cast<int>(out->materials.size()) - 1;
  }
  return out;
}

// Vertices under or inside other geometry (a floor vertex just inside a box's footprint) take
// the mean of their gathered neighbours on the same surface, a few rings deep. Their own value
// is the element average, dark for the part under the box, and the triangles that straddle
// the contact line would fade the visible floor towards it right where it meets the box, and
// darken what that floor lights in turn.
void fill_enclosed_vertices(const RadiosityMesh& mesh, std::vector<std::uint32_t> pending,
                            std::vector<unsigned char>* known, GatheredVertices* out) {
  if (pending.empty()) return;
  std::vector<std::vector<std::uint32_t>> neighbours(mesh.positions.size());
  std::vector<unsigned char> wanted(mesh.positions.size(), 0);
  for (std::uint32_t i : pending) wanted[i] = 1;
  for (const Element& e : mesh.elements) {
    for_each_polygon(mesh, e, [&](std::span<const std::uint32_t> v) {
      for (std::size_t c = 0; c < v.size(); ++c) {
        const std::uint32_t a = v[c], b = v[(c + 1) % v.size()];
        if (wanted[a]) neighbours[a].push_back(b);
        if (wanted[b]) neighbours[b].push_back(a);
      }
    });
  }
  constexpr int kRings = 3;
  for (int ring = 0; ring < kRings && !pending.empty(); ++ring) {
    std::vector<std::uint32_t> filled, still;
    // Each vertex's five values: total, indirect, area_direct, area_weight, area_albedo.
    std::vector<std::array<glm::vec3, 5>> means;
    auto values = [&](std::uint32_t j) {
      return std::array<glm::vec3*, 5>{&out->total[j], &out->indirect[j], &out->area_direct[j],
                                       &out->area_weight[j], &out->area_albedo[j]};
    };
    for (std::uint32_t i : pending) {
      std::array<glm::vec3, 5> sum{};
      int count = 0;
      for (std::uint32_t j : neighbours[i]) {
        if (!(*known)[j]) continue;
        const std::array<glm::vec3*, 5> v = values(j);
        for (int k = 0; k < 5; ++k) sum[k] += *v[k];
        ++count;
      }
      if (count == 0) {
        still.push_back(i);
        continue;
      }
      filled.push_back(i);
      for (glm::vec3& s : sum) s /= static_cast<float>(count);
      means.push_back(sum);
    }
    // Set after the pass, so that each ring reads only the rings before it.
    for (std::size_t k = 0; k < filled.size(); ++k) {
      const std::array<glm::vec3*, 5> v = values(filled[k]);
      for (int c = 0; c < 5; ++c) *v[c] = means[k][c];
      (*known)[filled[k]] = 1;
    }
    pending = std::move(still);
  }
}

// Per mesh position, the emitted radiance E/π of its elements (their area-weighted mean, as
// vertex_radiance averages the totals).
std::vector<glm::vec3> vertex_emission(const RadiosityMesh& mesh) {
  std::vector<glm::dvec3> emitted(mesh.elements.size());
  for (std::size_t e = 0; e < emitted.size(); ++e)
    emitted[e] = glm::dvec3(mesh.emission(mesh.elements[e]));
  return vertex_radiance(mesh, emitted);
}

}  // namespace

std::vector<glm::vec3> GatheredVertices::reflected() const {
  std::vector<glm::vec3> out = total;
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = glm::max(out[i] - emission[i], 0.0f);
  return out;
}

bool show_gathered_vertices(const GatheredVertices& gathered, bool pixel_direct,
                            DisplayMesh* mesh) {
  mesh->colors = gathered.total;
  mesh->light_weight.clear();
  mesh->light_direct.clear();
  mesh->light_albedo.clear();
  mesh->lights.clear();
  if (!pixel_direct || gathered.lights.empty()) return false;
  mesh->light_weight = gathered.area_weight;
  mesh->light_direct = gathered.area_direct;
  mesh->light_albedo = gathered.area_albedo;
  mesh->lights = gathered.lights;
  if (PixelLights::fits(*mesh)) return true;
  mesh->light_weight.clear();
  mesh->light_direct.clear();
  mesh->light_albedo.clear();
  mesh->lights.clear();
  return false;
}

GatheredVertices gather_vertices(const Scene& scene, const RadiosityMesh& mesh,
                                 const std::vector<glm::dvec3>& shown,
                                 const std::vector<glm::dvec3>& indirect,
                                 const VertexGatherParams& params, int passes,
                                 const RayQueries* rays, int most_passes) {
  const Clock::time_point start = Clock::now();
  GatheredVertices out;
  out.total = vertex_radiance(mesh, shown);
  out.indirect = vertex_radiance(mesh, indirect);
  out.area_direct.assign(out.total.size(), glm::vec3(0.0f));
  out.area_weight.assign(out.total.size(), glm::vec3(0.0f));
  out.area_albedo.assign(out.total.size(), glm::vec3(0.0f));

  // Step 1: a gather point per vertex that has an uncovered element: the area-weighted
  // normal, and the position moved 1 % of the way towards the elements' centres, then lifted
  // onto the highest of its polygons' planes. On a curved model the centres' mean lies inside
  // the solid, under every polygon around the vertex: unlifted, a gather point on the teapot's
  // body sat 1e-5 under its surface, deeper than the rays' offset, its rays met the teapot's
  // own back faces, and 674 of its 3 242 vertices took their neighbours' values instead (the lower
  // body flat and too bright). On a flat surface the lift is nothing.
  const std::size_t n = mesh.positions.size();
  std::vector<glm::vec3> normal(n, glm::vec3(0.0f)), centre(n, glm::vec3(0.0f));
  std::vector<float> weight(n, 0.0f);
  std::vector<int> surface(n, -1);
  std::vector<unsigned char> covered_only(n, 0);
  // A translucent surface keeps its element values: the gather lights one side only.
  auto gathering = [&](const Element& e) { return mesh.patches[e.patch].twin < 0; };
  // The uncovered elements place a vertex's point; a vertex that only covered elements hold is
  // gathered too, placed by them. Covered is a majority verdict: a book pressed between two
  // others, a floor element mostly under the sofa, a pot the plant's ball dips into still
  // show part of themselves, and a final gather's rays land there. Ungathered, those parts
  // read nothing: 5.5 % of the furnished room's gather rays met such a zero, and its traced
  // view was 1.5 % too dark all over. Where a vertex does lie under the geometry, its rays
  // meet back faces, and it takes its neighbours' values (enclosed, below).
  for (const bool covered : {false, true}) {
    for (const Element& e : mesh.elements) {
      if (e.covered != covered || !gathering(e)) continue;
      for_each_corner(mesh, e, [&](std::uint32_t i, float area, glm::vec3 n, glm::vec3 c) {
        if (covered && weight[i] > 0.0f && !covered_only[i]) return;
        covered_only[i] = covered;
        normal[i] += area * n;
        centre[i] += area * c;
        weight[i] += area;
        surface[i] = e.surface;
      });
    }
  }
  std::vector<glm::vec3> moved(n, glm::vec3(0.0f));
  std::vector<float> lift(n, 0.0f);
  for (std::size_t i = 0; i < n; ++i) {
    const float len = glm::length(normal[i]);
    if (!(weight[i] > 0.0f) || !(len > 0.0f)) continue;
    normal[i] /= len;
    moved[i] = mesh.positions[i] + 0.01f * (centre[i] / weight[i] - mesh.positions[i]);
  }
  for (const Element& e : mesh.elements) {
    if (!gathering(e)) continue;
    for_each_corner(mesh, e, [&](std::uint32_t i, float, glm::vec3 facet, glm::vec3) {
      if (e.covered != static_cast<bool>(covered_only[i])) return;  // not among its placers
      // How far along the vertex normal the point must rise to reach this polygon's plane.
      const float below = -glm::dot(facet, moved[i] - mesh.positions[i]);
      const float facing = glm::dot(facet, normal[i]);
      if (below > 0.0f && facing > 0.1f) lift[i] = std::max(lift[i], below / facing);
    });
  }
  std::vector<GatherPoint> points;
  std::vector<std::uint32_t> vertex_of_point;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(weight[i] > 0.0f) || surface[i] < 0 || glm::length(normal[i]) == 0.0f) continue;
    GatherPoint g;
    g.normal = normal[i];
    g.position = moved[i] + lift[i] * g.normal;
    g.surface = surface[i];
    points.push_back(g);
    vertex_of_point.push_back(static_cast<std::uint32_t>(i));
  }
  out.emission = vertex_emission(mesh);
  auto emission_of = [&](std::size_t k) { return out.emission[vertex_of_point[k]]; };
  // A translucent mesh keeps one pass: its twins' values are element values, which a field of
  // vertex totals does not hold.
  passes = mesh.translucent() ? 1 : std::max(1, passes);

  // Step 2: gather over the indirect field, element values unsmoothed, with the mesh's
  // materials (edits included).
  const std::optional<Scene> edited = scene_with_mesh_materials(scene, mesh);
  const Scene& shaded = edited ? *edited : scene;
  TraceScene trace_scene(shaded, radiosity_field(mesh, indirect));
  out.lights = display_lights(trace_scene);
  // A time budget is the whole call's: the rays get what the set-up left, less the filter's
  // share after them (about 3 µs a point on 2 cores, measured on the furnished room): the first
  // pass fitted to an even share of it by its pilot, each further pass refitted to what the
  // pass before it took (refit_gather_rays; it casts no direct light, and reads the field where
  // the first casts a shadow ray).
  auto filter_seconds = [&](int filtered_passes) {
    return params.filter ? 3e-6 * static_cast<double>(points.size()) * filtered_passes : 0.0;
  };
  VertexGatherParams for_rays = params;
  if (params.budget_seconds > 0.0) {
    for_rays.budget_seconds = std::max(
        1e-3, (params.budget_seconds - seconds_since(start) - filter_seconds(passes)) / passes);
    for_rays.after_most_seconds = params.after_most_seconds / passes;
  }
  VertexGatherParams fitted = fit_gather_to_budget(trace_scene, points, for_rays);
  // Where the pilot found rays for more passes than were planned (most_passes, under render
  // --time-limit), the passes take them, each of at least kFewestRaysAPass: a further pass
  // reads the first's vertex values where its rays land, not the solve's elements, whose
  // coarse patches shoot their mean over their dark parts too. With that bias gone, half the
  // rays a pass did better (render at fixed settings, coarse patches of 4x4 elements, 1 pass
  // of 81 rays / 2 of 49: the teapot box 3.26 / 2.72 %, the sphere box 2.92 / 2.42 %;
  // 2 of 25: 3.03 and 2.91 %). Down to 16 a pass, as time_budget plans them: at those
  // settings, the mean of three gather seeds, the teapot box's 1 pass of 36 / 2 of 16 3.00 /
  // 2.80 % (2 of 9 3.67 % against 1 of 16 3.38 %); under render --time-limit S, two gather
  // seeds, 25 -> 16 a pass: the teapot box at S = 0.25 1 pass of 36 3.31-3.37 % -> 2 of 16
  // 2.82-2.83 %, the sphere box at S = 0.2 1 of 25 4.12-4.24 % -> 2 of 16 3.49-3.77 %, at 0.25
  // 1 of 36 2.97 / 3.81 % -> 3.06 / 2.64 %.
  constexpr int kFewestRaysAPass = 16;
  if (most_passes > passes && params.budget_seconds > 0.0 && !mesh.translucent()) {
    // The nearest square (the further passes are refitted to the time the first one took).
    const int k = static_cast<int>(
        std::lround(std::sqrt(static_cast<double>(fitted.gather_rays) / most_passes)));
    if (k * k >= kFewestRaysAPass) {
      passes = most_passes;
      fitted.gather_rays = k * k;
    }
  }
  out.gather_rays = fitted.gather_rays;
  out.light_samples = fitted.light_samples;
  Clock::time_point pass_start = Clock::now();
  const std::vector<GatheredRadiance> first = gather_at_points(trace_scene, points, fitted);
  double last_seconds = seconds_since(pass_start);
  int last_rays = fitted.gather_rays;
  std::vector<std::uint32_t> taken, enclosed;
  for (std::size_t k = 0; k < points.size(); ++k)
    (first[k].enclosed ? enclosed : taken).push_back(vertex_of_point[k]);
  out.gathered = taken.size();

  // Step 3, once a pass: the indirect part's noise filtered out of its correction to the
  // values before (no blotches on flat walls); the direct part stays exact; vertices under
  // geometry take their neighbours'.
  std::vector<glm::vec3> guide = out.indirect;
  // Each pass's noise, by which the filter tells it from what the rays resolved.
  std::vector<float> noise(n, 0.0f);
  GatherFilterParams filter_params;
  filter_params.noise = &noise;
  filter_params.radius_in_elements = kBilateralRadiusInElements;
  auto take = [&](const std::vector<GatheredRadiance>& gathered) {
    for (std::size_t k = 0; k < points.size(); ++k) {
      if (first[k].enclosed) continue;
      out.indirect[vertex_of_point[k]] = gathered[k].indirect;
      noise[vertex_of_point[k]] = gathered[k].indirect_noise;
    }
    if (params.filter) filter_gathered_indirect(mesh, taken, guide, &out.indirect, filter_params);
    std::vector<unsigned char> known(n, 0);
    for (std::size_t k = 0; k < points.size(); ++k) {
      if (first[k].enclosed) continue;
      const std::uint32_t i = vertex_of_point[k];
      out.total[i] = emission_of(k) + first[k].direct + out.indirect[i];
      out.area_direct[i] = first[k].area_direct;
      out.area_weight[i] = first[k].area_weight;
      out.area_albedo[i] = first[k].albedo;
      known[i] = 1;
    }
    fill_enclosed_vertices(mesh, enclosed, &known, &out);
  };
  take(first);
  constexpr int kProbeLightSamples = 16;  // a probe: a few thousand points
  const LightCorrectionProbe probe =
      probe_light_correction(mesh, trace_scene, out, kProbeLightSamples);
  out.light_correction = probe.falloff;
  out.light_correction_shadows = probe.with_shadows;

  // Step 4: each further pass gathers the indirect light again, its rays reading the last
  // pass's indirect vertex values where they land (with the direct light there by a shadow
  // ray, as before). The first pass's rays read the solve's element values there, which are
  // too dark where light bounces between surfaces close together (a box's face above the
  // floor it stands on: 3 % on the Cornell box); each pass puts that error one bounce
  // further away, where ρ shrinks it.
  // Where an element's edges cross other geometry its rays read its solved value, as the
  // first pass's did (the occluded box's front room, lit through a doorway, took 13 % error
  // instead of 9.7 % from light carried under its partition).
  if (passes > 1) {
    // One field for the further passes; each swaps in the last pass's vertex values.
    // The ray queries see geometry only, which the mesh's material edits leave alone.
    std::unique_ptr<RayQueries> built;
    if (!rays) rays = (built = build_embree_ray_queries(scene)).get();
    const std::vector<bool> crossed = elements_across_geometry(mesh, *rays);
    DiffuseField further = radiosity_field(mesh, indirect, &crossed);
    for (int pass = 1; pass < passes; ++pass) {
      DiffuseField field = further;
      field.vertex_radiance = out.indirect;
      trace_scene.set_field_values(std::move(field));  // the same triangles: BVHs kept
      VertexGatherParams again = fitted;
      again.hits_read_vertices = true;
      again.direct = false;  // the first pass's direct light stays
      again.seed = fitted.seed + static_cast<std::uint32_t>(pass);
      if (params.budget_seconds > 0.0)
        again.gather_rays = refit_gather_rays(
            params, fitted.gather_rays, last_rays, last_seconds,
            params.budget_seconds - seconds_since(start) - filter_seconds(passes - pass),
            passes - pass);
      guide = out.indirect;
      pass_start = Clock::now();
      take(gather_at_points(trace_scene, points, again));
      last_seconds = seconds_since(pass_start);
      last_rays = again.gather_rays;
    }
    out.gather_rays = last_rays;
  }
  out.passes = passes;
  return out;
}

// The solution's indirect part per element (the two-pass split), with form factors of its own.
std::vector<glm::dvec3> element_indirect(const Scene& scene, const RadiosityOptions& options,
                                         const RadiosityOutcome& solved, const RayQueries* rays) {
  std::unique_ptr<RayQueries> built;
  if (!rays) rays = (built = build_embree_ray_queries(scene)).get();
  const std::unique_ptr<GlContext> context = context_for_form_factors(options);
  const std::unique_ptr<FormFactors> form_factors =
      make_form_factors(solved.mesh, *rays, options, scene_bounds(scene).radius());
  return indirect_radiosity(solved.mesh, solved.state, solved.shown, *form_factors);
}

GatheredVertices gathered_vertices(const Scene& scene, const RadiosityOptions& options,
                                   const RadiosityOutcome& solved, double budget_seconds,
                                   double after_most_seconds) {
  const Clock::time_point start = Clock::now();
  // One set of ray queries for the indirect part's form factors and the further passes.
  const std::unique_ptr<RayQueries> rays = build_embree_ray_queries(scene);
  const std::vector<glm::dvec3> indirect = element_indirect(scene, options, solved, rays.get());
  VertexGatherParams params;
  params.gather_rays = options.vertex_gather_rays;
  params.light_samples = options.vertex_gather_light_samples;
  params.filter = options.vertex_gather_filter;
  params.most_gather_rays = options.vertex_gather_most_rays;
  params.after_most_seconds = after_most_seconds;
  if (budget_seconds > 0.0) {
    // What the indirect part left; a millisecond at least, so that the budget stays on.
    params.budget_seconds = std::max(1e-3, budget_seconds - seconds_since(start));
  }
  GatheredVertices g =
      gather_vertices(scene, solved.mesh, solved.shown, indirect, params,
                      options.vertex_gather_passes, rays.get(), options.vertex_gather_most_passes);
  std::printf("vertex gather: %zu of %zu vertices, %d rays each", g.gathered,
              solved.mesh.positions.size(), g.gather_rays);
  if (g.gather_rays < params.gather_rays || g.light_samples < params.light_samples)
    std::printf(" (%d asked for; %d light samples: what the time limit left)", params.gather_rays,
                g.light_samples);
  else if (g.gather_rays > params.gather_rays)
    std::printf(" (%d asked for, up to %d where they fit: the time limit left more)",
                params.gather_rays, params.most_gather_rays);
  if (g.passes > options.vertex_gather_passes)
    std::printf(", %d passes (the time limit left rays enough for each)", g.passes);
  std::printf("\n");
  return g;
}

}  // namespace radlab
