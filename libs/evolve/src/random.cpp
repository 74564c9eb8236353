#include "evogait/evolve/random.h"

#include <cassert>
#include <cmath>
#include <numbers>

namespace evogait::evolve {

double Uniform01(Rng& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

double Uniform(Rng& rng, double lo, double hi) {
  return lo + (hi - lo) * Uniform01(rng);
}

double Normal(Rng& rng) {
  const double u1 = 1.0 - Uniform01(rng);  // (0, 1]
  const double u2 = Uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

std::uint64_t UniformIndex(Rng& rng, std::uint64_t n) {
  assert(n > 0);
  const std::uint64_t threshold = (0 - n) % n;  // 2^64 mod n
  for (;;) {
    const std::uint64_t r = rng();
    if (r >= threshold) return r % n;
  }
}

bool Bernoulli(Rng& rng, double p) {
  return Uniform01(rng) < p;
}

}  // namespace evogait::evolve
