#include "evogait/experiment/evaluator.h"

#include <gtest/gtest.h>

#include "evogait/common/error.h"

namespace evogait::experiment {
namespace {

// An evaluator that answers every job with its genome's frequency as the fitness, or none.
class Echo : public Evaluator {
 public:
  bool answer = true;
  std::size_t batches = 0;
  void Evaluate(const std::vector<EvaluationJob>& jobs,
                const std::function<void(std::size_t, const EvaluationOutcome&)>& on_done) override {
    ++batches;
    if (!answer) return;
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      EvaluationOutcome o;
      o.result.fitness = jobs[i].genome.frequency_hz;
      o.worker = "echo";
      on_done(i, o);
    }
  }
};

TEST(EvaluateOne, IsOneBatchOfOneJob) {
  Echo e;
  sim::Job job;
  job.genome.frequency_hz = 0.75;
  const auto out = EvaluateOne(e, job);
  EXPECT_EQ(out.result.fitness, 0.75);
  EXPECT_EQ(out.worker, "echo");
  EXPECT_EQ(e.batches, 1u);
  EXPECT_TRUE(e.Workers().empty());  // the default: no workers known
}

TEST(EvaluateOne, AnEvaluatorThatNeverAnswersIsAnError) {
  Echo e;
  e.answer = false;
  EXPECT_THROW(EvaluateOne(e, sim::Job{}), Error);
}

}  // namespace
}  // namespace evogait::experiment
