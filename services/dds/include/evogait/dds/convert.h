// Conversions between evogait's core types and the IDL messages.
#pragma once

#include <evogait.h>

#include "evogait/gait/genome.h"
#include "evogait/common/error.h"
#include "evogait/sim/trial_result.h"

namespace evogait::dds {

msg::GaitGenes ToMsg(const gait::Genome& g);
gait::Genome FromMsg(const msg::GaitGenes& m);

// Fills the indicators of a result message, one name/value pair per row of sim::kIndicators
// (request id, worker, ok and error untouched).
void FillResult(const sim::TrialResult& r, msg::EvaluationResult& m);
// The inverse: indicators it does not know are ignored (a newer worker); a missing one throws
// Error(kUnsupportedVersion).
sim::TrialResult ResultFromMsg(const msg::EvaluationResult& m);

// Error codes on the wire and back (msg::ERROR_NONE reads as kInternal).
msg::ErrorCode ToMsg(ErrorCode code);
ErrorCode FromMsg(msg::ErrorCode code);
// The error a refused result (ok == false) stands for, naming the worker.
Error ErrorFromResult(const msg::EvaluationResult& m);

}  // namespace evogait::dds
