#pragma once

namespace radlab {

// The Newell (Utah) teapot as bicubic Bézier patches: z up, the body's axis on x = y = 0, the
// bottom at z = 0, the lid's knob at z = 3.15, the spout towards +x (its tip at x = 3.525) and
// the handle towards -x (x = -3). Patch p's control point (row i, column j) is
// kTeapotVertices[kTeapotPatches[p][4 * i + j]]; the surface's outward normal is
// dP/d(column) x dP/d(row). Patches 20-23 (the lid's knob) and 28-31 (the bottom) collapse
// their first row to a pole.
inline constexpr int kTeapotPatchCount = 32;
inline constexpr int kTeapotVertexCount = 306;
extern const int kTeapotPatches[kTeapotPatchCount][16];
extern const float kTeapotVertices[kTeapotVertexCount][3];

}  // namespace radlab
