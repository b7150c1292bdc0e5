#version 450 core
// Writes linear radiance into the floating-point target; exposure and sRGB come later, in
// display.frag, so the same target serves EXR output and the screen.
// A textured surface: the interpolated irradiance times ρ at the pixel, min(factor × base
// colour texture, 0.999), plus its emission, factor × emissive texture. The textures hold linear
// colour (decoded from sRGB on the CPU); KHR_texture_transform comes as two rows of an affine map.

in vec3 v_radiance;
in vec2 v_uv0;
in vec2 v_uv1;
layout(location = 0) out vec4 o_radiance;

#ifdef LIGHT_CORRECTION
// The per-pixel direct light's correction pass (DisplayMesh::lights, gl/pixel_lights.h), in
// Renderer's second program: each light's exact unoccluded irradiance here, times the
// interpolated weight ρ/π × visible share, less the interpolated direct light the colour
// carries. Added to the frame once a pixel.
in vec3 v_position;
in vec3 v_normal;
in vec3 v_light_weight;
in vec3 v_light_direct;
in vec3 v_light_albedo;
// Each light is 10 vec4: radiance (w: the polygon's vertex count, 3-8), normal (it emits on
// this side only), then the 8 vertices. A uniform block: llvmpipe reads it far faster per pixel
// than a storage buffer.
layout(std140, binding = 0) uniform Lights { vec4 u_light_data[16 * 10]; };
uniform int u_light_count;
// The lights' visible share per pixel (scene/pixel_shares.h), ray-traced at the pixel centres
// this pass draws: rgb the share, a the eye's distance to the point it is of (< 0: none).
uniform bool u_pixel_shares;
uniform sampler2D u_share_texture;
uniform vec3 u_eye;
#endif

uniform bool u_textured;
uniform bool u_has_albedo_texture;
uniform bool u_has_emission_texture;
uniform sampler2D u_albedo_texture;
uniform sampler2D u_emission_texture;
uniform int u_albedo_set;
uniform int u_emission_set;
uniform vec3 u_albedo_row0;
uniform vec3 u_albedo_row1;
uniform vec3 u_emission_row0;
uniform vec3 u_emission_row1;
uniform vec3 u_albedo_factor;
uniform vec3 u_emission_factor;

vec2 transformed(int set, vec3 row0, vec3 row1) {
  vec3 uv = vec3(set == 1 ? v_uv1 : v_uv0, 1.0);
  return vec2(dot(row0, uv), dot(row1, uv));
}

#ifdef LIGHT_CORRECTION
// atan(y, x) for y ≥ 0, by a minimax polynomial in t = min/max (largest error about 1e-5 rad):
// llvmpipe's own atan costs more than the rest of the per-pixel light together.
float angle_of(float y, float x) {
  float ax = abs(x);
  float t = min(ax, y) / max(max(ax, y), 1e-30);
  float s = t * t;
  float r = t * (0.99997726 + s * (-0.33262347 + s * (0.19354346 + s * (-0.11643287 +
                s * (0.05265332 + s * -0.01172120)))));
  if (y > ax) r = 1.57079633 - r;
  return x < 0.0 ? 3.14159265 - r : r;
}

// One edge's term of Lambert's formula: β (n · γ), γ the unit normal of the plane through the
// point and the edge (a, b, relative to the point), β the angle the edge subtends.
float edge_term(vec3 a, vec3 b, vec3 n) {
  a = normalize(a);
  b = normalize(b);
  vec3 c = cross(a, b);
  float len = length(c);
  return len > 0.0 ? angle_of(len, dot(a, b)) * dot(c, n) / len : 0.0;
}

// Lambert's formula, as raytrace/lights/direct_light.cpp's triangle_irradiance: the polygon
// clipped to the half-space in front of the point, E = L · ½ |Σ β_i (n · γ_i)|. The clipped
// polygon's edges are summed as Sutherland–Hodgman would emit them, without building it: an
// edge wholly in front as it is, a crossing edge up to the horizon, and after them the
// horizon's stretch from where the outline leaves the half-space to where it comes back. The
// lights are convex (display_lights), so it leaves and comes back once at most. One edge term
// an edge, chosen by selects rather than branches: llvmpipe runs every branch some pixel of a
// block takes.
vec3 light_irradiance(int l, vec3 p, vec3 n) {
  int base = 10 * l;
  if (dot(p - u_light_data[base + 2].xyz, u_light_data[base + 1].xyz) <= 0.0) return vec3(0.0);
  int count = int(u_light_data[base].w);
  vec3 a = u_light_data[base + 1 + count].xyz - p;
  float da = dot(a, n);
  float sum = 0.0;
  bool crossed = false;
  vec3 exit_point = vec3(0.0), entry_point = vec3(0.0);
  for (int i = 0; i < count; ++i) {
    vec3 b = u_light_data[base + 2 + i].xyz - p;
    float db = dot(b, n);
    bool front_a = da > 0.0, front_b = db > 0.0;
    vec3 x = a + (da / (front_a != front_b ? da - db : 1.0)) * (b - a);
    if (front_a || front_b) sum += edge_term(front_a ? a : x, front_b ? b : x, n);
    if (front_a && !front_b) exit_point = x;
    if (!front_a && front_b) entry_point = x;
    crossed = crossed || front_a != front_b;
    a = b;
    da = db;
  }
  if (crossed) sum += edge_term(exit_point, entry_point, n);
  return u_light_data[base].rgb * (0.5 * abs(sum));
}

// ρ/π × the lights' visible share here: the pixel's own, where its ray hit this surface (the
// same distance, to a part in 500), else the vertices' interpolated.
vec3 light_weight() {
  if (!u_pixel_shares) return v_light_weight;
  vec4 s = texelFetch(u_share_texture, ivec2(gl_FragCoord.xy), 0);
  float d = distance(u_eye, v_position);
  return s.a > 0.0 && abs(s.a - d) <= 2e-3 * d ? v_light_albedo * s.rgb : v_light_weight;
}

vec3 light_correction() {
  vec3 weight = light_weight();
  if (!any(greaterThan(weight, vec3(0.0))) && !any(greaterThan(v_light_direct, vec3(0.0))))
    return vec3(0.0);
  vec3 n = normalize(v_normal);
  vec3 e = vec3(0.0);
  for (int l = 0; l < u_light_count; ++l) e += light_irradiance(l, v_position, n);
  return weight * e - v_light_direct;
}

#endif

void main() {
#ifdef LIGHT_CORRECTION
  vec3 shown = light_correction();
#else
  vec3 shown = v_radiance;
#endif
  if (!u_textured) {
    o_radiance = vec4(shown, 1.0);
    return;
  }
  vec3 rho = u_albedo_factor;
  if (u_has_albedo_texture) {
    rho *= texture(u_albedo_texture, transformed(u_albedo_set, u_albedo_row0, u_albedo_row1)).rgb;
  }
  rho = min(rho, vec3(0.999));
  vec3 emission = u_emission_factor;
  if (u_has_emission_texture) {
    emission *= texture(u_emission_texture,
                        transformed(u_emission_set, u_emission_row0, u_emission_row1)).rgb;
  }
#ifdef LIGHT_CORRECTION
  o_radiance = vec4(shown * rho, 1.0);  // the emission is the frame's
#else
  o_radiance = vec4(shown * rho + emission, 1.0);
#endif
}
