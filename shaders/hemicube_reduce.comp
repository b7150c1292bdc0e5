#version 450 core
// Sums the delta form factors of the hemicube's cells per id, on the GPU, so that one value
// per receiver is read back instead of the whole id buffer. Weights are fixed point (2^31 is a
// whole hemicube): GLSL 4.5 has atomic adds for integers only.

layout(local_size_x = 16, local_size_y = 16) in;

layout(binding = 0, r32ui) uniform readonly uimage2D u_ids;
layout(std430, binding = 1) readonly buffer Weights { uint weights[]; };
layout(std430, binding = 2) buffer Sums { uint sums[]; };

uniform ivec2 u_size;

void main() {
  ivec2 cell = ivec2(gl_GlobalInvocationID.xy);
  if (cell.x >= u_size.x || cell.y >= u_size.y) return;
  uint id = imageLoad(u_ids, cell).r;
  if (id == 0u) return;
  uint w = weights[cell.y * u_size.x + cell.x];
  if (w != 0u) atomicAdd(sums[id - 1u], w);
}
