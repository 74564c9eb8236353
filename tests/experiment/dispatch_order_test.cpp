#include "evogait/experiment/dispatch_order.h"

#include <gtest/gtest.h>

#include "evogait/common/error.h"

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
// Forty genomes, more than an insertion sort handles, alternately near a short and a long trial:
// the odd indices in order, then the even ones in order.
TEST(DispatchOrder, EqualPredictionsKeepIndexOrder) {
  const auto space = Space(false);
  CostHistory h;
  h.Add({{0.1, 0.1}, 100});
  h.Add({{0.9, 0.9}, 5500});
  std::vector<std::vector<double>> pending;
  std::vector<std::size_t> expected_odd, expected_even;
  for (std::size_t i = 0; i < 40; ++i) {
    const double jitter = 0.001 * static_cast<double>(i);
    pending.push_back(i % 2 ? std::vector<double>{0.9 - jitter, 0.9}
                            : std::vector<double>{0.1 + jitter, 0.1});
    (i % 2 ? expected_odd : expected_even).push_back(i);
  }
  std::vector<std::size_t> expected = expected_odd;
  expected.insert(expected.end(), expected_even.begin(), expected_even.end());
  EXPECT_EQ(LongestPredictedFirst(space, pending, h, 1), expected);
}

// A phase of 0.98 is next to 0.02, not to 0.5: periodic genes are measured the short way round.
TEST(DispatchOrder, PeriodicGenesWrapAround) {
  CostHistory h;
  h.Add({{0.02, 0.5}, 5000});
  h.Add({{0.5, 0.5}, 300});
  EXPECT_EQ(PredictedCost(Space(true), {0.98, 0.5}, h, 1), 5000);
  EXPECT_EQ(PredictedCost(Space(false), {0.98, 0.5}, h, 1), 300);
}

// Phases clustered across the wrap (0.01 and 0.99) have a small spread, not half the range: a
// phase 0.002 from one sample and 0.018 from the other decides, against a 0.13 and 0.07
// difference in a gene that spreads over 0.1. (Measured about a linear mean, the phases' spread
// would be 0.49 and the second gene would decide for the other sample.)
TEST(DispatchOrder, PeriodicSpreadIsAboutTheCircularMean) {
  CostHistory h;
  h.Add({{0.01, 0.40}, 100});
  h.Add({{0.99, 0.60}, 5000});
  EXPECT_EQ(PredictedCost(Space(true), {0.992, 0.47}, h, 1), 5000);
  EXPECT_EQ(PredictedCost(Space(false), {0.992, 0.47}, h, 1), 5000);  // plainly nearer, too
  EXPECT_EQ(PredictedCost(Space(true), {0.012, 0.53}, h, 1), 100);
}

// A gene held at one value whose mean does not sum back to it exactly (0.45 over three samples:
// a spread of 6e-17) is left out like an exactly constant one, not made to swamp the others.
TEST(DispatchOrder, AGeneHeldAtOneValueIsLeftOut) {
  const auto space = Space(false);
  CostHistory h;
  h.Add({{0.2, 0.45}, 100});
  h.Add({{0.6, 0.45}, 5000});
  h.Add({{0.4, 0.45}, 2000});
  EXPECT_EQ(PredictedCost(space, {0.58, 0.1}, h, 1), 5000);
  EXPECT_EQ(PredictedCost(space, {0.22, 0.9}, h, 1), 100);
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

// A genome of another length than the space's dimensions, pending or in the history, is a bug:
// an internal error, never a read past the end.
TEST(DispatchOrder, AGenomeOfAnotherLengthIsAnInternalError) {
  const auto space = Space(false);
  CostHistory h;
  h.Add({{0.2, 0.4}, 100});
  auto code_of = [](const auto& f) {
    try {
      f();
    } catch (const Error& e) {
      return e.code();
    }
    return ErrorCode::kInvalidArgument;  // not thrown at all: fails the comparisons below
  };
  EXPECT_EQ(code_of([&] { PredictedCost(space, {0.5}, h); }), ErrorCode::kInternal);
  EXPECT_EQ(code_of([&] {
              LongestPredictedFirst(space, {{0.5, 0.5}, {0.5, 0.5, 0.5}}, h);
            }),
            ErrorCode::kInternal);
  EXPECT_EQ(code_of([&] { LongestPredictedFirst(space, {{0.5}}, CostHistory{}); }),
            ErrorCode::kInternal);
  CostHistory ragged = h;
  ragged.Add({{0.1, 0.2, 0.3}, 50});
  EXPECT_EQ(code_of([&] { PredictedCost(space, {0.5, 0.5}, ragged); }), ErrorCode::kInternal);
}

}  // namespace evogait::experiment
