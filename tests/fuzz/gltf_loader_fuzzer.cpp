// libFuzzer target for the scene loader (built with -DRADLAB_FUZZ=ON, clang only; .ci/fuzz.sh
// runs it). Every input must either load or throw radlab::Error: anything else that escapes, a
// crash, a sanitizer report, a hang or a huge allocation is a finding.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "scene/gltf/gltf_loader.h"
#include "scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The scene is named as if it lay in the corpus folder, so that the seeds' external buffers
  // (external_ok.bin) resolve there, and everything else stays inside that folder.
  static const std::string path = RADLAB_FUZZ_SCENE_DIR "/fuzz-input.gltf";
  radlab::GltfLoadLimits limits;
  // Small enough that a legitimate but large input cannot trip libFuzzer's 2 GiB malloc limit.
  limits.max_file_bytes = std::size_t{64} << 20;
  limits.max_triangles = 1'000'000;
  limits.texture.max_pixels = std::size_t{1} << 20;  // images decode quickly, and within limits
  std::vector<std::string> warnings;
  try {
    const radlab::Scene scene = radlab::load_gltf_from_memory(
        std::vector<unsigned char>(data, data + size), path, &warnings, limits);
    // What every command does next: the bounds must be computable (finite) for any loaded scene.
    const radlab::Bounds bounds = radlab::scene_bounds(scene);
    if (!(bounds.radius() >= 0.0f) && !scene.surfaces.empty()) __builtin_trap();
  } catch (const radlab::Error&) {
  }
  return 0;
}
