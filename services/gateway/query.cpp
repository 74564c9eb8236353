#include "query.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "evogait/common/error.h"
#include "evogait/common/json_fields.h"
#include "evogait/experiment/experiment_config.h"
#include "http.h"

namespace evogait::gateway {

using nlohmann::json;

QueryParams::QueryParams(const httplib::Request& req, const std::vector<std::string>& allowed) {
  for (const auto& [key, value] : req.params) {
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      throw Error(ErrorCode::kInvalidArgument, key + ": unknown query parameter");
    if (!values_.emplace(key, value).second) throw Error(ErrorCode::kInvalidArgument, key + ": given more than once");
  }
}

std::optional<std::string> QueryParams::Get(const std::string& key) const {
  auto it = values_.find(key);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

int QueryParams::Int(const std::string& key, int fallback, int lo, int hi) const {
  auto s = Get(key);
  if (!s) return fallback;
  auto v = ParseInt(*s);
  if (!v || *v < lo || *v > hi)
    throw Error(ErrorCode::kInvalidArgument, key + ": must be an integer in [" + std::to_string(lo) + ", " +
                             std::to_string(hi) + "]");
  return static_cast<int>(*v);
}

std::optional<double> QueryParams::Number(const std::string& key) const {
  auto s = Get(key);
  if (!s) return std::nullopt;
  auto v = ParseDouble(*s);
  if (!v) throw Error(ErrorCode::kInvalidArgument, key + ": must be a finite number");
  return v;
}

std::optional<bool> QueryParams::Bool(const std::string& key) const {
  auto s = Get(key);
  if (!s) return std::nullopt;
  if (*s == "true" || *s == "1") return true;
  if (*s == "false" || *s == "0") return false;
  throw Error(ErrorCode::kInvalidArgument, key + ": must be true or false");
}

std::string QueryParams::OneOf(const std::string& key, const std::vector<std::string_view>& choices,
                               const std::string& fallback) const {
  auto s = Get(key);
  if (!s) return fallback;
  for (std::string_view c : choices)
    if (*s == c) return *s;
  std::string list;
  for (std::string_view c : choices) list += (list.empty() ? "" : ", ") + std::string(c);
  throw Error(ErrorCode::kInvalidArgument, key + ": must be one of " + list);
}

std::optional<long long> ParseInt(const std::string& s) {
  long long v = 0;
  const char* end = s.data() + s.size();
  auto [p, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc() || p != end || s.empty()) return std::nullopt;
  return v;
}

std::optional<double> ParseDouble(const std::string& s) {
  double v = 0;
  const char* end = s.data() + s.size();
  auto [p, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc() || p != end || s.empty() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::int64_t ParseId(const std::string& text) {
  const bool digits =
      !text.empty() && text.size() <= 18 &&
      std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (!digits) throw Error(ErrorCode::kInvalidArgument, "id: \"" + text + "\" is not a positive integer");
  return *ParseInt(text);
}

// A POST body is JSON: its Content-Type is application/json or absent. (Checked before the
// query parameters: httplib parses a form-encoded body into them.)
void RequireJsonContentType(const httplib::Request& req) {
  if (req.body.empty() || !req.has_header("Content-Type")) return;
  const std::string type = MediaType(req.get_header_value("Content-Type"));
  if (type != "application/json")
    throw Error(ErrorCode::kUnsupportedMediaType, "Content-Type: \"" + type + "\" is not supported; send application/json");
}

// The JSON document in the body of a POST.
json JsonBody(const httplib::Request& req) {
  RequireJsonContentType(req);
  if (Trim(req.body).empty()) throw Error(ErrorCode::kInvalidArgument, "request body: expected a JSON document");
  return ParseJson(req.body, "request body");
}

EvaluateRequest ParseEvaluateRequest(const nlohmann::json& body) {
  RequireObjectWithKeys(body, "", {"genome", "trial", "record", "engine"});
  if (!body.contains("genome")) ThrowInvalid("genome: missing field");
  EvaluateRequest r;
  r.genome = gait::GenomeFromJson(body["genome"], "genome");
  if (body.contains("trial")) r.trial = sim::TrialOptionsFromJson(body["trial"], "trial");
  if (body.contains("engine")) {
    std::string engine;
    ReadOptionalString(body, "engine", "", engine);
    r.trial.engine = sim::EngineKindFromString(engine, "engine");
  }
  if (r.trial.duration_s > experiment::kMaxTrialDurationS)
    ThrowInvalid("trial.duration_s: at most " + FormatNumber(experiment::kMaxTrialDurationS) + " s per trial");
  ReadOptionalBool(body, "record", "", r.record);
  sim::Validate(r.trial);  // what the farm checks before it sends the trial (after "engine")
  return r;
}

}  // namespace evogait::gateway
