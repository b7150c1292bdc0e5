#pragma once

#include <cstdint>

namespace radlab {

// A small PCG32 generator seeded by hashing (seed, pixel, sample), so every camera sample draws
// the same numbers whatever thread renders it, in whatever order: images are reproducible.
class Sampler {
 public:
  Sampler() : Sampler(0, 0, 0) {}
  Sampler(std::uint32_t seed, std::uint32_t pixel, std::uint32_t sample) {
    state_ = mix(mix(mix(0x853c49e6748fea9bull ^ seed) ^ pixel) ^ (std::uint64_t{sample} << 32));
    inc_ = (mix(state_ ^ 0xda3e39cb94b95bdbull) << 1u) | 1u;
    next();
    scramble_ = mix(mix(0x2545f4914f6cdd1dull ^ seed) ^ pixel);
    sample_ = sample;
  }

  // Which camera sample of its pixel this is (the pass), for sequences that stratify a
  // pixel's samples across passes (raytrace/low_discrepancy.h).
  std::uint32_t sample_index() const { return sample_; }
  // Random bits of the pixel alone (the same for all its samples): the digital shift that
  // decorrelates neighbouring pixels' sequences. Two 32-bit words, one per dimension.
  std::uint32_t pixel_scramble(int dimension) const {
    return static_cast<std::uint32_t>(dimension == 0 ? scramble_ : scramble_ >> 32);
  }

  std::uint32_t next() {
    const std::uint64_t old = state_;
    state_ = old * 6364136223846793005ull + inc_;
    const auto xorshifted = static_cast<std::uint32_t>(((old >> 18u) ^ old) >> 27u);
    const auto rot = static_cast<std::uint32_t>(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
  }

  // Uniform in [0, 1).
  float uniform() { return static_cast<float>(next() >> 8) * 0x1p-24f; }

 private:
  // SplitMix64's finaliser: a bijective avalanche of the key.
  static std::uint64_t mix(std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }

  std::uint64_t state_ = 0;
  std::uint64_t inc_ = 1;
  std::uint64_t scramble_ = 0;
  std::uint32_t sample_ = 0;
};

}  // namespace radlab
