// Parsing what a request brings: query parameters (only the allowed ones, each once, typed,
// with messages that name the parameter), path ids and JSON bodies.
#pragma once

#include <httplib.h>

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "evogait/gait/genome.h"
#include "evogait/sim/options.h"

namespace evogait::gateway {

std::optional<long long> ParseInt(const std::string& s);
std::optional<double> ParseDouble(const std::string& s);  // finite only

// The query string of one route: only the named parameters, each at most once.
class QueryParams {
 public:
  // Throws Error(kInvalidArgument) for a parameter not `allowed` or given twice.
  QueryParams(const httplib::Request& req, const std::vector<std::string>& allowed);
  std::optional<std::string> Get(const std::string& key) const;
  int Int(const std::string& key, int fallback, int lo, int hi) const;
  std::optional<double> Number(const std::string& key) const;
  std::optional<bool> Bool(const std::string& key) const;
  // One of `choices`, or `fallback` when absent.
  std::string OneOf(const std::string& key, const std::vector<std::string_view>& choices,
                    const std::string& fallback) const;

 private:
  std::map<std::string, std::string> values_;
};

// A path id: a positive integer of at most 18 digits.
std::int64_t ParseId(const std::string& text);
// A POST body is JSON: its Content-Type is application/json or absent.
void RequireJsonContentType(const httplib::Request& req);
// The JSON document in the body of a POST.
nlohmann::json JsonBody(const httplib::Request& req);

// The body of POST /evaluations: {"genome", "trial"?, "engine"?, "record"?}; "engine" sets the
// trial's engine. The trial is validated as the farm will check it, and held to an experiment
// trial's length. Throws Error(kInvalidArgument) naming the field.
struct EvaluateRequest {
  gait::Genome genome;
  sim::TrialOptions trial;
  bool record = false;
};
EvaluateRequest ParseEvaluateRequest(const nlohmann::json& body);

}  // namespace evogait::gateway
