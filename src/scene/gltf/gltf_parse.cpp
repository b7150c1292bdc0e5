// Step 1 of loading glTF (gltf_loader.cpp): parse with tinygltf, reading external files only
// from inside the scene's folder.

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "scene/gltf/gltf_preflight.h"
#include "scene/gltf/gltf_reader.h"

namespace radlab {
namespace {

namespace fs = std::filesystem;

struct FolderJail {
  fs::path root;  // canonical
  std::size_t max_bytes;
};

bool inside(const FolderJail& jail, const std::string& path, fs::path* resolved) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(fs::path(path), ec);
  if (ec) return false;
  const fs::path relative = canonical.lexically_relative(jail.root);
  if (relative.empty() || *relative.begin() == "..") return false;
  *resolved = canonical;
  return true;
}

bool jail_file_exists(const std::string& path, void* user) {
  fs::path resolved;
  std::error_code ec;
  return inside(*static_cast<FolderJail*>(user), path, &resolved) &&
         fs::is_regular_file(resolved, ec);
}

// No "~" or environment expansion: a scene names files relative to itself, nothing else.
std::string jail_expand(const std::string& path, void*) { return path; }

bool jail_read(std::vector<unsigned char>* out, std::string* err, const std::string& path,
               void* user) {
  const auto& jail = *static_cast<FolderJail*>(user);
  fs::path resolved;
  if (!inside(jail, path, &resolved)) {
    if (err) *err = "outside the scene's folder";
    return false;
  }
  std::error_code ec;
  const auto size = fs::file_size(resolved, ec);
  if (ec || size > jail.max_bytes) {
    if (err) *err = ec ? "cannot read" : "larger than the file size limit";
    return false;
  }
  std::ifstream in(resolved, std::ios::binary);
  out->resize(size);
  in.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(size));
  if (!in) {
    if (err) *err = "cannot read";
    return false;
  }
  return true;
}

bool jail_write(std::string*, const std::string&, const std::vector<unsigned char>&, void*) {
  return false;
}

// Images are decoded later, by gltf_textures.cpp, and only those a material uses. A URI's bytes
// (a data: URI or a file read through the jail) are kept as they are; an image in a buffer view
// is read from its view then, with the view's range checked (tinygltf 2.7 hands the callback a
// pointer it never checked against the buffer, which is not followed here).
bool keep_image_bytes(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
  if (image->bufferView >= 0) return true;
  if (bytes && size > 0) image->image.assign(bytes, bytes + size);
  image->as_is = true;
  return true;
}

std::string one_line(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  for (std::size_t i = 0; (i = text.find('\n', i)) != std::string::npos;) text.replace(i, 1, "; ");
  // tinygltf quotes a data URI it cannot decode in full, which may be megabytes of base64.
  for (std::size_t i = 0; (i = text.find("data:", i)) != std::string::npos; i += 5) {
    const std::size_t end = std::min(text.find_first_of(" ;'\"", text.find(',', i)), text.size());
    if (end - i > 80) text.replace(i + 60, end - i - 60, "...");
  }
  return text;
}

// `file` has passed the preflight checks.
}  // namespace

tinygltf::Model parse_gltf_model(const std::string& path, const GltfFileBytes& file,
                                 const GltfLoadLimits& limits, std::vector<std::string>* warnings) {
  std::error_code ec;
  FolderJail jail{fs::weakly_canonical(fs::absolute(path, ec).parent_path(), ec),
                  limits.max_file_bytes};

  tinygltf::TinyGLTF parser;
  parser.SetFsCallbacks(
      tinygltf::FsCallbacks{jail_file_exists, jail_expand, jail_read, jail_write, &jail});
  parser.SetImageLoader(keep_image_bytes, nullptr);

  tinygltf::Model model;
  std::string err, warn;
  const std::string base_dir = jail.root.string();
  if (file.bytes.size() > 0xFFFFFFFFu) throw Error(path, "file is too large");
  const auto size = static_cast<unsigned>(file.bytes.size());
  const bool ok =
      file.binary
          ? parser.LoadBinaryFromMemory(&model, &err, &warn, file.bytes.data(), size, base_dir)
          : parser.LoadASCIIFromString(&model, &err, &warn,
                                       reinterpret_cast<const char*>(file.bytes.data()), size,
                                       base_dir);
  if (!ok) throw Error(path, one_line(err.empty() ? "cannot parse glTF" : err));
  if (!warn.empty() && warnings) warnings->push_back(one_line(warn));
  return model;
}

}  // namespace radlab
