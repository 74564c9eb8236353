// Fuzzes what the gateway reads from a request's target: the text before the first '?' as a
// path id (gateway::ParseId) and the rest as the query string, decoded by cpp-httplib as its
// server does and read through gateway::QueryParams with the parameter sets of the API's routes
// and every typed accessor. A refusal is an Error; its message, which may echo
// any byte of the request, must still serialise as the JSON error body.
#include <climits>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include <httplib.h>

#include "evogait/common/error.h"
#include "fuzz_util.h"
#include "http.h"
#include "query.h"

namespace {

using namespace evogait;

// The error body the gateway would send; Dump must never throw on what a message holds.
void Answer(const std::string& message) {
  (void)gateway::Dump({{"error", message}});
}

// Runs one accessor; a refusal becomes the error body.
template <class F>
void Try(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    Answer(e.what());
  }
}

// Every accessor on every parameter a route allows.
void ReadAll(const httplib::Request& req, std::initializer_list<std::string_view> allowed) {
  std::vector<std::string> keys(allowed.begin(), allowed.end());
  try {
    const gateway::QueryParams q(req, keys);
    for (const auto& k : keys) {
      Try([&] { (void)q.Get(k); });
      Try([&] { (void)q.Int(k, 50, 1, 500); });
      Try([&] { (void)q.Int(k, 0, 0, INT_MAX); });
      Try([&] { (void)q.Int(k, 0, INT_MIN, INT_MAX); });
      Try([&] { (void)q.Number(k); });
      Try([&] { (void)q.Bool(k); });
      Try([&] { (void)q.OneOf(k, {"asc", "desc"}, "asc"); });
      Try([&] { (void)q.OneOf(k, {}, ""); });
    }
  } catch (const Error& e) {
    Answer(e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string target(fuzz::Text(data, size));
  const auto mark = target.find('?');
  const std::string id = target.substr(0, mark);
  Try([&] { (void)gateway::ParseId(id); });
  Try([&] { (void)gateway::ParseInt(id); });
  Try([&] { (void)gateway::ParseDouble(id); });

  httplib::Request req;
  if (mark != std::string::npos)
    httplib::detail::parse_query_text(target.substr(mark + 1), req.params);
  // The parameter sets of the routes (services/gateway/api.cpp).
  ReadAll(req, {});
  ReadAll(req, {"status", "limit", "offset"});
  ReadAll(req, {"fields", "max_points"});
  ReadAll(req, {"generation"});
  ReadAll(req, {"sort", "order", "fell", "generation", "min_fitness", "limit", "offset", "format"});
  ReadAll(req, {"format", "duration_s", "rate_hz"});
  return 0;
}
