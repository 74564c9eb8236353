#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <set>
#include <vector>

#include "evogait/common/error.h"
#include "evogait/evolve/optimizer.h"
#include "generational.h"

namespace evogait::evolve {
namespace {

// The splitmix64 finaliser: a fast 64-bit mixing function, the Feistel round function.
std::uint64_t Mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// A keyed bijection of [0, n): a balanced Feistel network on 2h bits (2^2h >= n, so at most
// about 4n values) is a bijection of [0, 2^2h) for any round function; cycle walking (apply it
// again while the value is >= n) restricts it to a bijection of [0, n), because the walk from a
// value below n follows that value's cycle and stops at the next value below n.
class FeistelPermutation {
 public:
  FeistelPermutation(std::uint64_t n, Rng& rng) : n_(n) {
    int bits = 0;  // bit width of n - 1
    while (bits < 64 && ((n - 1) >> bits) != 0) ++bits;
    half_ = std::max(1, (bits + 1) / 2);
    mask_ = (std::uint64_t{1} << half_) - 1;
    for (auto& k : keys_) k = rng();
  }

  // The image of i, for i in [0, n).
  std::uint64_t operator()(std::uint64_t i) const {
    std::uint64_t x = i;
    do {
      x = Encrypt(x);
    } while (x >= n_);
    return x;
  }

 private:
  // One pass through the network.
  std::uint64_t Encrypt(std::uint64_t x) const {
    std::uint64_t left = x >> half_;
    std::uint64_t right = x & mask_;
    for (std::uint64_t key : keys_) {
      const std::uint64_t next = left ^ (Mix(right ^ key) & mask_);
      left = right;
      right = next;
    }
    return (left << half_) | right;
  }

  std::uint64_t n_;
  int half_ = 1;
  std::uint64_t mask_ = 1;
  std::array<std::uint64_t, 6> keys_{};
};

class GridSearch final : public internal::Generational {
 public:
  GridSearch(const SearchSpace& space, const OptimizerOptions& options)
      : Generational(space, options),
        free_(space.FreeDims()),
        count_(space.GridPointCount()),
        order_(count_, rng()) {
    for (const Point& p : options.initial_points) {
      const std::uint64_t index = Encode(space.Repair(p, true));
      if (skip_.insert(index).second) first_.push_back(index);
    }
  }

  std::string_view name() const override { return "grid"; }
  bool Exhausted() const override { return asked_ >= count_; }

 protected:
  // The next population_size grid points of the order (initial_points first).
  std::vector<Point> Generate() override {
    if (Exhausted()) {
      throw Error(ErrorCode::kFailedPrecondition, "grid search: every grid point has been asked");
    }
    const auto size = static_cast<std::size_t>(options().population_size);
    std::vector<Point> pop;
    if (generation() == 0) {
      for (std::uint64_t index : first_) pop.push_back(Decode(index));
    }
    while (pop.size() < size && next_ < count_) {
      const std::uint64_t index = order_(next_++);
      if (skip_.count(index) == 0) pop.push_back(Decode(index));
    }
    asked_ += pop.size();
    return pop;
  }

  // The order does not depend on fitness.
  void Update(const std::vector<Point>&, const std::vector<double>&) override {}

 private:
  // Mixed-radix index of a grid point (first free dimension least significant).
  std::uint64_t Encode(const Point& x) const {
    std::uint64_t index = 0;
    std::uint64_t stride = 1;
    for (std::size_t d : free_) {
      index += static_cast<std::uint64_t>(space().NearestLevel(d, x[d])) * stride;
      stride *= static_cast<std::uint64_t>(space().dims[d].levels);
    }
    return index;
  }

  // The grid point with mixed-radix index `index`; fixed genes at their value.
  Point Decode(std::uint64_t index) const {
    Point x(space().size());
    for (std::size_t d = 0; d < space().size(); ++d) {
      if (space().dims[d].fixed) x[d] = *space().dims[d].fixed;
    }
    for (std::size_t d : free_) {
      const auto levels = static_cast<std::uint64_t>(space().dims[d].levels);
      x[d] = space().Level(d, static_cast<long long>(index % levels));
      index /= levels;
    }
    return x;
  }

  std::vector<std::size_t> free_;
  std::uint64_t count_;
  FeistelPermutation order_;
  std::vector<std::uint64_t> first_;  // grid indices of initial_points, asked first
  std::set<std::uint64_t> skip_;      // the same indices, skipped in the permuted order
  std::uint64_t next_ = 0;            // position in the permuted order
  std::uint64_t asked_ = 0;           // grid points handed out so far
};

}  // namespace

std::unique_ptr<Optimizer> MakeGridSearch(const SearchSpace& space,
                                          const OptimizerOptions& options) {
  return std::make_unique<GridSearch>(space, options);
}

}  // namespace evogait::evolve
