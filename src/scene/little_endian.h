#pragma once
// GLB headers and chunk lengths are little-endian 32-bit words (glTF 2.0, "Binary glTF Layout"),
// as is every machine radlab targets, so a plain copy reads them.

#include <cstdint>
#include <cstring>

namespace radlab {

inline std::uint32_t read_u32(const unsigned char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

}  // namespace radlab
