#version 450 core
// Sums the delta form factors of the hemicube's cells per id, on the GPU, so that one value
// per receiver is read back instead of the whole id buffer. Weights are fixed point (2^31 is a
// whole hemicube): GLSL 4.5 has atomic adds for integers only.
//
// Each invocation walks a strip of kStrip cells along a row and adds up runs of equal ids
// before touching memory: neighbouring cells mostly see the same receiver, so this issues a
// fraction of the atomics one invocation per cell would.

layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = 0, r32ui) uniform readonly uimage2D u_ids;
layout(std430, binding = 1) readonly buffer Weights { uint weights[]; };
layout(std430, binding = 2) buffer Sums { uint sums[]; };

uniform ivec2 u_size;

const int kStrip = 16;

void main() {
  int y = int(gl_GlobalInvocationID.y);
  int x0 = int(gl_GlobalInvocationID.x) * kStrip;
  if (y >= u_size.y || x0 >= u_size.x) return;
  int x1 = min(x0 + kStrip, u_size.x);
  uint run_id = 0u;
  uint run_sum = 0u;
  for (int x = x0; x < x1; ++x) {
    uint id = imageLoad(u_ids, ivec2(x, y)).r;
    if (id != run_id) {
      if (run_id != 0u && run_sum != 0u) atomicAdd(sums[run_id - 1u], run_sum);
      run_id = id;
      run_sum = 0u;
    }
    if (id != 0u) run_sum += weights[y * u_size.x + x];
  }
  if (run_id != 0u && run_sum != 0u) atomicAdd(sums[run_id - 1u], run_sum);
}
