#include <memory>
#include <vector>

#include "evogait/evolve/optimizer.h"
#include "generational.h"

namespace evogait::evolve {
namespace {

// Every generation uniform and independent of the fitness: the baseline the others must beat.
class RandomSearch final : public internal::Generational {
 public:
  using Generational::Generational;

  std::string_view name() const override { return "random"; }

 protected:
  // Uniform points (after the initial_points in generation 0).
  std::vector<Point> Generate() override {
    std::vector<Point> pop;
    if (generation() == 0) pop = internal::RepairedInitialPoints(space(), options());
    while (pop.size() < static_cast<std::size_t>(options().population_size)) {
      pop.push_back(internal::UniformPoint(space(), rng(), options().snap_to_levels));
    }
    return pop;
  }

  // Nothing to learn.
  void Update(const std::vector<Point>&, const std::vector<double>&) override {}
};

}  // namespace

std::unique_ptr<Optimizer> MakeRandomSearch(const SearchSpace& space,
                                            const OptimizerOptions& options) {
  return std::make_unique<RandomSearch>(space, options);
}

}  // namespace evogait::evolve
