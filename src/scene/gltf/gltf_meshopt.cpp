// EXT_meshopt_compression: buffer views whose data is meshoptimizer-encoded, decoded with
// Debian's libmeshoptimizer after every size the decoder would trust has been checked
// (its decoders assert on strides they do not support, rather than report them).

#include <cmath>

#include <meshoptimizer.h>

#include "scene/gltf/gltf_compression.h"

namespace radlab {
namespace {

constexpr const char* kMeshopt = "EXT_meshopt_compression";

// meshoptimizer's vertex codec spends at least 2 bits a byte of 16 vertices (a constant
// stream) plus a header and a tail, so nothing honest decodes to more than 64 times its size.
constexpr std::uint64_t kMaxRatio = 64;
constexpr std::uint64_t kSlackBytes = 4096;

std::string string_property(const tinygltf::Value& object, const char* key,
                            const std::string& fallback) {
  if (!object.Has(key)) return fallback;
  const tinygltf::Value& v = object.Get(key);
  return v.IsString() ? v.Get<std::string>() : "(not a string)";
}

void decode_view(const GltfReader& reader, tinygltf::Model* model, std::size_t index,
                 std::uint64_t* decoded_total) {
  tinygltf::BufferView& view = model->bufferViews[index];
  const tinygltf::Value& e = view.extensions.at(kMeshopt);
  const std::string what = "bufferView " + std::to_string(index) + " (" + kMeshopt + ")";
  if (!e.IsObject()) reader.fail(what + ": the extension is not an object");
  const auto require = [&](const char* key) {
    const auto v = extension_count(reader, e, key, what);
    if (!v) reader.fail(what + ": has no " + key);
    return *v;
  };
  const std::uint64_t buffer = require("buffer");
  const std::uint64_t offset = extension_count(reader, e, "byteOffset", what).value_or(0);
  const std::uint64_t length = require("byteLength");
  const std::uint64_t stride = require("byteStride");
  const std::uint64_t count = require("count");
  const std::string mode = string_property(e, "mode", "(none)");
  const std::string filter = string_property(e, "filter", "NONE");

  if (buffer >= model->buffers.size()) {
    reader.fail(what + ": buffer " + std::to_string(buffer) + " out of range");
  }
  const std::vector<unsigned char>& data = model->buffers[buffer].data;
  if (offset > data.size() || length > data.size() - offset) {
    reader.fail(what + ": bytes " + std::to_string(offset) + ".." +
                std::to_string(offset + length) + " overrun buffer " + std::to_string(buffer) +
                " of " + std::to_string(data.size()) + " bytes");
  }
  const bool attributes = mode == "ATTRIBUTES";
  if (!attributes && mode != "TRIANGLES" && mode != "INDICES") {
    reader.fail(what + ": unknown mode '" + mode + "'");
  }
  if (attributes ? (stride == 0 || stride > 256 || stride % 4 != 0)
                 : (stride != 2 && stride != 4)) {
    reader.fail(what + ": byteStride " + std::to_string(stride) + " is not supported in mode " +
                mode + (attributes ? " (a multiple of 4 up to 256)" : " (2 or 4)"));
  }
  if (count == 0) reader.fail(what + ": count is 0");
  if (count > 3 * reader.limits.max_triangles) {
    reader.fail(what + ": count " + std::to_string(count) + " is over the limit");
  }
  if (mode == "TRIANGLES" && count % 3 != 0) {
    reader.fail(what + ": count " + std::to_string(count) + " is not a multiple of 3");
  }
  const bool filter_fits = filter == "NONE" ||
                           (attributes && filter == "OCTAHEDRAL" && (stride == 4 || stride == 8)) ||
                           (attributes && filter == "QUATERNION" && stride == 8) ||
                           (attributes && filter == "EXPONENTIAL");
  if (!filter_fits) {
    reader.fail(what + ": filter '" + filter + "' does not fit mode " + mode + " and byteStride " +
                std::to_string(stride));
  }
  const std::uint64_t size = count * stride;
  if (size != view.byteLength) {
    reader.fail(what + ": count x byteStride = " + std::to_string(size) +
                " bytes differs from the bufferView's byteLength " +
                std::to_string(view.byteLength));
  }
  if (size > kMaxRatio * length + kSlackBytes) {
    reader.fail(what + ": " + std::to_string(size) + " bytes cannot come out of " +
                std::to_string(length) + " compressed bytes");
  }
  *decoded_total += size;
  if (*decoded_total > 4 * std::uint64_t{reader.limits.max_file_bytes}) {
    reader.fail(what + ": decoded buffer views over the limit of " +
                std::to_string(4 * std::uint64_t{reader.limits.max_file_bytes}) + " bytes");
  }

  std::vector<unsigned char> out(size);
  const unsigned char* source = data.data() + offset;
  const int rc = attributes ? meshopt_decodeVertexBuffer(out.data(), count, stride, source, length)
                 : mode == "TRIANGLES"
                     ? meshopt_decodeIndexBuffer(out.data(), count, stride, source, length)
                     : meshopt_decodeIndexSequence(out.data(), count, stride, source, length);
  if (rc != 0) {
    reader.fail(what + ": the compressed data cannot be decoded (meshoptimizer error " +
                std::to_string(rc) + ")");
  }
  if (filter == "OCTAHEDRAL") meshopt_decodeFilterOct(out.data(), count, stride);
  if (filter == "QUATERNION") meshopt_decodeFilterQuat(out.data(), count, stride);
  if (filter == "EXPONENTIAL") meshopt_decodeFilterExp(out.data(), count, stride);

  const int decoded = add_decoded_buffer_view(model, std::move(out));
  tinygltf::BufferView& target = model->bufferViews[index];  // the push_back may have moved it
  target.buffer = model->bufferViews[decoded].buffer;
  target.byteOffset = 0;
  target.extensions.erase(kMeshopt);
}

}  // namespace

std::optional<std::uint64_t> extension_count(const GltfReader& reader,
                                             const tinygltf::Value& object, const char* key,
                                             const std::string& what) {
  if (!object.Has(key)) return std::nullopt;
  const tinygltf::Value& v = object.Get(key);
  const double d = v.IsNumber() ? v.GetNumberAsDouble() : -1.0;
  // Checked as a double first: converting 1e300 to an integer is undefined.
  if (!(d >= 0.0 && d < 9007199254740992.0) || d != std::floor(d)) {
    reader.fail(what + ": " + key + " is not a non-negative whole number");
  }
  return static_cast<std::uint64_t>(d);
}

void decode_meshopt_views(const GltfReader& reader, tinygltf::Model* model) {
  std::uint64_t decoded_total = 0;
  const std::size_t views = model->bufferViews.size();  // not those decoding appends
  for (std::size_t i = 0; i < views; ++i) {
    if (model->bufferViews[i].extensions.count(kMeshopt))
      decode_view(reader, model, i, &decoded_total);
  }
}

}  // namespace radlab
