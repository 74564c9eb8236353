#include "evogait/experiment/evaluator.h"

#include <optional>

#include "evogait/common/error.h"

namespace evogait::experiment {

EvaluationOutcome EvaluateOne(Evaluator& evaluator, const sim::Job& job) {
  EvaluationJob j;
  static_cast<sim::Job&>(j) = job;
  std::optional<EvaluationOutcome> out;
  evaluator.Evaluate({j}, [&](std::size_t, const EvaluationOutcome& o) { out = o; });
  if (!out) throw Error(ErrorCode::kInternal, "evaluation: the evaluator returned without the outcome");
  return *out;
}

}  // namespace evogait::experiment
