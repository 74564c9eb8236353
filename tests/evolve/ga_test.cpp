#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "evogait/common/error.h"
#include "evogait/evolve/optimizer.h"
#include "test_functions.h"

namespace evogait::evolve {
namespace {

using testing::Box;
using testing::Minimise;
using testing::Rastrigin;
using testing::Sphere;

// Expects ga.Validate(population) to throw an Error naming `field`.
void ExpectInvalid(const GaOptions& ga, int population, const std::string& field) {
  try {
    ga.Validate(population);
    FAIL() << "expected an error naming " << field;
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

// The fitness of every point of one generation.
std::vector<double> Fitness(const std::vector<Point>& points, double (*f)(const Point&)) {
  std::vector<double> out;
  for (const Point& p : points) out.push_back(-f(p));
  return out;
}

// The defaults are valid, and each out-of-range field is rejected by name.
TEST(GaOptionsTest, ValidationNamesTheField) {
  EXPECT_NO_THROW(GaOptions{}.Validate(20));
  GaOptions ga;
  ga.tournament_size = 0;
  ExpectInvalid(ga, 20, "ga.tournament_size");
  ga.tournament_size = 21;
  ExpectInvalid(ga, 20, "ga.tournament_size");
  ga = GaOptions{};
  ga.crossover_rate = 1.5;
  ExpectInvalid(ga, 20, "ga.crossover_rate");
  ga.crossover_rate = -0.1;
  ExpectInvalid(ga, 20, "ga.crossover_rate");
  ga = GaOptions{};
  ga.mutation_rate = 2.0;
  ExpectInvalid(ga, 20, "ga.mutation_rate");
  ga.mutation_rate = std::nan("");
  ExpectInvalid(ga, 20, "ga.mutation_rate");
  ga = GaOptions{};
  ga.mutation_sigma = -1.0;
  ExpectInvalid(ga, 20, "ga.mutation_sigma");
  ga = GaOptions{};
  ga.elitism = 20;
  ExpectInvalid(ga, 20, "ga.elitism");
  ga.elitism = -1;
  ExpectInvalid(ga, 20, "ga.elitism");
  ga = GaOptions{};
  ga.crossover = "one_point";
  ExpectInvalid(ga, 20, "ga.crossover");
}

// MakeGa applies the GA validation.
TEST(GaTest, MakeValidatesGaOptions) {
  OptimizerOptions o;
  o.population_size = 5;
  GaOptions ga;
  ga.elitism = 5;
  EXPECT_THROW(MakeGa(Box(2, 0, 1), o, ga), Error);
}

// On the 10-D sphere over [-5.12, 5.12] the GA gets below 1e-2 within 10000 evaluations for
// each of three seeds (it needs about 3000).
TEST(GaTest, SolvesSphere) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    OptimizerOptions o;
    o.seed = seed;
    o.population_size = 50;
    auto ga = MakeGa(Box(10, -5.12, 5.12), o, GaOptions{});
    const auto r = Minimise(*ga, Sphere, 10000, 1e-2);
    EXPECT_LT(r.best_f, 1e-2) << "seed " << seed << " after " << r.evaluations;
  }
}

// Both crossovers make progress: uniform crossover also solves the sphere to 1e-1.
TEST(GaTest, UniformCrossoverSolvesSphere) {
  OptimizerOptions o;
  o.seed = 4;
  o.population_size = 50;
  GaOptions ga;
  ga.crossover = "uniform";
  auto opt = MakeGa(Box(10, -5.12, 5.12), o, ga);
  EXPECT_LT(Minimise(*opt, Sphere, 20000, 1e-1).best_f, 1e-1);
}

// On 10-D Rastrigin the GA ends, on average over three seeds, at less than a quarter of what
// random search reaches with the same 10000 evaluations.
TEST(GaTest, BeatsRandomSearchOnRastrigin) {
  const SearchSpace space = Box(10, -5.12, 5.12);
  double ga_sum = 0.0, random_sum = 0.0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    OptimizerOptions o;
    o.seed = seed;
    o.population_size = 50;
    auto ga = MakeGa(space, o, GaOptions{});
    auto random = MakeRandomSearch(space, o);
    ga_sum += Minimise(*ga, Rastrigin, 10000).best_f;
    random_sum += Minimise(*random, Rastrigin, 10000).best_f;
  }
  EXPECT_LT(ga_sum / 3.0, 0.25 * (random_sum / 3.0)) << ga_sum / 3.0 << " vs " << random_sum / 3.0;
}

// The `elitism` fittest points of a generation reappear unchanged at the head of the next.
TEST(GaTest, ElitesSurviveUnchanged) {
  OptimizerOptions o;
  o.seed = 5;
  o.population_size = 20;
  GaOptions ga;
  ga.elitism = 3;
  auto opt = MakeGa(Box(4, -5.12, 5.12), o, ga);
  for (int g = 0; g < 10; ++g) {
    const auto points = opt->Ask();
    const auto fitness = Fitness(points, Sphere);
    std::vector<std::size_t> order(points.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return fitness[a] > fitness[b]; });
    opt->Tell(points, fitness);
    const auto next = opt->Ask();
    for (std::size_t e = 0; e < 3; ++e) EXPECT_EQ(next[e], points[order[e]]) << "gen " << g;
  }
}

