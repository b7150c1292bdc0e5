#version 450 core
// Gouraud shading: the colour is computed per vertex and interpolated across each triangle.
// radiance = emission + color × shade, where shade is 1 (radiosity: colour already holds the
// reflected radiance) or |n·v| (albedo view: a headlight at the eye).
// On a textured surface (u_textured) the vertex carries the irradiance instead,
// max(color − emission_mean, 0) / albedo_mean × shade, which scene.frag multiplies by the
// texture's albedo at the pixel.

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_color;
layout(location = 3) in vec3 a_emission;
layout(location = 4) in vec2 a_uv0;
layout(location = 5) in vec2 a_uv1;
layout(location = 6) in vec3 a_albedo_mean;
layout(location = 7) in vec3 a_emission_mean;
#ifdef LIGHT_CORRECTION
// The per-pixel direct light's correction pass (Renderer's second program, built with this
// defined): ρ/π × the area lights' visible share, and their part of a_color
// (DisplayMesh::light_weight, light_direct); zero where the mesh has none (the attributes are
// then off). The frame's own passes leave them out: every varying costs them time a triangle.
layout(location = 8) in vec3 a_light_weight;
layout(location = 9) in vec3 a_light_direct;
layout(location = 10) in vec3 a_light_albedo;  // ρ/π alone, for the shares per pixel
#endif

uniform mat4 u_view_projection;
uniform vec3 u_eye;
uniform bool u_headlight;
uniform bool u_textured;
// Wireframe overlays: one flat colour, pulled towards the eye by a fraction of the depth
// range so that edges lying on their own triangles win the depth test.
uniform bool u_flat;
uniform vec3 u_flat_color;
uniform float u_depth_pull;

out vec3 v_radiance;
out vec2 v_uv0;
out vec2 v_uv1;
#ifdef LIGHT_CORRECTION
out vec3 v_position;
out vec3 v_normal;
out vec3 v_light_weight;
out vec3 v_light_direct;
out vec3 v_light_albedo;
#endif

void main() {
  gl_Position = u_view_projection * vec4(a_position, 1.0);
  v_uv0 = a_uv0;
  v_uv1 = a_uv1;
#ifdef LIGHT_CORRECTION
  v_position = a_position;
  v_normal = a_normal;
  v_light_weight = a_light_weight;
  v_light_direct = a_light_direct;
  v_light_albedo = a_light_albedo;
  if (u_textured) {
    v_light_weight /= max(a_albedo_mean, vec3(1e-6));
    v_light_direct /= max(a_albedo_mean, vec3(1e-6));
    v_light_albedo /= max(a_albedo_mean, vec3(1e-6));
  }
#endif
  if (u_flat) {
    gl_Position.z -= u_depth_pull * gl_Position.w;
    v_radiance = u_flat_color;
    return;
  }
  float shade = 1.0;
  if (u_headlight) {
    shade = abs(dot(normalize(a_normal), normalize(u_eye - a_position)));
  }
  if (u_textured) {
    v_radiance = max(a_color - a_emission_mean, vec3(0.0)) / max(a_albedo_mean, vec3(1e-6)) * shade;
  } else {
    v_radiance = a_emission + a_color * shade;
  }
}
