#version 450 core
// Linear radiance to display values: exposure, tone map, sRGB transfer curve. The same formulas
// as radlab::display_color() in src/core/display_transform.cpp; a test keeps them in step.

layout(binding = 0) uniform sampler2D u_radiance;
uniform float u_exposure_scale;  // 2^EV
uniform int u_tone_map;          // 0 clamp, 1 Reinhard

layout(location = 0) out vec4 o_display;

float srgb_encode(float x) {
  x = clamp(x, 0.0, 1.0);
  return x <= 0.0031308 ? 12.92 * x : 1.055 * pow(x, 1.0 / 2.4) - 0.055;
}

void main() {
  vec3 radiance = texelFetch(u_radiance, ivec2(gl_FragCoord.xy), 0).rgb;
  vec3 display;
  for (int c = 0; c < 3; ++c) {
    float v = isnan(radiance[c]) ? 0.0 : max(radiance[c] * u_exposure_scale, 0.0);
    if (u_tone_map == 1) v = v / (1.0 + v);
    display[c] = srgb_encode(v);
  }
  o_display = vec4(display, 1.0);
}
