#include "evogait/experiment/dispatch_order.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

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

double SquaredDistance(const evolve::SearchSpace& space, const std::vector<double>& a,
                       const std::vector<double>& b) {
  double sum = 0.0;
  const std::size_t n = std::min({a.size(), b.size(), space.size()});
  for (std::size_t d = 0; d < n; ++d) {
    double diff = std::abs(a[d] - b[d]);
    if (space.dims[d].periodic) {
      diff = std::fmod(diff, 1.0);
      diff = std::min(diff, 1.0 - diff);
    }
    sum += diff * diff;
  }
  return sum;
}

}  // namespace

double PredictedCost(const evolve::SearchSpace& space, const std::vector<double>& unit,
                     const CostHistory& history, int neighbours) {
  const auto& samples = history.samples();
  if (samples.empty() || neighbours <= 0) return 0.0;
  std::vector<std::pair<double, std::size_t>> by_distance;
  by_distance.reserve(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i)
    by_distance.emplace_back(SquaredDistance(space, unit, samples[i].unit), i);
  const std::size_t k = std::min(samples.size(), static_cast<std::size_t>(neighbours));
  std::partial_sort(by_distance.begin(), by_distance.begin() + static_cast<std::ptrdiff_t>(k),
                    by_distance.end());
  double sum = 0.0;
  for (std::size_t i = 0; i < k; ++i) sum += samples[by_distance[i].second].physics_steps;
  return sum / static_cast<double>(k);
}

std::vector<std::size_t> LongestPredictedFirst(const evolve::SearchSpace& space,
                                               const std::vector<std::vector<double>>& pending,
                                               const CostHistory& history, int neighbours) {
  std::vector<std::size_t> order(pending.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (history.samples().empty()) return order;
  std::vector<double> cost(pending.size());
  for (std::size_t i = 0; i < pending.size(); ++i)
    cost[i] = PredictedCost(space, pending[i], history, neighbours);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
  return order;
}

}  // namespace evogait::experiment
