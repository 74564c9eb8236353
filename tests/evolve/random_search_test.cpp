#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "evogait/evolve/optimizer.h"
#include "test_functions.h"

namespace evogait::evolve {
namespace {

using testing::AskSequence;
using testing::Box;
using testing::Sphere;

// Points are uniform in the box: every dimension has the unit-space mean 1/2 and standard
// deviation 1/sqrt(12) of the uniform distribution.
TEST(RandomSearchTest, UniformInTheBox) {
  const SearchSpace space = Box(4, -2.0, 6.0);
  OptimizerOptions o;
  o.seed = 1;
  o.population_size = 5000;
  auto opt = MakeRandomSearch(space, o);
  const auto points = opt->Ask();
  for (std::size_t d = 0; d < space.size(); ++d) {
    double sum = 0.0, sum2 = 0.0;
    for (const Point& p : points) {
      const double u = (p[d] + 2.0) / 8.0;
      sum += u;
      sum2 += u * u;
    }
    const double mean = sum / 5000.0;
    EXPECT_NEAR(mean, 0.5, 0.015) << d;
    EXPECT_NEAR(std::sqrt(sum2 / 5000.0 - mean * mean), 1.0 / std::sqrt(12.0), 0.01) << d;
  }
}

// With snap_to_levels every grid value of a gene is equally likely, the end levels included
// (snapping a uniform draw would give the ends only half the share).
TEST(RandomSearchTest, SnappedIsUniformOverLevels) {
  const SearchSpace space = Box(1, 0.0, 1.0, 3);
  OptimizerOptions o;
  o.seed = 2;
  o.population_size = 30000;
  o.snap_to_levels = true;
  auto opt = MakeRandomSearch(space, o);
  std::array<int, 3> counts{};
  for (const Point& p : opt->Ask()) ++counts[static_cast<std::size_t>(space.NearestLevel(0, p[0]))];
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);
}

// Random search ignores fitness: told different values, it asks the same points.
TEST(RandomSearchTest, IgnoresFitness) {
  OptimizerOptions o;
  o.seed = 3;
  auto a = MakeRandomSearch(Box(3, 0, 1), o);
  auto b = MakeRandomSearch(Box(3, 0, 1), o);
  const auto seq_a = AskSequence(*a, Sphere, 5);
  const auto negated = [](const Point& x) { return -Sphere(x); };
  const auto seq_b = AskSequence(*b, negated, 5);
  EXPECT_EQ(seq_a, seq_b);
}

// Only the first generation contains the initial_points; later ones are fresh uniform draws.
TEST(RandomSearchTest, InitialPointsOnlyFirst) {
  OptimizerOptions o;
  o.seed = 4;
  o.population_size = 6;
  o.initial_points = {{0.25, 0.75}};
  auto opt = MakeRandomSearch(Box(2, 0, 1), o);
  const auto seq = AskSequence(*opt, Sphere, 4);
  EXPECT_EQ(seq[0][0], o.initial_points[0]);
  for (std::size_t g = 1; g < seq.size(); ++g) {
    for (const Point& p : seq[g]) EXPECT_NE(p, o.initial_points[0]);
  }
}

}  // namespace
}  // namespace evogait::evolve
