#include "router.h"

#include <gtest/gtest.h>

#include "evogait/common/error.h"

namespace evogait::gateway {
namespace {

Router Routes(std::vector<std::string>* calls) {
  Router r;
  auto note = [calls](std::string what) {
    return [calls, what](const Call& c, httplib::Response&) {
      std::string s = what;
      for (auto id : c.ids) s.append(" ").append(std::to_string(id));
      calls->push_back(s);
    };
  };
  r.Add({"GET", "/experiments", {"limit"}, Access::kPublic, note("list")});
  r.Add({"POST", "/experiments", {}, Access::kToken, note("submit")});
  r.Add({"GET", "/experiments/{id}", {}, Access::kPublic, note("get")});
  r.Add({"POST", "/experiments/{id}/cancel", {}, Access::kToken, note("cancel")});
  r.Add({"GET", "/openapi.json", {}, Access::kPublic, note("openapi")});
  return r;
}

ErrorCode CodeOf(const Router& r, const std::string& method, const std::string& path, std::string& allow) {
  try {
    r.Find(method, path, allow);
  } catch (const Error& e) {
    return e.code();
  }
  ADD_FAILURE() << method << " " << path << " matched";
  return ErrorCode::kInternal;
}

TEST(Router, FindsTheRouteOfAMethodAndPath) {
  std::vector<std::string> calls;
  const Router r = Routes(&calls);
  std::string allow;
  httplib::Request req;
  req.path = "/api/v1/experiments/42/cancel";
  const auto m = r.Find("POST", req.path, allow);
  ASSERT_NE(m.route, nullptr);
  EXPECT_EQ(m.route->path, "/experiments/{id}/cancel");
  EXPECT_EQ(m.route->access, Access::kToken);
  httplib::Response res;
  m.route->handler(r.MakeCall(req, m), res);
  EXPECT_EQ(calls, std::vector<std::string>{"cancel 42"});
  EXPECT_EQ(r.Find("HEAD", "/api/v1/experiments", allow).route->path, "/experiments");  // HEAD is GET
  EXPECT_EQ(r.Find("GET", "/api/v1/openapi.json", allow).route->path, "/openapi.json");
}

TEST(Router, RefusesAnUnknownPathAndAnotherMethodNamingWhatIsAllowed) {
  const Router r = Routes(nullptr);
  std::string allow;
  EXPECT_EQ(CodeOf(r, "GET", "/api/v1/nothing", allow), ErrorCode::kNotFound);
  EXPECT_EQ(CodeOf(r, "GET", "/api/v1/openapiXjson", allow), ErrorCode::kNotFound);  // the dot is literal
  EXPECT_EQ(CodeOf(r, "GET", "/api/v1/experiments/1/2", allow), ErrorCode::kNotFound);
  EXPECT_EQ(CodeOf(r, "DELETE", "/api/v1/experiments", allow), ErrorCode::kMethodNotAllowed);
  EXPECT_EQ(allow, "GET, POST");
  EXPECT_EQ(CodeOf(r, "GET", "/api/v1/experiments/3/cancel", allow), ErrorCode::kMethodNotAllowed);
  EXPECT_EQ(allow, "POST");
}

TEST(Router, ACallHasItsIdsAndOnlyItsDeclaredParameters) {
  const Router r = Routes(nullptr);
  std::string allow;
  httplib::Request req;
  req.params.emplace("limit", "5");
  const auto list = r.Find("GET", "/api/v1/experiments", allow);
  EXPECT_EQ(r.MakeCall(req, list).query.Int("limit", 1, 1, 10), 5);
  req.params.emplace("offset", "5");
  try {
    r.MakeCall(req, list);
    ADD_FAILURE() << "an undeclared parameter was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
    EXPECT_NE(std::string(e.what()).find("offset"), std::string::npos);
  }
  httplib::Request bad_id;
  const auto get = r.Find("GET", "/api/v1/experiments/x1", allow);
  EXPECT_THROW(r.MakeCall(bad_id, get), Error);
}

TEST(Router, LabelsAPathByItsTemplate) {
  const Router r = Routes(nullptr);
  EXPECT_EQ(r.Label("/api/v1/experiments/9"), "/api/v1/experiments/{id}");
  EXPECT_EQ(r.Label("/api/v1/elsewhere"), "unmatched");
}

// A route that changes something must need the token.
TEST(Router, AMutatingRouteDeclaredPublicIsRefused) {
  Router r;
  EXPECT_THROW(r.Add({"DELETE", "/experiments/{id}", {}, Access::kPublic, nullptr}), Error);
  EXPECT_NO_THROW(r.Add({"DELETE", "/experiments/{id}", {}, Access::kToken, nullptr}));
}

}  // namespace
}  // namespace evogait::gateway
