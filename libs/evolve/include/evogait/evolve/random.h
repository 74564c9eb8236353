// Portable random variates built on std::mt19937_64.
//
// The engine's output sequence is fixed by the C++ standard, but the distributions in <random>
// are not: libstdc++ and libc++ turn the same engine state into different uniform and normal
// numbers. An experiment must replay bit for bit after a crash and give the same genomes on any
// build, so every optimizer draws only through these functions, each a fixed recipe over the
// raw 64-bit outputs:
//
//   Uniform01:   u = (r >> 11) 2^-53, the top 53 bits as a double in [0, 1) with no rounding.
//   Normal:      Box-Muller on two uniforms, z = sqrt(-2 ln(1 - u1)) cos(2 pi u2); 1 - u1 is in
//                (0, 1], so the logarithm is finite. The sine partner is discarded, so a draw
//                always consumes exactly two engine outputs and carries no hidden state.
//   UniformIndex: rejection of the r below 2^64 mod n, then r mod n: exactly uniform on
//                [0, n) for any n.
//
// The remaining dependence is on std::log and std::cos, which glibc rounds correctly.
#pragma once

#include <cstdint>
#include <random>

namespace evogait::evolve {

using Rng = std::mt19937_64;

// Uniform on [0, 1).
double Uniform01(Rng& rng);

// Uniform on [lo, hi).
double Uniform(Rng& rng, double lo, double hi);

// Standard normal N(0, 1).
double Normal(Rng& rng);

// Uniform integer in [0, n); n must be positive.
std::uint64_t UniformIndex(Rng& rng, std::uint64_t n);

// True with probability p (p <= 0 never, p >= 1 always; always consumes one output).
bool Bernoulli(Rng& rng, double p);

}  // namespace evogait::evolve
