#include <cassert>
#include <cmath>

#include <glm/common.hpp>

#include "radiosity/lights/punctual_lights.h"
#include "radiosity/lights/sky_light.h"
#include "radiosity/meshing/translucent_mesh.h"
#include "radiosity/solvers/solver.h"

#include <glm/geometric.hpp>

namespace radlab {

const char* solver_method_name(SolverMethod method) {
  switch (method) {
    case SolverMethod::southwell:
      return "southwell";
    case SolverMethod::gauss_seidel:
      return "gauss-seidel";
    case SolverMethod::jacobi:
      return "jacobi";
    case SolverMethod::direct:
      return "direct";
    case SolverMethod::hierarchical:
      return "hierarchical";
  }
  return "?";
}

bool parse_solver_method(const std::string& text, SolverMethod* method) {
  for (SolverMethod m : {SolverMethod::southwell, SolverMethod::gauss_seidel, SolverMethod::jacobi,
                         SolverMethod::direct, SolverMethod::hierarchical}) {
    if (text == solver_method_name(m)) {
      *method = m;
      return true;
    }
  }
  return false;
}

SolverState initial_state(const RadiosityMesh& mesh, FormFactors& form_factors,
                          const SolverParams& params) {
  SolverState s;
  const std::size_t n = mesh.elements.size();
  s.radiosity.assign(n, glm::dvec3(0.0));
  s.unshot.assign(n, glm::dvec3(0.0));
  s.irradiance.assign(n, glm::dvec3(0.0));
  s.direct_irradiance.assign(n, glm::dvec3(0.0));

  // The point and spot lights first: irradiance = colour × intensity × falloffs × Ω/A.
  std::vector<float> solid_angle(n);
  for (const Light& light : mesh.lights) {
    const glm::dvec3 intensity = glm::dvec3(light.color) * static_cast<double>(light.intensity);
    s.light_power += intensity * emitting_solid_angle(light);
    form_factors.from_point(light.position, solid_angle);
    for (std::size_t i = 0; i < n; ++i) {
      if (solid_angle[i] == 0.0f) continue;
      const glm::vec3 offset = mesh.elements[i].center - light.position;
      const double falloff =
          spot_attenuation(light, offset) * range_window(light, glm::length(offset));
      s.direct_irradiance[i] += intensity * falloff * static_cast<double>(solid_angle[i]);
    }
  }
  // The sky and the sun: what each uncovered element receives directly, through rays.
  if (params.sky.lights()) {
    const std::vector<double> sky = sky_irradiance(
        mesh, params.sky,
        SkyLightParams{params.sky_rays, params.sky_visibility, params.scene_radius * 1e-5f});
    for (std::size_t i = 0; i < n; ++i) {
      if (sky[i] == 0.0) continue;
      s.direct_irradiance[i] += glm::dvec3(sky[i]);
      s.sky_power += glm::dvec3(sky[i] * static_cast<double>(mesh.elements[i].area));
    }
  }
  s.emitted_power = emitted_power(mesh, s);

  for (std::size_t i = 0; i < n; ++i) {
    const Element& e = mesh.elements[i];
    s.radiosity[i] = glm::dvec3(mesh.emission(e));
    if (e.covered) continue;  // hidden under other geometry: it emits into nothing
    s.radiosity[i] = source_radiosity(mesh, s, i);
    s.unshot[i] = s.radiosity[i];
    s.irradiance[i] = s.direct_irradiance[i];
  }
  return s;
}

glm::dvec3 emitted_power(const RadiosityMesh& mesh, const SolverState& state) {
  glm::dvec3 power = state.light_power + state.sky_power;
  for (const Element& e : mesh.elements) {
    if (!e.covered) power += glm::dvec3(mesh.emission(e)) * static_cast<double>(e.area);
  }
  return power;
}

glm::dvec3 source_radiosity(const RadiosityMesh& mesh, const SolverState& state, std::size_t i) {
  const Element& e = mesh.elements[i];
  return glm::dvec3(mesh.emission(e)) +
         glm::dvec3(mesh.reflectance(e)) * state.direct_irradiance[i] +
         transmitted_irradiance(mesh, i, state.direct_irradiance);
}

glm::dvec3 ambient_exitance(const RadiosityMesh& mesh, const SolverState& state) {
  glm::dvec3 unshot_power(0.0), reflectance_area(0.0);
  double area = 0.0;
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    const Element& e = mesh.elements[i];
    if (e.covered) continue;
    unshot_power += state.unshot[i] * static_cast<double>(e.area);
    reflectance_area += (glm::dvec3(mesh.reflectance(e)) + glm::dvec3(mesh.transmittance(e))) *
                        static_cast<double>(e.area);
    area += e.area;
  }
  if (area <= 0.0) return glm::dvec3(0.0);
  const glm::dvec3 mean_reflectance = reflectance_area / area;
  const glm::dvec3 interreflection = 1.0 / (1.0 - mean_reflectance);  // ρ̄ ≤ 0.999
  return interreflection * unshot_power / area;
}

double unshot_fraction(const RadiosityMesh& mesh, const SolverState& state) {
  const double emitted = state.emitted_power.x + state.emitted_power.y + state.emitted_power.z;
  if (emitted <= 0.0) return 0.0;
  double unshot = 0.0;
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    const glm::dvec3 u = glm::abs(state.unshot[i]) * static_cast<double>(mesh.elements[i].area);
    unshot += u.x + u.y + u.z;
  }
  return unshot / emitted;
}

PowerBalance power_balance(const RadiosityMesh& mesh, const SolverState& state) {
  PowerBalance balance;
  balance.emitted = state.emitted_power;
  glm::dvec3 leaving(0.0), arrived(0.0);
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    const Element& e = mesh.elements[i];
    if (e.covered) continue;
    const double a = e.area;
    // What neither side sends on: τ of it leaves from the twin (counted in its radiosity).
    // Summed in double, as the solvers add ρ·H and τ·H: a float ρ + τ rounds, and the
    // balance would miss that rounding (2e-8 of the power with ρ = 0.2, τ = 0.6).
    const glm::dvec3 rho = glm::dvec3(mesh.reflectance(e)) + glm::dvec3(mesh.transmittance(e));
    balance.absorbed += (1.0 - rho) * state.irradiance[i] * a;
    balance.unshot += state.unshot[i] * a;
    arrived += state.irradiance[i] * a;
    leaving += state.radiosity[i] * a;
  }
  // Southwell: what was shot and did not arrive escaped (an open scene) or fell on covered
  // elements. Gathering: what leaves the surfaces and does not arrive on any.
  // The sky's power is what arrived of it, so none of it escapes.
  balance.escaped =
      (state.shooting ? state.shot_power : leaving + state.light_power + state.sky_power) - arrived;
  return balance;
}

}  // namespace radlab
