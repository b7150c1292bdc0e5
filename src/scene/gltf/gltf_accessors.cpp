#include <cmath>
#include <cstring>

#include "scene/gltf/gltf_reader.h"

namespace radlab {
namespace {

int component_bytes(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

// One component as a float; normalised integers map to [0, 1] or [-1, 1] as glTF 2.0 §3.11.
float decode_component(const unsigned char* p, int component_type, bool normalized) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return normalized ? p[0] / 255.0f : p[0];
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const auto v = static_cast<std::int8_t>(p[0]);
      return normalized ? std::max(v / 127.0f, -1.0f) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0f : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0f, -1.0f) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return static_cast<float>(v);
    }
    default:
      return 0.0f;
  }
}

std::uint32_t decode_index(const unsigned char* p, int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return p[0];
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    default: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

// A run of `count` elements of `element_bytes` each, `stride` apart, starting `offset` bytes
// into a buffer view; checked against the view and its buffer. Returns the first byte.
const unsigned char* checked_elements(const GltfReader& reader, int view_index,
                                      std::uint64_t offset, std::uint64_t count,
                                      std::uint64_t element_bytes, std::uint64_t stride,
                                      const std::string& what) {
  const auto& model = reader.model;
  if (view_index < 0 || static_cast<std::size_t>(view_index) >= model.bufferViews.size()) {
    reader.fail(what + ": bufferView " + std::to_string(view_index) + " out of range");
  }
  const tinygltf::BufferView& view = model.bufferViews[view_index];
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size()) {
    reader.fail(what + ": bufferView " + std::to_string(view_index) + " names buffer " +
                std::to_string(view.buffer) + ", out of range");
  }
  const tinygltf::Buffer& buffer = model.buffers[view.buffer];
  // Each bound is checked before it is added to another, so no sum can wrap around 2^64
  // (tinygltf accepts any 64-bit byteOffset).
  const std::uint64_t size = buffer.data.size();
  const bool view_fits = view.byteOffset <= size && view.byteLength <= size - view.byteOffset;
  const std::uint64_t view_end = view_fits ? view.byteOffset + view.byteLength : size + 1;
  if (!view_fits) {
    reader.fail(what + ": bufferView " + std::to_string(view_index) + " (bytes " +
                std::to_string(view.byteOffset) + ".." + std::to_string(view_end) +
                ") overruns buffer " + std::to_string(view.buffer) + " of " +
                std::to_string(buffer.data.size()) + " bytes");
  }
  // count ≥ 1 here. With offset, count, stride and element size each at most the view's
  // length (itself below the 1 GiB file limit), the end below cannot overflow.
  if (offset > view.byteLength || element_bytes > view.byteLength || count > view.byteLength ||
      stride > view.byteLength + element_bytes) {
    reader.fail(what + ": " + std::to_string(count) + " elements overrun bufferView " +
                std::to_string(view_index) + " of " + std::to_string(view.byteLength) + " bytes");
  }
  const std::uint64_t end = offset + (count - 1) * stride + element_bytes;
  if (end > view.byteLength) {
    reader.fail(what + ": " + std::to_string(count) + " elements from byte " +
                std::to_string(offset) + " overrun bufferView " + std::to_string(view_index) +
                " of " + std::to_string(view.byteLength) + " bytes");
  }
  return buffer.data.data() + view.byteOffset + offset;
}

const tinygltf::Accessor& checked_accessor(const GltfReader& reader, int index,
                                           const std::string& what) {
  if (index < 0 || static_cast<std::size_t>(index) >= reader.model.accessors.size()) {
    reader.fail(what + ": accessor " + std::to_string(index) + " out of range");
  }
  const tinygltf::Accessor& accessor = reader.model.accessors[index];
  if (accessor.count == 0) reader.fail(what + ": accessor " + std::to_string(index) + " is empty");
  if (accessor.count > reader.limits.max_triangles * 3) {
    reader.fail(what + ": accessor " + std::to_string(index) + " has " +
                std::to_string(accessor.count) + " elements, over the limit");
  }
  return accessor;
}

