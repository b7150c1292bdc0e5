// Dispersion (issue 16) must leave achromatic scenes alone: a scene without
// KHR_materials_dispersion renders as it did before the spectral code existed, to float
// rounding. The golden images were rendered by the tracers of the commit before it (304fc8e);
// set RADLAB_WRITE_GOLDEN=1 to write them again (only ever from a tracer known to be right).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "core/image_io.h"
#include "raytrace/trace_scene.h"
#include "raytrace/tracers/path_tracer.h"
#include "raytrace/tracers/tile_renderer.h"
#include "raytrace/tracers/whitted_tracer.h"
#include "scene/scene_loader.h"

namespace radlab {
namespace {

// The traced image against its golden, every float within 1e-4 of it, relatively. Bit for bit
// held until an unrelated change to the sampler's layout let the compiler contract and
// vectorise the same sums differently: up to 83 ulps (6e-6) in the Whitted image and 304
// (2e-5) in the path-traced one. A change in what is sampled or shaded moves pixels by
// percents.
void expect_same_as_golden(const Image& image, const std::string& name) {
  const std::string path = std::string(RADLAB_GOLDEN_DIR) + "/" + name;
  const char* write = std::getenv("RADLAB_WRITE_GOLDEN");
  if (write && std::string(write) == "1") write_linear_image(path, image);
  const Image golden = read_linear_image(path);
  ASSERT_EQ(golden.width, image.width);
  ASSERT_EQ(golden.height, image.height);
  int differing = 0, unlike_first = 0;
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const float got = image.pixels[i][c], want = golden.pixels[i][c];
      differing += !(std::fabs(got - want) <= 1e-4f * std::fabs(want) + 1e-30f);
    }
    unlike_first += std::memcmp(&golden.pixels[i], &golden.pixels[0], sizeof(glm::vec3)) != 0;
  }
  EXPECT_EQ(differing, 0) << name << ": pixels that differ from the golden image";
  // A golden worth matching: a picture, not a flat (say black) field any broken tracer makes.
  EXPECT_GT(unlike_first, static_cast<int>(golden.pixels.size()) / 2) << name;
}

// The Cornell box with a mirror block and an exact glass sphere: mirror, glass (refraction,
// Fresnel, total internal reflection), diffuse direct light, all achromatic.
struct MirrorSphereBox {
  std::vector<std::string> warnings;
  Scene scene =
      load_scene(std::string(RADLAB_ASSETS_DIR) + "/cornell_mirror_sphere.gltf", &warnings);
  TraceScene trace{scene};
};

TEST(Achromatic, WhittedImageIsThePreDispersionOne) {
  const MirrorSphereBox box;
  TraceParams params;
  params.diffuse = DiffuseMode::direct;
  params.ambient = box.trace.default_ambient();
  params.light_samples_across_passes = false;  // the golden's sampling (it predates them)
  const WhittedTracer tracer(box.trace, params);
  const Image image = render_image(tracer, box.scene.cameras.at(0), 32, 32, 2, 7);
  expect_same_as_golden(image, "achromatic_whitted_32.exr");
}

TEST(Achromatic, PathTracedImageIsThePreDispersionOne) {
  const MirrorSphereBox box;
  TraceParams params;
  params.max_depth = 6;
  const PathTracer tracer(box.trace, params);
  const Image image = render_image(tracer, box.scene.cameras.at(0), 32, 32, 2, 7);
  expect_same_as_golden(image, "achromatic_path_32.exr");
}

}  // namespace
}  // namespace radlab
