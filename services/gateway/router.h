// The gateway's routes, declared: each one's method, path template, the query parameters it
// takes, whether it needs the bearer token, and its handler. The router matches a request to
// its route, or refuses it: no route (kNotFound), another method (kMethodNotAllowed, with the
// methods it has), an unknown or repeated query parameter (kInvalidArgument). The OpenAPI
// document is checked against the same table (tests/gateway/router_test.cpp).
#pragma once

#include <httplib.h>

#include <cstdint>
#include <functional>
#include <regex>
#include <string>
#include <vector>

#include "query.h"

namespace evogait::gateway {

enum class Access {
  kPublic,  // anyone may ask
  kToken,   // needs the bearer token, when the gateway has one (POST and DELETE)
};

// What a handler gets: the request, the ids of its path template in order, and its query.
struct Call {
  const httplib::Request& request;
  std::vector<std::int64_t> ids;
  QueryParams query;
};

struct Route {
  std::string method;               // GET, POST or DELETE (HEAD is answered as GET)
  std::string path;                 // under /api/v1, as in the OpenAPI document: "/experiments/{id}"
  std::vector<std::string> params;  // the query parameters it takes
  Access access = Access::kPublic;
  std::function<void(const Call&, httplib::Response&)> handler;
};

class Router {
 public:
  explicit Router(std::string prefix = "/api/v1") : prefix_(std::move(prefix)) {}
  // A template's "{id}" segments are positive integer ids (ParseId). Mutating methods must
  // need the token: a POST or DELETE declared public is refused (kInternal).
  void Add(Route route);

  struct Match {
    const Route* route = nullptr;
    std::vector<std::string> segments;  // the text of each {id}, in order
  };
  // The route of `method` on `path`. Throws Error(kNotFound) when no route has the path and
  // Error(kMethodNotAllowed) when none has the method; `allow` is then set to the methods the
  // path has ("GET, POST").
  Match Find(const std::string& method, const std::string& path, std::string& allow) const;
  // The path template a path matches ("/api/v1/experiments/{id}"), or "unmatched": the label
  // of the request metrics.
  std::string Label(const std::string& path) const;
  // The call of a match: its ids parsed, its query checked against the route's parameters.
  Call MakeCall(const httplib::Request& req, const Match& m) const;
  const std::vector<Route>& routes() const { return routes_; }
  const std::string& prefix() const { return prefix_; }

 private:
  std::string prefix_;
  std::vector<Route> routes_;
  std::vector<std::regex> patterns_;  // one per route
};

}  // namespace evogait::gateway
