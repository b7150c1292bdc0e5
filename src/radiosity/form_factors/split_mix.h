#pragma once

#include <cstdint>

namespace radlab {

// A small counter-based generator (SplitMix64): seeded by what it samples (an element–patch
// pair, a link), the same pair always draws the same numbers, whatever the thread or the
// order of the work.
struct SplitMix {
  std::uint64_t state;
  // Uniform in [0, 1), 24 bits.
  float next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<float>(z >> 40) * (1.0f / 16777216.0f);
  }
};

}  // namespace radlab
