// The order in which a generation's trials are handed to the evaluator.
//
// A generation ends when its last trial does. Handed out in index order, a long trial that starts
// last keeps one worker busy while the others idle. Longest first (Graham's LPT rule) leaves only
// short trials for the end, if trial costs were known in advance.
//
// They are not, so they are predicted. A trial's cost is its physics steps, and they depend mostly
// on whether and when the robot falls. The prediction is the mean cost of the three nearest
// genomes this experiment has already simulated, each gene's difference measured in the spread
// (standard deviation) of what was explored: a GA from the stance varies some genes far less
// than their ranges, and those small differences decide between walking and falling. Nearby
// genomes fall alike. docs/benchmarks.md ("Scaling of a GA experiment") replays stored runs in
// this order, in index order and longest first by the trials' actual times.
//
// Only the order changes. The results are stored by (generation, individual), and the optimiser
// is told them in index order, so the run is the same whatever the order. A generation with no
// history to predict from keeps index order.
#pragma once

#include <cstddef>
#include <vector>

#include "evogait/evolve/search_space.h"

namespace evogait::experiment {

struct TrialCost {
  std::vector<double> unit;  // the genome in the search space's unit coordinates, one per dimension
  double physics_steps = 0;  // what its trial cost
};

// The costs of the trials this experiment has run, the most recent `capacity` of them (older
// generations predict less about the current one, and the search stays cheap).
class CostHistory {
 public:
  explicit CostHistory(std::size_t capacity = 2000) : capacity_(capacity) {}
  void Add(TrialCost c);
  const std::vector<TrialCost>& samples() const { return samples_; }

 private:
  std::size_t capacity_;
  std::size_t next_ = 0;  // where the next sample goes once the history is full
  std::vector<TrialCost> samples_;
};

// The predicted cost of the genome at `unit`: the mean over its `neighbours` nearest samples,
// each gene's difference over the samples' standard deviation in it (periodic genes the short
// way round, about their circular mean; genes the samples do not vary in are left out). Ties in
// distance are broken by sample order. 0 for an empty history. Every genome, `unit` and the
// samples', has one coordinate per dimension of `space`; another length is a bug, thrown as
// Error(kInternal).
double PredictedCost(const evolve::SearchSpace& space, const std::vector<double>& unit,
                     const CostHistory& history, int neighbours = 3);

// Indices into `pending` (unit coordinates), highest predicted cost first; equal predictions
// keep index order. Index order for an empty history.
std::vector<std::size_t> LongestPredictedFirst(const evolve::SearchSpace& space,
                                               const std::vector<std::vector<double>>& pending,
                                               const CostHistory& history, int neighbours = 3);

}  // namespace evogait::experiment
