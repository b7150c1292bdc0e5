#pragma once

#include <cstdint>

#include <glm/vec2.hpp>

namespace radlab {

// The first two dimensions of Sobol's sequence, a (0, 2)-sequence in base 2: every run of 2^m
// points from index 0 puts exactly one point in each of the 2^m elementary intervals of
// [0, 1)² (Kollig & Keller 2002). A pixel's camera samples drawing point `index` (its pass)
// therefore stratify its gather directions however many passes the time allows, where random
// directions leave the noise at 1/√N. `shift_x`, `shift_y`: a digital shift (XOR), which keeps
// the stratification and decorrelates pixels.
inline glm::vec2 sobol_2d(std::uint32_t index, std::uint32_t shift_x, std::uint32_t shift_y) {
  // Dimension 0: van der Corput, the bits of the index reversed.
  std::uint32_t x = index;
  x = (x << 16) | (x >> 16);
  x = ((x & 0x00ff00ffu) << 8) | ((x & 0xff00ff00u) >> 8);
  x = ((x & 0x0f0f0f0fu) << 4) | ((x & 0xf0f0f0f0u) >> 4);
  x = ((x & 0x33333333u) << 2) | ((x & 0xccccccccu) >> 2);
  x = ((x & 0x55555555u) << 1) | ((x & 0xaaaaaaaau) >> 1);
  // Dimension 1: Sobol's second generator matrix (the Pascal matrix mod 2).
  std::uint32_t y = 0;
  for (std::uint32_t v = 1u << 31, n = index; n != 0; n >>= 1, v ^= v >> 1) {
    if (n & 1u) y ^= v;
  }
  // Below 1 in float: the top 24 bits only.
  return glm::vec2(static_cast<float>((x ^ shift_x) >> 8) * 0x1p-24f,
                   static_cast<float>((y ^ shift_y) >> 8) * 0x1p-24f);
}

}  // namespace radlab
