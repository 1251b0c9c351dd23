// Reproducible chance: every face has a 64-bit path hash, made from the run's seed and its root
// face and then, generation by generation, from its position among its parent's children. It
// depends on nothing else (not the thread, not the task, not which faces share a batch), so
// `random` gives every face the same value in every run with the same seed.
//
// The mixing function is SplitMix64's finaliser (Steele, Lea and Flood, "Fast splittable
// pseudorandom number generators", OOPSLA 2014), a bijection of 64-bit words whose output bits
// each depend on every input bit.
#pragma once

#include <cstdint>

namespace anygeo {

inline constexpr std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Adding the golden ratio's multiple before mixing is SplitMix64's step: distinct (h, v) pairs
// give well-separated inputs.
inline constexpr std::uint64_t path_step(std::uint64_t h, std::uint64_t v) {
  return mix64(h + (v + 1) * 0x9E3779B97F4A7C15ull);
}

inline constexpr std::uint64_t root_path(std::uint64_t seed, std::uint32_t root) {
  return path_step(mix64(seed ^ 0x616E7967656F0000ull), root);  // "anygeo": seed 0 is not the zero word
}

inline constexpr std::uint64_t child_path(std::uint64_t parent, std::uint32_t index) {
  return path_step(parent, index);
}

// The top 24 bits as a float in [0, 1): every value is exact, 1 is never reached.
inline float uniform(std::uint64_t path, std::uint32_t stream) {
  return static_cast<float>(path_step(path, stream) >> 40) * 0x1p-24f;
}

}  // namespace anygeo
