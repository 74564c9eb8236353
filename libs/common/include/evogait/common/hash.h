// SplitMix64: a fast, well-mixed 64-bit hash used to derive independent seeds (per trial, per
// condition) from one experiment seed. Pure and portable.
#pragma once

#include <cstdint>

namespace evogait {

constexpr std::uint64_t SplitMix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace evogait