// Without crossover and mutation every child is a copy of a parent, and selection with one
// elite makes the best point take over the whole population.
TEST(GaTest, SelectionAloneTakesOver) {
  OptimizerOptions o;
  o.seed = 6;
  o.population_size = 20;
  GaOptions ga;
  ga.crossover_rate = 0.0;
  ga.mutation_rate = 0.0;
  ga.elitism = 1;
  auto opt = MakeGa(Box(3, -5.12, 5.12), o, ga);
  const auto first = opt->Ask();
  const Point best =
      *std::min_element(first.begin(), first.end(),
                        [](const Point& a, const Point& b) { return Sphere(a) < Sphere(b); });
  auto points = first;
  for (int g = 0; g < 40; ++g) {
    const auto previous = points;
    opt->Tell(points, Fitness(points, Sphere));
    points = opt->Ask();
    for (const Point& p : points) {
      EXPECT_NE(std::find(previous.begin(), previous.end(), p), previous.end())
          << "generation " << g << " has a point that is not a copy of a parent";
    }
  }
  for (const Point& p : points) EXPECT_EQ(p, best);
}

// Blend crossover of two phases on either side of the wrap point stays on the short arc
// between them instead of blending across the whole range.
TEST(GaTest, BlendCrossoverTakesShortArcOnPhases) {
  SearchSpace space;
  space.dims.push_back({"phase", 0.0, 1.0, 12, true, std::nullopt});
  OptimizerOptions o;
  o.seed = 7;
  o.population_size = 40;
  o.initial_points = {{0.05}, {0.95}};
  o.initial_spread = 0.0;  // the rest of the first population copies the two seeds
  GaOptions ga;
  ga.crossover_rate = 1.0;
  ga.mutation_rate = 0.0;
  ga.elitism = 0;
  auto opt = MakeGa(space, o, ga);
  const auto first = opt->Ask();
  opt->Tell(first, std::vector<double>(first.size(), 0.0));
  int crossed = 0;
  for (const Point& p : opt->Ask()) {
    const double distance_to_zero = std::min(p[0], 1.0 - p[0]);
    EXPECT_LE(distance_to_zero, 0.1 + 1e-12) << p[0];
    if (p[0] != 0.05 && p[0] != 0.95) ++crossed;
  }
  EXPECT_GT(crossed, 0);
}

// Uniform crossover without mutation builds every child gene from one of the parents.
TEST(GaTest, UniformCrossoverCopiesParentGenes) {
  OptimizerOptions o;
  o.seed = 8;
  o.population_size = 30;
  o.initial_points = {{-1.0, -2.0, -3.0}, {1.0, 2.0, 3.0}};
  o.initial_spread = 0.0;
  GaOptions ga;
  ga.crossover = "uniform";
  ga.crossover_rate = 1.0;
  ga.mutation_rate = 0.0;
  ga.elitism = 0;
  auto opt = MakeGa(Box(3, -5.12, 5.12), o, ga);
  const auto first = opt->Ask();
  opt->Tell(first, std::vector<double>(first.size(), 0.0));
  bool mixed = false;
  for (const Point& p : opt->Ask()) {
    for (std::size_t d = 0; d < 3; ++d) {
      EXPECT_TRUE(std::abs(p[d]) == static_cast<double>(d + 1)) << p[d];
    }
    mixed = mixed || (p[0] < 0) != (p[1] < 0) || (p[1] < 0) != (p[2] < 0);
  }
  EXPECT_TRUE(mixed);
}

// Without initial_points the first population spreads over the box; with them it clusters
// within a few initial_spread of the seed.
TEST(GaTest, FirstPopulationAroundInitialPoints) {
  const SearchSpace space = Box(3, 0.0, 10.0);
  OptimizerOptions o;
  o.seed = 9;
  o.population_size = 50;
  o.initial_points = {{2.0, 5.0, 8.0}};
  o.initial_spread = 0.02;  // 0.2 in the space's units
  auto opt = MakeGa(space, o, GaOptions{});
  const auto first = opt->Ask();
  for (const Point& p : first) {
    for (std::size_t d = 0; d < 3; ++d) EXPECT_NEAR(p[d], o.initial_points[0][d], 1.0);
  }
  EXPECT_LT(Summarise(space, 0, first, std::vector<double>(50, 0.0)).diversity, 0.04);
}

// Mutation with a large sigma on a pinned population still explores: without it, copies of one
// seed stay identical.
TEST(GaTest, MutationCreatesVariation) {
  const SearchSpace space = Box(3, 0.0, 10.0);
  OptimizerOptions o;
  o.seed = 10;
  o.population_size = 20;
  o.initial_points = {{5.0, 5.0, 5.0}};
  o.initial_spread = 0.0;
  GaOptions ga;
  ga.mutation_rate = 0.0;
  auto still = MakeGa(space, o, ga);
  ga.mutation_rate = 1.0;
  auto mutating = MakeGa(space, o, ga);
  for (Optimizer* opt : {still.get(), mutating.get()}) {
    const auto first = opt->Ask();
    opt->Tell(first, std::vector<double>(first.size(), 0.0));
  }
  const auto flat = still->Ask();
  const auto varied = mutating->Ask();
  const std::vector<double> zeros(20, 0.0);
  EXPECT_EQ(Summarise(space, 1, flat, zeros).diversity, 0.0);
  EXPECT_GT(Summarise(space, 1, varied, zeros).diversity, 0.03);
}

}  // namespace
}  // namespace evogait::evolve
