// Conversions between evogait's core types and the IDL messages.
#pragma once

#include <evogait.h>

#include "evogait/gait/genome.h"
#include "evogait/sim/trial.h"

namespace evogait::dds {

msg::GaitGenes ToMsg(const gait::Genome& g);
gait::Genome FromMsg(const msg::GaitGenes& m);

// Fills the indicator fields of a result message (request id, worker, ok, error untouched).
void FillResult(const sim::TrialResult& r, msg::EvaluationResult& m);
sim::TrialResult ResultFromMsg(const msg::EvaluationResult& m);

}  // namespace evogait::dds
