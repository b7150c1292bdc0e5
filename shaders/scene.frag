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

void main() {
  if (!u_textured) {
    o_radiance = vec4(v_radiance, 1.0);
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
  o_radiance = vec4(v_radiance * rho + emission, 1.0);
}
