#include "app/render_compare.h"

#include <cstdio>
#include <filesystem>
#include <string>

#include "core/display_transform.h"
#include "core/error.h"
#include "core/image_compare.h"
#include "core/image_io.h"

namespace radlab {
namespace {

// The reference as the display sees it: PNGs are display values already; linear images go
// through the same exposure and tone map as the render.
Image8 load_reference(const std::string& path, const DisplaySettings& display) {
  ImageFormat format;
  if (!image_format_from_path(path, &format)) {
    throw Error(path, "reference must be .png, .exr or .pfm");
  }
  if (format == ImageFormat::png) return read_png(path);
  return to_display(read_linear_image(path), display);
}

std::string diff_path(const std::string& output) {
  std::filesystem::path p(output);
  return (p.parent_path() / (p.stem().string() + "-diff.png")).string();
}

}  // namespace

int compare_with_reference(const RenderOptions& options, const Image8& image) {
  const Image8 reference = load_reference(options.compare, options.display);
  const ImageDifference d = compare_images(image, reference, options.compare_settings);
  if (!d.same_size) {
    std::fprintf(stderr, "compare: %s is %dx%d, the render is %dx%d: they differ\n",
                 options.compare.c_str(), reference.width, reference.height, image.width,
                 image.height);
    return 3;
  }
  const bool match = images_match(d, options.compare_settings);
  std::printf(
      "compare: %.3f %% of pixels differ by more than %.3f (threshold %.3f %%); "
      "mean |difference| %.5f, max %.3f: %s\n",
      100.0 * d.share_differing, options.compare_settings.pixel_tolerance,
      100.0 * options.compare_settings.threshold, d.mean_abs, d.max_abs,
      match ? "match" : "DIFFERENT");
  if (match) return 0;
  const std::string diff = diff_path(options.output);
  write_png(diff, difference_image(image, reference, options.compare_settings));
  std::printf("compare: wrote %s\n", diff.c_str());
  return 3;
}

}  // namespace radlab
