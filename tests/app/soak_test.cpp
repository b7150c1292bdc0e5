// Soak: what the viewer does over a long session must not grow. Reloading the Cornell box a
// hundred times through the viewer's own path (load, ProgressiveSession with hemicubes in the
// current context, the Renderer, the ray tracer's TraceScene) leaves the live GL objects and the
// resident memory where they were; so does a long progressive solve. Under AddressSanitizer the
// resident size is not a measure (freed memory sits in ASan's quarantine), so only the GL census
// is checked there; LeakSanitizer checks the rest at exit.

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>

#include <gtest/gtest.h>

#include "app/pipeline/scene_setup.h"
#include "app/viewer/progressive_session.h"
#include "gl/gl_context.h"
#include "gl/gl_object_census.h"
#include "gl/renderer.h"
#include "raytrace/trace_scene.h"
#include "scene/camera.h"

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

namespace radlab {
namespace {

const std::string kCornell = RADLAB_ASSETS_DIR "/cornell_box.gltf";

double resident_mib() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1 << 20);
}

void print_census(const char* when, const GlObjectCensus& c, double mib) {
  std::printf(
      "%s: %d GL objects (buffers %d, textures %d, framebuffers %d, vertex arrays %d, "
      "programs %d), %.1f MiB resident\n",
      when, c.total(), c.buffers, c.textures, c.framebuffers, c.vertex_arrays, c.programs, mib);
}

// One scene opened the way the viewer opens a dropped file, shown for a frame, traced, closed.
// Returns the GL objects alive while it was open.
GlObjectCensus open_show_and_close(Renderer* renderer, const RadiosityOptions& options) {
  auto scene = std::make_unique<Scene>(load_scene_for_command(kCornell));
  auto session = std::make_unique<ProgressiveSession>(*scene, options);
  session->advance(0.0, 3);
  renderer->set_mesh(session->display_mesh());
  renderer->set_colors(session->vertex_radiance());
  renderer->render(default_camera(*scene), scene_bounds(*scene), 64, 64, ShadingSettings{},
                   DisplaySettings{});
  const TraceScene trace(*scene);
  const GlObjectCensus open = count_gl_objects();
  session.reset();  // before the scene it references, as the viewer's LoadedScene does
  return open;
}

TEST(Soak, ReloadingTheCornellBoxAHundredTimesLeaksNothing) {
  const auto context = create_headless_context();
  Renderer renderer;
  RadiosityOptions options;
  options.hemicube_resolution = 64;  // the GL objects matter here, not the form factors

  // Warm up first: allocators, Mesa's shader cache and TBB's threads settle in the first loads.
  GlObjectCensus open;
  for (int i = 0; i < 10; ++i) open = open_show_and_close(&renderer, options);
  const GlObjectCensus before = count_gl_objects();
  EXPECT_GT(open.total(), before.total()) << "the census sees the hemicubes' objects";
  const double mib_before = resident_mib();
  print_census("after 10 loads", before, mib_before);
  for (int i = 0; i < 90; ++i) open_show_and_close(&renderer, options);
  const GlObjectCensus after = count_gl_objects();
  const double mib_after = resident_mib();
  print_census("after 100 loads", after, mib_after);

  EXPECT_GT(before.total(), 0) << "the census sees the renderer's own objects";
  EXPECT_EQ(after, before) << "GL objects leaked across reloads";
  if (!kAddressSanitizer) {
    EXPECT_LT(mib_after - mib_before, 16.0) << "resident memory grew over 90 reloads";
  }
}

TEST(Soak, ALongProgressiveSolveKeepsMemoryFlat) {
  const auto context = create_headless_context();
  const Scene scene = load_scene_for_command(kCornell);
  RadiosityOptions options;
  options.hemicube_resolution = 64;
  options.stop.tolerance = 0.0;  // never converges: every frame shoots
  ProgressiveSession session(scene, options);

  // Time-bounded rather than 10^5 shots, so that CI stays quick; the count is printed.
  const double seconds = kAddressSanitizer ? 6.0 : 15.0;
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  double mib_warm = 0.0;
  GlObjectCensus warm;
  bool measured = false;
  while (elapsed() < seconds) {
    session.advance(0.012);  // the viewer's frame budget
    if (!measured && elapsed() > seconds / 5) {
      mib_warm = resident_mib();
      warm = count_gl_objects();
      measured = true;
    }
  }
  const double mib_end = resident_mib();
  std::printf("%d shots in %.1f s (%.0f a second); resident %.1f -> %.1f MiB\n", session.steps(),
              elapsed(), session.steps() / elapsed(), mib_warm, mib_end);
  EXPECT_TRUE(measured);
  EXPECT_GT(session.steps(), 100);
  EXPECT_EQ(count_gl_objects(), warm);
  EXPECT_TRUE(std::isfinite(session.unshot_fraction()));
  if (!kAddressSanitizer) {
    EXPECT_LT(mib_end - mib_warm, 8.0) << "resident memory grew";
  }
}

}  // namespace
}  // namespace radlab
