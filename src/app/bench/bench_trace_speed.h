#pragma once

#include <string>
#include <vector>

#include "app/cli_options.h"

namespace radlab {

// The ray tracer's speed, as issue 6 asks it measured: a `--diffuse direct` Whitted frame
// (primary rays, and a shadow ray to each light and emitter a pixel) against Embree's own
// tutorial viewer (Debian's embree-tools: `viewer -i scene.obj ... -o out.ppm`) on the same
// scene, camera and size, in the same run. radlab's time is the BVH build and the frame; the
// viewer's is its whole process (start, OBJ parse, BVH, frame, PPM), so the ratio flatters it
// by its start-up, and against it by its shading (it traces no shadow rays).
struct TraceSpeed {
  std::string scene;   // the file traced
  std::string lights;  // "as authored", or "emitters as point lights"
  int size = 0;
  double seconds = 0.0;
  double rays_per_second = 0.0;
  unsigned long long camera_rays = 0, shadow_rays = 0;
  double process_seconds = -1.0;  // the whole `radlab render`; < 0: it failed
  double embree_seconds = -1.0;  // < 0: not measured (embree_note says why)
  std::string embree_note;
};

// The scene as authored and, where it has emitting surfaces, with point lights in their place.
std::vector<TraceSpeed> measure_trace_speed(const std::string& path, const BenchOptions& options);

std::string trace_speed_report(const std::vector<TraceSpeed>& rows);

}  // namespace radlab
