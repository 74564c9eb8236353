#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "evogait/common/error.h"
#include "evogait/evolve/optimizer.h"
#include "test_functions.h"

namespace evogait::evolve {
namespace {

// Three dimensions with 3, 4 and 5 levels (60 grid points); the middle one periodic.
SearchSpace SmallSpace() {
  SearchSpace s;
  s.dims.push_back({"a", 0.0, 2.0, 3, false, {}});
  s.dims.push_back({"phase", -1.0, 1.0, 4, true, {}});
  s.dims.push_back({"c", 10.0, 14.0, 5, false, {}});
  return s;
}

// The level indices of a grid point, checking that every gene is exactly a grid value.
std::vector<long long> Levels(const SearchSpace& s, const Point& p) {
  std::vector<long long> k;
  for (std::size_t d = 0; d < s.size(); ++d) {
    k.push_back(s.NearestLevel(d, p[d]));
    EXPECT_EQ(p[d], s.Level(d, k.back())) << s.dims[d].name;
  }
  return k;
}

// Runs the search to exhaustion and returns every asked point in order.
std::vector<Point> RunToEnd(Optimizer& opt, std::vector<std::size_t>* sizes = nullptr) {
  std::vector<Point> all;
  int guard = 0;
  while (!opt.Exhausted() && ++guard < 100000) {
    const auto points = opt.Ask();
    if (sizes) sizes->push_back(points.size());
    all.insert(all.end(), points.begin(), points.end());
    opt.Tell(points, std::vector<double>(points.size(), 0.0));
  }
  return all;
}

// Every one of the 60 grid points is asked exactly once, in generations of population_size
// with a short last one, and then the search is exhausted.
TEST(GridSearchTest, VisitsEveryPointOnce) {
  const SearchSpace space = SmallSpace();
  OptimizerOptions o;
  o.seed = 1;
  o.population_size = 7;
  auto opt = MakeGridSearch(space, o);
  EXPECT_FALSE(opt->Exhausted());
  std::vector<std::size_t> sizes;
  const auto all = RunToEnd(*opt, &sizes);
  EXPECT_TRUE(opt->Exhausted());
  ASSERT_EQ(all.size(), 60u);
  std::set<std::vector<long long>> seen;
  for (const Point& p : all) seen.insert(Levels(space, p));
  EXPECT_EQ(seen.size(), 60u);
  ASSERT_EQ(sizes.size(), 9u);  // 8 x 7 + 4
  for (std::size_t g = 0; g + 1 < sizes.size(); ++g) EXPECT_EQ(sizes[g], 7u);
  EXPECT_EQ(sizes.back(), 4u);
  EXPECT_EQ(opt->generation(), 9);
}

// The bijection holds for grid sizes that are not near a power of two, a prime size and the
// trivial sizes 1 and 2.
TEST(GridSearchTest, BijectiveForAssortedSizes) {
  for (std::vector<int> levels : std::vector<std::vector<int>>{
           {7, 11, 13}, {1009, 2}, {2}, {2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 3}}) {
    SearchSpace space;
    for (int d = 0; d < static_cast<int>(levels.size()); ++d) {
      space.dims.push_back({testing::Numbered("d", d), 0.0, 1.0, levels[d], false, {}});
    }
    OptimizerOptions o;
    o.seed = 2;
    o.population_size = 50;
    auto opt = MakeGridSearch(space, o);
    const auto all = RunToEnd(*opt);
    const std::uint64_t n = space.GridPointCount();
    EXPECT_EQ(all.size(), n);
    EXPECT_EQ(std::set<Point>(all.begin(), all.end()).size(), n);
  }
}

// A space whose genes are all fixed has exactly one point.
TEST(GridSearchTest, AllFixedIsOnePoint) {
  SearchSpace space = SmallSpace();
  for (auto& d : space.dims) d.fixed = d.min;
  OptimizerOptions o;
  auto opt = MakeGridSearch(space, o);
  const auto all = RunToEnd(*opt);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0], (Point{0.0, -1.0, 10.0}));
}