// Applies a sparse accessor's substitutions to dense values (glTF 2.0 §3.6.2.3).
void apply_sparse(const GltfReader& reader, const tinygltf::Accessor& accessor, int components,
                  std::vector<float>* values, const std::string& what) {
  const auto& sparse = accessor.sparse;
  if (sparse.count <= 0 || static_cast<std::size_t>(sparse.count) > accessor.count) {
    reader.fail(what + ": sparse count " + std::to_string(sparse.count) + " is out of range");
  }
  const int index_bytes = component_bytes(sparse.indices.componentType);
  if (index_bytes == 0 || sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
      sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_SHORT ||
      sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) {
    reader.fail(what + ": sparse indices must be unsigned integers");
  }
  const int value_bytes = component_bytes(accessor.componentType) * components;
  const unsigned char* indices =
      checked_elements(reader, sparse.indices.bufferView, std::max(0, sparse.indices.byteOffset),
                       sparse.count, index_bytes, index_bytes, what + " sparse indices");
  const unsigned char* substitutes =
      checked_elements(reader, sparse.values.bufferView, std::max(0, sparse.values.byteOffset),
                       sparse.count, value_bytes, value_bytes, what + " sparse values");
  for (int i = 0; i < sparse.count; ++i) {
    const std::uint32_t target =
        decode_index(indices + i * index_bytes, sparse.indices.componentType);
    if (target >= accessor.count) {
      reader.fail(what + ": sparse index " + std::to_string(target) + " is past the count " +
                  std::to_string(accessor.count));
    }
    for (int c = 0; c < components; ++c) {
      (*values)[std::size_t{target} * components + c] = decode_component(
          substitutes + i * value_bytes + c * component_bytes(accessor.componentType),
          accessor.componentType, accessor.normalized);
    }
  }
}

}  // namespace

int type_components(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
    default:
      return 0;
  }
}

std::vector<float> read_float_accessor(const GltfReader& reader, int index, int components,
                                       const std::string& what) {
  const tinygltf::Accessor& accessor = checked_accessor(reader, index, what);
  const std::string where = what + " (accessor " + std::to_string(index) + ")";
  if (type_components(accessor.type) != components) {
    reader.fail(where + ": expected " + std::to_string(components) + " components");
  }
  const int bytes = component_bytes(accessor.componentType);
  if (bytes == 0)
    reader.fail(where + ": unknown componentType " + std::to_string(accessor.componentType));

  std::vector<float> values(accessor.count * components, 0.0f);
  // An accessor without a buffer view is all zeros until sparse substitution fills it in.
  if (accessor.bufferView >= 0) {
    const std::uint64_t element = std::uint64_t(bytes) * components;
    std::uint64_t stride = element;
    const auto& views = reader.model.bufferViews;
    if (static_cast<std::size_t>(accessor.bufferView) < views.size() &&
        views[accessor.bufferView].byteStride != 0) {
      stride = views[accessor.bufferView].byteStride;
      if (stride < element) {
        reader.fail(where + ": byteStride " + std::to_string(stride) +
                    " is smaller than an element (" + std::to_string(element) + " bytes)");
      }
    }
    const unsigned char* data = checked_elements(reader, accessor.bufferView, accessor.byteOffset,
                                                 accessor.count, element, stride, where);
    for (std::size_t i = 0; i < accessor.count; ++i) {
      for (int c = 0; c < components; ++c) {
        values[i * components + c] = decode_component(data + i * stride + c * bytes,
                                                      accessor.componentType, accessor.normalized);
      }
    }
  } else if (!accessor.sparse.isSparse) {
    reader.fail(where + ": has neither a bufferView nor sparse values");
  }
  if (accessor.sparse.isSparse) apply_sparse(reader, accessor, components, &values, where);
  return values;
}

std::vector<std::uint32_t> read_index_accessor(const GltfReader& reader, int index,
                                               const std::string& what) {
  const tinygltf::Accessor& accessor = checked_accessor(reader, index, what);
  const std::string where = what + " (accessor " + std::to_string(index) + ")";
  if (accessor.type != TINYGLTF_TYPE_SCALAR) reader.fail(where + ": indices must be SCALAR");
  const int type = accessor.componentType;
  if (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
      type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
    reader.fail(where + ": indices must be unsigned byte, short or int");
  }
  if (accessor.bufferView < 0 || accessor.sparse.isSparse) {
    // Sparse indices are legal but no exporter writes them; the float path handles them.
    std::vector<float> as_float = read_float_accessor(reader, index, 1, what);
    return std::vector<std::uint32_t>(as_float.begin(), as_float.end());
  }
  const int bytes = component_bytes(type);
  std::uint64_t stride = bytes;
  const auto& views = reader.model.bufferViews;
  if (static_cast<std::size_t>(accessor.bufferView) < views.size() &&
      views[accessor.bufferView].byteStride > std::size_t(bytes)) {
    stride = views[accessor.bufferView].byteStride;
  }
  const unsigned char* data = checked_elements(reader, accessor.bufferView, accessor.byteOffset,
                                               accessor.count, bytes, stride, where);
  std::vector<std::uint32_t> indices(accessor.count);
  for (std::size_t i = 0; i < accessor.count; ++i)
    indices[i] = decode_index(data + i * stride, type);
  return indices;
}

}  // namespace radlab
