#include "radiosity/lights/sky_light.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <glm/geometric.hpp>

#include "radiosity/form_factors/split_mix.h"

namespace radlab {
namespace {

double element_sky(const Element& e, std::size_t index, const Sky& sky,
                   const SkyLightParams& params, int k) {
  const double exact = sky.unoccluded_irradiance(e.normal);
  if (!(exact > 0.0)) return 0.0;
  if (params.rays == nullptr) return exact;
  const glm::vec3 origin = e.center + params.offset * e.normal;
  SplitMix random{0x5c1e5eedull ^ (static_cast<std::uint64_t>(index) * 0x9E3779B97F4A7C15ull)};
  double weight = 0.0, visible = 0.0;
  for (int a = 0; a < k; ++a) {
    for (int b = 0; b < k; ++b) {
      const float u1 = (a + random.next()) / k;  // named: argument order is unspecified
      const float u2 = (b + random.next()) / k;
      const glm::vec3 w = cosine_weighted_direction(e.normal, u1, u2);
      const double l = sky.radiance(w);
      if (!(l > 0.0)) continue;
      weight += l;
      if (!params.rays->occluded(origin, w, 0.0f, std::numeric_limits<float>::infinity()))
        visible += l;
    }
  }
  return weight > 0.0 ? exact * visible / weight : 0.0;
}

double element_sun(const Element& e, const Sun& sun, const SkyLightParams& params) {
  const glm::vec3 s = sun.direction();
  const double cos_theta = glm::dot(e.normal, s);
  if (!(cos_theta > 0.0)) return 0.0;
  if (params.rays) {
    const glm::vec3 origin = e.center + params.offset * e.normal;
    if (params.rays->occluded(origin, s, 0.0f, std::numeric_limits<float>::infinity())) return 0.0;
  }
  return sun.irradiance * cos_theta;
}

}  // namespace

std::vector<double> sky_irradiance(const RadiosityMesh& mesh, const Sky& sky,
                                   const SkyLightParams& params) {
  std::vector<double> out(mesh.elements.size(), 0.0);
  if (!sky.lights()) return out;
  const int k = std::max(
      1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(std::max(params.sky_rays, 1))))));
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, out.size(), 64), [&](const auto& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      const Element& e = mesh.elements[i];
      if (e.covered || !(e.area > 0.0f)) continue;
      double h = 0.0;
      if (sky.has_sky()) h += element_sky(e, i, sky, params, k);
      if (sky.sun.on) h += element_sun(e, sky.sun, params);
      out[i] = h;
    }
  });
  return out;
}

}  // namespace radlab
