// libFuzzer target for the OBJ + MTL loader (built with -DRADLAB_FUZZ=ON, clang only;
// .ci/fuzz.sh runs it). Every input must either load or throw radlab::Error: anything else that
// escapes, a crash, a sanitizer report, a hang or a huge allocation is a finding.

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/error.h"
#include "scene/obj/obj_loader.h"
#include "scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The .obj is named as if it lay in the corpus folder, so that the seeds' material libraries
  // (obj_lit.mtl) resolve there, and everything else stays inside that folder.
  static const std::string path = RADLAB_FUZZ_SCENE_DIR "/fuzz-input.obj";
  radlab::LoadLimits limits;
  // Small enough that a legitimate but large input cannot trip libFuzzer's 2 GiB malloc limit.
  limits.max_file_bytes = std::size_t{64} << 20;
  limits.max_triangles = 1'000'000;
  std::string text(reinterpret_cast<const char*>(data), size);
  // An input may carry its own material library after a line "#mtl", as "fuzz.mtl", so that the
  // MTL parser and the material mapping are fuzzed too.
  std::map<std::string, std::string> mtl;
  const std::size_t split = text.find("\n#mtl\n");
  if (split != std::string::npos) {
    mtl["fuzz.mtl"] = text.substr(split + 6);
    text.resize(split + 1);
  }
  std::vector<std::string> warnings;
  try {
    const radlab::Scene scene =
        radlab::load_obj_from_memory(text, path, &warnings, limits, mtl.empty() ? nullptr : &mtl);
    // What every command does next: the bounds must be computable (finite) for any loaded scene.
    const radlab::Bounds bounds = radlab::scene_bounds(scene);
    if (!(bounds.radius() >= 0.0f) && !scene.surfaces.empty()) __builtin_trap();
  } catch (const radlab::Error&) {
  }
  return 0;
}
