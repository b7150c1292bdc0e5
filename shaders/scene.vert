#version 450 core
// Gouraud shading: the colour is computed per vertex and interpolated across each triangle.
// radiance = emission + color × shade, where shade is 1 (radiosity: colour already holds the
// reflected radiance) or |n·v| (albedo view: a headlight at the eye).

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_color;
layout(location = 3) in vec3 a_emission;

uniform mat4 u_view_projection;
uniform vec3 u_eye;
uniform bool u_headlight;
// Wireframe overlays: one flat colour, pulled towards the eye by a fraction of the depth
// range so that edges lying on their own triangles win the depth test.
uniform bool u_flat;
uniform vec3 u_flat_color;
uniform float u_depth_pull;

out vec3 v_radiance;

void main() {
  gl_Position = u_view_projection * vec4(a_position, 1.0);
  if (u_flat) {
    gl_Position.z -= u_depth_pull * gl_Position.w;
    v_radiance = u_flat_color;
    return;
  }
  float shade = 1.0;
  if (u_headlight) {
    shade = abs(dot(normalize(a_normal), normalize(u_eye - a_position)));
  }
  v_radiance = a_emission + a_color * shade;
}
