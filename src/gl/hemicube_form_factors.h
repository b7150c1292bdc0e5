#pragma once

#include <memory>

#include "radiosity/form_factors/form_factors.h"
#include "radiosity/meshing/radiosity_mesh.h"

namespace radlab {

struct HemicubeParams {
  int resolution = 256;  // cells along the full top face (16–1024); sides are N × N/2
  bool jitter = false;   // rotate the hemicube about the normal at random for every view
  float scene_radius = 1.0f;
};

// Form factors from hemicubes rendered with OpenGL (Cohen & Greenberg 1985): from the centre
// of a shooting patch (or, for matrix rows, of a receiving element), the scene's receivers are
// drawn with their ids into an R32UI buffer over the five faces; a compute shader sums each
// cell's delta form factor per id and one value per receiver is read back. Needs a current
// OpenGL 4.5 context for its whole life (OSMesa headless, or the viewer's window).
// Columns (from_patch) keep to physics where that point sample fails: near the shooter an
// element the hemicube saw gets the exact unoccluded form factor, elsewhere at most that, and
// each receiving surface still gets the power the cells carried to it where that is within a
// quarter of the exact values' total (so a closed room loses nothing); no element's
// irradiance exceeds the brightest radiosity in the scene. Rows (to_patches) are bounded by
// their own cells and stay as the hemicube sees them.
std::unique_ptr<FormFactors> make_hemicube_form_factors(const RadiosityMesh& mesh,
                                                        const HemicubeParams& params);

// Shots per second from random patches, with the real path (five faces, the GPU reduction,
// one value per element read back) and with the bare loop that only draws the five faces and
// reads the whole id buffer back: the rasteriser's limit. Needs a current context.
struct HemicubeSpeed {
  double shots_per_second = 0.0;
  double bare_loop_per_second = 0.0;
};
HemicubeSpeed measure_hemicube_speed(const RadiosityMesh& mesh, const HemicubeParams& params,
                                     int shots);

// The delta form factors of one hemicube, normalised to sum to 1, in the atlas layout the
// renderer uses: the top face (N × N) in rows [0, N), then the four half side faces (N × N/2)
// stacked above it, each with its horizon at its bottom row. Row-major, N wide, 3N tall.
std::vector<double> hemicube_delta_form_factors(int resolution);

// The solid angles of a full cube's cells around a point light, normalised to sum to 1 (of
// 4π): six N × N faces stacked, row-major, N wide, 6N tall.
std::vector<double> cube_solid_angles(int resolution);

}  // namespace radlab
