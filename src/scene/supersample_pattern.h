#pragma once

#include <glm/vec2.hpp>

namespace radlab {

// How `supersample` N (N × N samples a pixel) is laid out, by the GL renderer and by the
// Gouraud view's camera rays alike (raytrace/tracers/gouraud_frame.h). A plain N × N grid puts
// every sample of a row at the same height, so a horizontal edge's coverage comes out in steps
// of 1/N: with the Cornell box's light (radiance 18 beside 0.2) one row of edge pixels then
// made 40 % of the Gouraud view's squared error at N = 16. So for N a multiple of 4, the
// samples form an (N/4)-grid drawn 16 times, each time shifted within the grid's cell to one
// cell of a 16-rooks pattern: the same N² samples, but 4N distinct rows and columns.
struct SamplePlan {
  int grid = 1;    // samples across a pixel per pass
  int passes = 1;  // shifted passes, accumulated
};

inline SamplePlan sample_plan(int supersample) {
  if (supersample >= 4 && supersample % 4 == 0) return {supersample / 4, 16};
  return {supersample, 1};
}

// Pass k's shift in grid cells, in (-0.5, 0.5): the first 16 points of the 2D Sobol sequence
// on a 16 × 16 grid (x by bit reversal, y by Sobol's second dimension), digitally shifted by
// 8 so that pass 0 lies near the cell's centre. No two passes share a row or a column, and
// every prefix of 2, 4 or 8 passes is itself a rooks pattern on its coarser grid: a render
// cut short at such a prefix is still stratified. x runs right, y up (GL's window axes).
inline glm::vec2 rook_offset(int k, int passes) {
  if (passes == 1) return glm::vec2(0.0f);
  static constexpr int kColumns[16] = {0, 8, 4, 12, 2, 10, 6, 14, 1, 9, 5, 13, 3, 11, 7, 15};
  static constexpr int kRows[16] = {0, 8, 12, 4, 10, 2, 6, 14, 15, 7, 3, 11, 5, 13, 9, 1};
  const int x = kColumns[k % 16] ^ 8, y = kRows[k % 16] ^ 8;
  return glm::vec2((x + 0.5f) / 16.0f - 0.5f, (y + 0.5f) / 16.0f - 0.5f);
}

}  // namespace radlab
