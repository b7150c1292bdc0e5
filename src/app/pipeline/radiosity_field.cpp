#include "app/pipeline/radiosity_field.h"

#include <cstdio>
#include <memory>
#include <numbers>
#include <optional>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

#include "core/stopwatch.h"
#include "gl/gl_context.h"
#include "radiosity/gather_filter.h"
#include "radiosity/indirect_radiosity.h"
#include "radiosity/radiosity_result.h"
#include "raytrace/embree_ray_queries.h"

namespace radlab {

DiffuseField radiosity_field(const RadiosityMesh& mesh,
                             const std::vector<glm::dvec3>& element_radiosity) {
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

}  // namespace

GatheredVertices gather_vertices(const Scene& scene, const RadiosityMesh& mesh,
                                 const std::vector<glm::dvec3>& shown,
                                 const std::vector<glm::dvec3>& indirect,
                                 const VertexGatherParams& params) {
  const Clock::time_point start = Clock::now();
  GatheredVertices out;
  out.total = vertex_radiance(mesh, shown);
  out.indirect = vertex_radiance(mesh, indirect);

  // Step 1: a gather point per vertex that has an uncovered element: the area-weighted
  // normal, and the position moved 1 % of the way towards the elements' centres.
  const std::size_t n = mesh.positions.size();
  std::vector<glm::vec3> normal(n, glm::vec3(0.0f)), centre(n, glm::vec3(0.0f));
  std::vector<float> weight(n, 0.0f);
  std::vector<int> surface(n, -1);
  for (const Element& e : mesh.elements) {
    // A translucent surface keeps its element values: the gather lights one side only.
    if (e.covered || mesh.patches[e.patch].twin >= 0) continue;
    for_each_corner(mesh, e, [&](std::uint32_t i, float area, glm::vec3 n, glm::vec3 c) {
      normal[i] += area * n;
      centre[i] += area * c;
      weight[i] += area;
      surface[i] = e.surface;
    });
  }
  std::vector<GatherPoint> points;
  std::vector<std::uint32_t> vertex_of_point;
  for (std::size_t i = 0; i < n; ++i) {
    const float len = glm::length(normal[i]);
    if (!(weight[i] > 0.0f) || !(len > 0.0f)) continue;
    GatherPoint g;
    g.normal = normal[i] / len;
    g.position = mesh.positions[i] + 0.01f * (centre[i] / weight[i] - mesh.positions[i]);
    g.surface = surface[i];
    points.push_back(g);
    vertex_of_point.push_back(static_cast<std::uint32_t>(i));
  }

  // Step 2: gather over the indirect field, element values unsmoothed, with the mesh's
  // materials (edits included).
  const std::optional<Scene> edited = scene_with_mesh_materials(scene, mesh);
  const TraceScene trace_scene(edited ? *edited : scene, radiosity_field(mesh, indirect));
  // A time budget is the whole call's: the rays get what the set-up left, less the filter's
  // share after them (about 3 µs a point on 2 cores, measured on the furnished room).
  VertexGatherParams for_rays = params;
  if (params.budget_seconds > 0.0) {
    const double filter = params.filter ? 3e-6 * static_cast<double>(points.size()) : 0.0;
    for_rays.budget_seconds = std::max(1e-3, params.budget_seconds - seconds_since(start) - filter);
  }
  const VertexGatherParams fitted = fit_gather_to_budget(trace_scene, points, for_rays);
  out.gather_rays = fitted.gather_rays;
  out.light_samples = fitted.light_samples;
  const std::vector<GatheredRadiance> gathered = gather_at_points(trace_scene, points, fitted);
  // Step 3: the indirect part's noise filtered out of its correction to the element solution
  // (no blotches on flat walls); the direct part stays exact.
  const std::vector<glm::vec3> guide = out.indirect;
  std::vector<std::uint32_t> taken;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (gathered[k].enclosed) continue;
    out.indirect[vertex_of_point[k]] = gathered[k].indirect;
    taken.push_back(vertex_of_point[k]);
  }
  if (params.filter) filter_gathered_indirect(mesh, taken, guide, &out.indirect);
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (gathered[k].enclosed) continue;
    const std::uint32_t i = vertex_of_point[k];
    const glm::vec3 emission =
        glm::vec3(mesh.surface_emission[points[k].surface]) * std::numbers::inv_pi_v<float>;
    out.total[i] = emission + gathered[k].direct + out.indirect[i];
    ++out.gathered;
  }
  return out;
}

// The solution's indirect part per element (the two-pass split), with form factors of its own.
std::vector<glm::dvec3> element_indirect(const Scene& scene, const RadiosityOptions& options,
                                         const RadiosityOutcome& solved) {
  const std::unique_ptr<RayQueries> rays = build_embree_ray_queries(scene);
  const std::unique_ptr<GlContext> context = context_for_form_factors(options);
  const std::unique_ptr<FormFactors> form_factors =
      make_form_factors(solved.mesh, *rays, options, scene_bounds(scene).radius());
  return indirect_radiosity(solved.mesh, solved.state, solved.shown, *form_factors);
}

GatheredVertices gathered_vertices(const Scene& scene, const RadiosityOptions& options,
                                   const RadiosityOutcome& solved, double budget_seconds) {
  const Clock::time_point start = Clock::now();
  const std::vector<glm::dvec3> indirect = element_indirect(scene, options, solved);
  VertexGatherParams params;
  params.gather_rays = options.vertex_gather_rays;
  params.light_samples = options.vertex_gather_light_samples;
  params.filter = options.vertex_gather_filter;
  if (budget_seconds > 0.0) {
    // What the indirect part left; a millisecond at least, so that the budget stays on.
    params.budget_seconds = std::max(1e-3, budget_seconds - seconds_since(start));
  }
  GatheredVertices g = gather_vertices(scene, solved.mesh, solved.shown, indirect, params);
  std::printf("vertex gather: %zu of %zu vertices, %d rays each", g.gathered,
              solved.mesh.positions.size(), g.gather_rays);
  if (g.gather_rays < params.gather_rays || g.light_samples < params.light_samples)
    std::printf(" (%d asked for; %d light samples: what the time limit left)", params.gather_rays,
                g.light_samples);
  std::printf("\n");
  return g;
}

}  // namespace radlab
