// Every scene in the bad-input corpus (tests/corpus), loaded in-process as the commands load
// them: each either loads, with finite bounds, or throws radlab::Error naming the file with a
// one-line message, and nothing else escapes. (expected.tsv runs the real binary on a chosen
// part of them; this covers all of them in a fraction of the time.)

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"
#include "scene/scene_loader.h"

namespace radlab {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> corpus_scenes() {
  std::vector<std::string> paths;
  for (const auto& entry : fs::directory_iterator(RADLAB_CORPUS_DIR)) {
    const std::string ext = entry.path().extension().string();
    if (entry.is_regular_file() && (ext == ".gltf" || ext == ".glb" || ext == ".obj"))
      paths.push_back(entry.path().string());
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

TEST(CorpusLoad, EverySceneLoadsOrFailsWithOneLineNamingIt) {
  const std::vector<std::string> paths = corpus_scenes();
  ASSERT_GT(paths.size(), 150u);
  std::size_t loaded = 0, refused = 0;
  for (const std::string& path : paths) {
    SCOPED_TRACE(path);
    std::vector<std::string> warnings;
    try {
      const Scene scene = load_scene(path, &warnings);
      ++loaded;
      const Bounds b = scene_bounds(scene);
      for (int c = 0; c < 3; ++c) EXPECT_TRUE(std::isfinite(b.min[c]) && std::isfinite(b.max[c]));
      for (const std::string& w : warnings) EXPECT_EQ(w.find('\n'), std::string::npos) << w;
    } catch (const Error& e) {
      ++refused;
      EXPECT_EQ(e.subject(), path);
      const std::string what = e.what();
      EXPECT_FALSE(what.empty());
      // Names from the file may hold anything; the commands print them through printable().
      if (path.find("control_chars") == std::string::npos)
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      EXPECT_LT(what.size(), 600u) << what;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "threw something other than radlab::Error: " << e.what();
    }
  }
  std::printf("corpus: %zu scenes loaded, %zu refused\n", loaded, refused);
}

}  // namespace
}  // namespace radlab
