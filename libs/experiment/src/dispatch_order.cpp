#include "evogait/experiment/dispatch_order.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <string>
#include <utility>

#include "evogait/common/error.h"

namespace evogait::experiment {

void CostHistory::Add(TrialCost c) {
  if (capacity_ == 0) return;
  if (samples_.size() < capacity_) {
    samples_.push_back(std::move(c));
    return;
  }
  samples_[next_] = std::move(c);
  next_ = (next_ + 1) % capacity_;
}

namespace {

// The difference of two unit coordinates of dimension d, periodic ones the short way round.
double Difference(const evolve::SearchSpace& space, std::size_t d, double a, double b) {
  double diff = std::abs(a - b);
  if (space.dims[d].periodic) {
    diff = std::fmod(diff, 1.0);
    diff = std::min(diff, 1.0 - diff);
  }
  return diff;
}

// Every genome, pending or in the history, has one unit coordinate per dimension of the space:
// the runner makes them all from it, so another length is a bug. It fails the experiment with
// an internal error rather than read past a vector's end.
void RequireDims(const evolve::SearchSpace& space, const std::vector<double>& unit) {
  if (unit.size() != space.size())
    throw Error(ErrorCode::kInternal, "dispatch order: a genome with " +
                                          std::to_string(unit.size()) +
                                          " coordinates in a search space of " +
                                          std::to_string(space.size()) + " dimensions");
}

// Spreads below this count as none: a gene held at one value can still sum to a spread of 1e-17.
constexpr double kNoSpread = 1e-9;

// The standard deviation of the history in each dimension, 0 where it does not vary. A periodic
// gene's is taken about its circular mean, with differences the short way round, so a cluster
// across the wrap (phases near both ends of the range) has the small spread it really has.
std::vector<double> Spread(const evolve::SearchSpace& space, const CostHistory& history) {
  const auto& samples = history.samples();
  std::vector<double> spread(space.size(), 0.0);
  if (samples.empty()) return spread;
  for (const auto& s : samples) RequireDims(space, s.unit);
  const double n = static_cast<double>(samples.size());
  for (std::size_t d = 0; d < space.size(); ++d) {
    double mean = 0.0, sin_sum = 0.0, cos_sum = 0.0;
    for (const auto& s : samples) {
      mean += s.unit[d] / n;
      sin_sum += std::sin(2.0 * M_PI * s.unit[d]);
      cos_sum += std::cos(2.0 * M_PI * s.unit[d]);
    }
    if (space.dims[d].periodic) mean = std::atan2(sin_sum, cos_sum) / (2.0 * M_PI);
    double sum = 0.0;
    for (const auto& s : samples) {
      const double diff = Difference(space, d, s.unit[d], mean);
      sum += diff * diff;
    }
    spread[d] = std::sqrt(sum / n);
    if (spread[d] < kNoSpread) spread[d] = 0.0;
  }
  return spread;
}

double Predict(const evolve::SearchSpace& space, const std::vector<double>& unit,
               const CostHistory& history, const std::vector<double>& spread, int neighbours) {
  const auto& samples = history.samples();
  RequireDims(space, unit);
  if (samples.empty() || neighbours <= 0) return 0.0;
  std::vector<std::pair<double, std::size_t>> by_distance;
  by_distance.reserve(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    double sum = 0.0;
    for (std::size_t d = 0; d < space.size(); ++d) {
      if (spread[d] <= 0.0) continue;  // a gene the history never varied tells nothing
      const double z = Difference(space, d, unit[d], samples[i].unit[d]) / spread[d];
      sum += z * z;
    }
    by_distance.emplace_back(sum, i);
  }
  const std::size_t k = std::min(samples.size(), static_cast<std::size_t>(neighbours));
  std::partial_sort(by_distance.begin(), by_distance.begin() + static_cast<std::ptrdiff_t>(k),
                    by_distance.end());
  double sum = 0.0;
  for (std::size_t i = 0; i < k; ++i) sum += samples[by_distance[i].second].physics_steps;
  return sum / static_cast<double>(k);
}

}  // namespace

double PredictedCost(const evolve::SearchSpace& space, const std::vector<double>& unit,
                     const CostHistory& history, int neighbours) {
  return Predict(space, unit, history, Spread(space, history), neighbours);
}

std::vector<std::size_t> LongestPredictedFirst(const evolve::SearchSpace& space,
                                               const std::vector<std::vector<double>>& pending,
                                               const CostHistory& history, int neighbours) {
  std::vector<std::size_t> order(pending.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  for (const auto& unit : pending) RequireDims(space, unit);
  if (history.samples().empty()) return order;
  const std::vector<double> spread = Spread(space, history);
  std::vector<double> cost(pending.size());
  for (std::size_t i = 0; i < pending.size(); ++i)
    cost[i] = Predict(space, pending[i], history, spread, neighbours);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
  return order;
}

}  // namespace evogait::experiment
