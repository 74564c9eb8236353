#include "evogait/experiment/dispatch_order.h"

#include <gtest/gtest.h>

namespace evogait::experiment {
namespace {

evolve::SearchSpace Space(bool periodic_first) {
  evolve::SearchSpace s;
  s.dims.push_back({"phase", 0.0, 1.0, 10, periodic_first, std::nullopt});
  s.dims.push_back({"amplitude", 0.0, 1.0, 10, false, std::nullopt});
  return s;
}

std::vector<std::size_t> Order(std::initializer_list<std::size_t> l) {
  return l;
}

}  // namespace

// With nothing evaluated yet there is nothing to predict from: index order.
TEST(DispatchOrder, EmptyHistoryKeepsIndexOrder) {
  const auto space = Space(false);
  const CostHistory none;
  EXPECT_EQ(LongestPredictedFirst(space, {{0.9, 0.9}, {0.1, 0.1}, {0.5, 0.5}}, none),
            Order({0, 1, 2}));
  EXPECT_EQ(PredictedCost(space, {0.5, 0.5}, none), 0.0);
}

// Genomes near long trials go first, genomes near short ones last.
TEST(DispatchOrder, NearLongTrialsFirst) {
  const auto space = Space(false);
  CostHistory h;
  h.Add({{0.1, 0.1}, 100});   // fell at once
  h.Add({{0.9, 0.9}, 5500});  // walked the whole trial
  h.Add({{0.5, 0.5}, 2000});  // fell half way
  // One neighbour: each pending genome takes the cost of the sample nearest to it.
  EXPECT_EQ(PredictedCost(space, {0.12, 0.08}, h, 1), 100);
  EXPECT_EQ(PredictedCost(space, {0.8, 0.95}, h, 1), 5500);
  EXPECT_EQ(LongestPredictedFirst(space, {{0.12, 0.08}, {0.45, 0.5}, {0.8, 0.95}}, h, 1),
            Order({2, 1, 0}));
  // Three neighbours: the mean of all three samples, the same for every genome.
  EXPECT_DOUBLE_EQ(PredictedCost(space, {0.12, 0.08}, h, 3), (100.0 + 5500.0 + 2000.0) / 3.0);
  // Asking for more neighbours than there are samples takes them all.
  EXPECT_DOUBLE_EQ(PredictedCost(space, {0.12, 0.08}, h, 10), (100.0 + 5500.0 + 2000.0) / 3.0);
  // Two neighbours of (0.8, 0.95): the 5500 and the 2000 samples.
  EXPECT_DOUBLE_EQ(PredictedCost(space, {0.8, 0.95}, h, 2), (5500.0 + 2000.0) / 2.0);
}

// Distances are measured in the spread of what was explored. The history varies the second gene
// 40 times less than the first, so a genome 0.01 away in it is farther than one 0.25 away in the
// first (against 0.15 away from the other sample in the first).
TEST(DispatchOrder, DistancesAreInTheHistorysSpread) {
  const auto space = Space(false);
  CostHistory h;
  h.Add({{0.2, 0.50}, 100});
  h.Add({{0.6, 0.51}, 5000});
  EXPECT_EQ(PredictedCost(space, {0.45, 0.50}, h, 1), 100);
  EXPECT_EQ(PredictedCost(space, {0.45, 0.51}, h, 1), 5000);
  // A gene the history never varied is left out: only the first gene decides.
  CostHistory flat;
  flat.Add({{0.2, 0.5}, 100});
  flat.Add({{0.6, 0.5}, 5000});
  EXPECT_EQ(PredictedCost(space, {0.3, 0.9}, flat, 1), 100);
  EXPECT_EQ(PredictedCost(space, {0.5, 0.1}, flat, 1), 5000);
}

// Equal predictions keep index order (a stable order, so a run dispatches the same way twice).
TEST(DispatchOrder, EqualPredictionsKeepIndexOrder) {
  const auto space = Space(false);
  CostHistory h;
  h.Add({{0.1, 0.1}, 100});
  h.Add({{0.9, 0.9}, 5500});
  EXPECT_EQ(LongestPredictedFirst(space, {{0.1, 0.2}, {0.9, 0.8}, {0.2, 0.1}, {0.8, 0.9}}, h, 1),
            Order({1, 3, 0, 2}));
}

// A phase of 0.98 is next to 0.02, not to 0.5: periodic genes are measured the short way round.
TEST(DispatchOrder, PeriodicGenesWrapAround) {
  CostHistory h;
  h.Add({{0.02, 0.5}, 5000});
  h.Add({{0.5, 0.5}, 300});
  EXPECT_EQ(PredictedCost(Space(true), {0.98, 0.5}, h, 1), 5000);
  EXPECT_EQ(PredictedCost(Space(false), {0.98, 0.5}, h, 1), 300);
}

// A full history replaces its oldest samples first and keeps its size.
TEST(DispatchOrder, HistoryKeepsTheMostRecent) {
  const auto space = Space(false);
  CostHistory h(2);
  h.Add({{0.1, 0.1}, 100});
  h.Add({{0.9, 0.9}, 5500});
  h.Add({{0.12, 0.1}, 700});  // replaces the 100 sample
  EXPECT_EQ(h.samples().size(), 2u);
  EXPECT_EQ(PredictedCost(space, {0.1, 0.1}, h, 1), 700);
  h.Add({{0.88, 0.9}, 4000});  // replaces the 5500 sample
  EXPECT_EQ(PredictedCost(space, {0.9, 0.9}, h, 1), 4000);
  CostHistory none(0);
  none.Add({{0.5, 0.5}, 1});
  EXPECT_TRUE(none.samples().empty());
}

}  // namespace evogait::experiment
