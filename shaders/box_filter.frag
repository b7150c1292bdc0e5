#version 450 core
// Supersampling's box filter on the GPU: each output pixel gets its share of the n × n radiance
// samples under it (one pass of several, kept as a running mean by blending), so only the small image is
// read back (the references' pixel filter).

layout(binding = 0) uniform sampler2D u_samples;
uniform int u_factor;   // n
uniform float u_scale;  // 1 / (n² × the passes so far, this one included)

layout(location = 0) out vec4 o_radiance;

void main() {
  const ivec2 base = ivec2(gl_FragCoord.xy) * u_factor;
  vec4 sum = vec4(0.0);
  for (int j = 0; j < u_factor; ++j) {
    vec4 row = vec4(0.0);
    for (int i = 0; i < u_factor; ++i) row += texelFetch(u_samples, base + ivec2(i, j), 0);
    sum += row;
  }
  o_radiance = sum * u_scale;
}
