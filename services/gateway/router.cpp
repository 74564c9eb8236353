#include "router.h"

#include <set>

#include "evogait/common/error.h"

namespace evogait::gateway {
namespace {

// "/experiments/{id}/cancel" -> "/experiments/([^/]+)/cancel", dots escaped.
std::string PatternOf(const std::string& path) {
  std::string out;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path.compare(i, 4, "{id}") == 0) {
      out.append("([^/]+)");
      i += 3;
    } else if (path[i] == '.') {
      out.append("\\.");
    } else {
      out.push_back(path[i]);
    }
  }
  return out;
}

}  // namespace

void Router::Add(Route route) {
  if (route.method != "GET" && route.access != Access::kToken)
    throw Error(ErrorCode::kInternal, "route " + route.method + " " + route.path + ": a mutating route must need the token");
  patterns_.emplace_back(prefix_ + PatternOf(route.path));
  routes_.push_back(std::move(route));
}

Router::Match Router::Find(const std::string& method, const std::string& path, std::string& allow) const {
  const std::string m = method == "HEAD" ? "GET" : method;
  std::set<std::string> allowed;
  for (std::size_t i = 0; i < routes_.size(); ++i) {
    std::smatch sm;
    if (!std::regex_match(path, sm, patterns_[i])) continue;
    allowed.insert(routes_[i].method);
    if (routes_[i].method != m) continue;
    Match match;
    match.route = &routes_[i];
    for (std::size_t k = 1; k < sm.size(); ++k) match.segments.push_back(sm[k].str());
    return match;
  }
  if (allowed.empty()) throw Error(ErrorCode::kNotFound, "no route " + method + " " + path);
  allow.clear();
  for (const auto& a : allowed) allow += (allow.empty() ? "" : ", ") + a;
  throw Error(ErrorCode::kMethodNotAllowed, "method " + method + " not allowed on " + path + " (allowed: " + allow + ")");
}

std::string Router::Label(const std::string& path) const {
  for (std::size_t i = 0; i < routes_.size(); ++i)
    if (std::regex_match(path, patterns_[i])) return prefix_ + routes_[i].path;
  return "unmatched";
}

Call Router::MakeCall(const httplib::Request& req, const Match& m) const {
  QueryParams query(req, m.route->params);  // checked first, as a handler reads it
  std::vector<std::int64_t> ids;
  for (const auto& s : m.segments) ids.push_back(ParseId(s));
  return Call{req, std::move(ids), std::move(query)};
}

}  // namespace evogait::gateway
