// Fuzzes the bodies of the gateway's POST routes as their handlers read them
// (services/gateway/api.cpp): the first line of the input names the route, "experiments" or
// "evaluations", and optionally a Content-Type; the rest is the body.
//   POST /api/v1/experiments: gateway::JsonBody -> experiment::ExperimentConfigFromJson, then
//     what is stored and answered: its JSON form, the planned evaluations, the notes.
//   POST /api/v1/evaluations: gateway::JsonBody -> {"genome", "trial", "engine", "record"} ->
//     gait::GenomeFromJson, sim::TrialOptionsFromJson, the engine and the duration limit.
// A refusal is an Error; its message must serialise as the JSON error body.
#include <cstddef>
#include <cstdint>
#include <string>

#include <httplib.h>

#include "evogait/common/error.h"
#include "evogait/common/json_fields.h"
#include "evogait/experiment/experiment_config.h"
#include "evogait/gait/genome.h"
#include "evogait/sim/options.h"
#include "fuzz_util.h"
#include "http.h"
#include "query.h"

namespace {

using namespace evogait;

void SubmitExperiment(const httplib::Request& req) {
  const nlohmann::json body = gateway::JsonBody(req);
  const experiment::ExperimentConfig config = experiment::ExperimentConfigFromJson(body);
  (void)experiment::ToJson(config).dump();
  (void)experiment::PlannedEvaluations(config);
  (void)gateway::Dump({{"notes", experiment::SubmissionNotes(body, config)}});
}

void Evaluate(const httplib::Request& req) {
  (void)gateway::ParseEvaluateRequest(gateway::JsonBody(req));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(fuzz::Text(data, size));
  const auto eol = input.find('\n');
  const std::string head = input.substr(0, eol);
  httplib::Request req;
  req.method = "POST";
  req.body = eol == std::string::npos ? "" : input.substr(eol + 1);
  const auto space = head.find(' ');
  const std::string route = head.substr(0, space);
  if (space != std::string::npos) req.set_header("Content-Type", head.substr(space + 1));
  try {
    if (route == "experiments")
      SubmitExperiment(req);
    else if (route == "evaluations")
      Evaluate(req);
  } catch (const Error& e) {
    (void)gateway::Dump({{"error", e.what()}});
  }
  return 0;
}