// The order depends on the seed, and is not the plain index order.
TEST(GridSearchTest, OrderDependsOnSeed) {
  OptimizerOptions o;
  o.population_size = 60;
  o.seed = 1;
  const auto a = MakeGridSearch(SmallSpace(), o)->Ask();
  o.seed = 2;
  const auto b = MakeGridSearch(SmallSpace(), o)->Ask();
  EXPECT_NE(a, b);
  EXPECT_EQ(std::set<Point>(a.begin(), a.end()), std::set<Point>(b.begin(), b.end()));
  int in_place = 0;  // points at their mixed-radix position
  const SearchSpace space = SmallSpace();
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto k = Levels(space, a[i]);
    const auto index = static_cast<std::size_t>(k[0] + 3 * (k[1] + 4 * k[2]));
    in_place += index == i ? 1 : 0;
  }
  EXPECT_LT(in_place, 10);
}

// Fixed genes keep their value and are not part of the grid.
TEST(GridSearchTest, FixedDimsExcluded) {
  SearchSpace space = SmallSpace();
  space.dims[1].fixed = 0.3;
  OptimizerOptions o;
  o.seed = 3;
  o.population_size = 4;
  auto opt = MakeGridSearch(space, o);
  const auto all = RunToEnd(*opt);
  EXPECT_EQ(all.size(), 15u);
  for (const Point& p : all) EXPECT_EQ(p[1], 0.3);
  EXPECT_EQ(std::set<Point>(all.begin(), all.end()).size(), 15u);
}

// initial_points are asked first, snapped to the grid, and not asked again.
TEST(GridSearchTest, InitialPointsFirstAndOnce) {
  const SearchSpace space = SmallSpace();
  OptimizerOptions o;
  o.seed = 4;
  o.population_size = 5;
  o.initial_points = {{0.9, 0.1, 12.2}, {2.0, -1.0, 14.0}, {1.1, 0.05, 11.8}};  // 1st, 3rd same
  auto opt = MakeGridSearch(space, o);
  const auto all = RunToEnd(*opt);
  EXPECT_EQ(all.size(), 60u);
  EXPECT_EQ(all[0], (Point{1.0, 0.0, 12.0}));
  EXPECT_EQ(all[1], (Point{2.0, -1.0, 14.0}));
  EXPECT_EQ(std::set<Point>(all.begin(), all.end()).size(), 60u);
}

// Asking past the end is a precondition failure.
TEST(GridSearchTest, AskAfterExhaustedThrows) {
  OptimizerOptions o;
  o.population_size = 100;
  auto opt = MakeGridSearch(SmallSpace(), o);
  RunToEnd(*opt);
  try {
    opt->Ask();
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kFailedPrecondition);
  }
}

// A grid of about 2^57 points (the paper's nine genes plus the frequency) is indexed without
// overflow: the first generations are distinct grid points.
TEST(GridSearchTest, HugeGridWorks) {
  SearchSpace space;
  const std::vector<int> levels = {25, 62, 125, 65, 12, 130, 60, 6, 120, 100};
  for (int d = 0; d < static_cast<int>(levels.size()); ++d) {
    const bool phase = d == 4 || d == 7;
    space.dims.push_back({testing::Numbered("g", d), 0.0, 1.0, levels[d], phase, {}});
  }
  EXPECT_GT(space.GridPointCount(), std::uint64_t{1} << 56);
  OptimizerOptions o;
  o.seed = 5;
  o.population_size = 500;
  auto opt = MakeGridSearch(space, o);
  std::set<std::vector<long long>> seen;
  for (int g = 0; g < 4; ++g) {
    const auto points = opt->Ask();
    ASSERT_EQ(points.size(), 500u);
    for (const Point& p : points) seen.insert(Levels(space, p));
    opt->Tell(points, std::vector<double>(points.size(), 0.0));
  }
  EXPECT_EQ(seen.size(), 2000u);
  EXPECT_FALSE(opt->Exhausted());
}

// A grid of more than 2^63 points is rejected.
TEST(GridSearchTest, OverflowThrows) {
  SearchSpace space;
  for (int d = 0; d < 16; ++d) {
    space.dims.push_back({testing::Numbered("d", d), 0.0, 1.0, 16, false, {}});
  }
  OptimizerOptions o;
  EXPECT_THROW(MakeGridSearch(space, o), Error);
}

}  // namespace
}  // namespace evogait::evolve
