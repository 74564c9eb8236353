#include "evogait/evolve/random.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>

namespace evogait::evolve {
namespace {

// Uniform01 is the documented recipe over the engine's raw output, so it is the same on every
// standard library.
TEST(RandomTest, Uniform01IsTopBitsOfEngineOutput) {
  Rng a(42);
  Rng b(42);
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t raw = b();
    EXPECT_EQ(Uniform01(a), static_cast<double>(raw >> 11) / 9007199254740992.0);
  }
}

// Uniform01 stays in [0, 1) with the mean and variance of the uniform distribution.
TEST(RandomTest, Uniform01Moments) {
  Rng rng(1);
  const int n = 200000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = Uniform01(rng);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.5, 0.005);
  EXPECT_NEAR(sum2 / n - mean * mean, 1.0 / 12.0, 0.002);
}

// Uniform(lo, hi) stays in [lo, hi).
TEST(RandomTest, UniformRange) {
  Rng rng(2);
  for (int i = 0; i < 10000; ++i) {
    const double v = Uniform(rng, -3.0, 5.0);
    ASSERT_GE(v, -3.0);
    ASSERT_LT(v, 5.0);
  }
}

// Normal has mean 0, variance 1 and the normal's tail mass beyond 2 sigma (4.55%).
TEST(RandomTest, NormalMoments) {
  Rng rng(3);
  const int n = 200000;
  double sum = 0.0, sum2 = 0.0;
  int tail = 0;
  for (int i = 0; i < n; ++i) {
    const double z = Normal(rng);
    ASSERT_TRUE(std::isfinite(z));
    sum += z;
    sum2 += z * z;
    if (std::abs(z) > 2.0) ++tail;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.015);
  EXPECT_NEAR(static_cast<double>(tail) / n, 0.0455, 0.003);
}

// A normal draw consumes exactly two engine outputs, so it carries no hidden state.
TEST(RandomTest, NormalConsumesTwoOutputs) {
  Rng a(4);
  Rng b(4);
  Normal(a);
  b.discard(2);
  EXPECT_EQ(a(), b());
}

// UniformIndex stays in [0, n) and hits every value about equally often.
TEST(RandomTest, UniformIndexIsUniform) {
  Rng rng(5);
  std::array<int, 7> counts{};
  const int n = 70000;
  for (int i = 0; i < n; ++i) {
    const std::uint64_t k = UniformIndex(rng, 7);
    ASSERT_LT(k, 7u);
    ++counts[k];
  }
  for (int c : counts) EXPECT_NEAR(c, n / 7, 400);
  EXPECT_EQ(UniformIndex(rng, 1), 0u);
  const std::uint64_t big = (std::uint64_t{1} << 63) + 12345;
  for (int i = 0; i < 1000; ++i) ASSERT_LT(UniformIndex(rng, big), big);
}

// Bernoulli(p) is never true at 0, always at 1, and true about p of the time in between.
TEST(RandomTest, BernoulliFrequency) {
  Rng rng(6);
  int hits = 0;
  for (int i = 0; i < 100000; ++i) {
    ASSERT_FALSE(Bernoulli(rng, 0.0));
    ASSERT_TRUE(Bernoulli(rng, 1.0));
    if (Bernoulli(rng, 0.3)) ++hits;
  }
  EXPECT_NEAR(hits / 100000.0, 0.3, 0.005);
}

}  // namespace
}  // namespace evogait::evolve
