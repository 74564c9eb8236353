#include "evogait/common/error.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace evogait {

// Every error code has a distinct, stable name used by the service shells.
TEST(Error, CodesHaveDistinctNames) {
  EXPECT_EQ(ToString(ErrorCode::kInvalidArgument), "invalid_argument");
  EXPECT_EQ(ToString(ErrorCode::kNotFound), "not_found");
  EXPECT_NE(ToString(ErrorCode::kInternal), ToString(ErrorCode::kResourceExhausted));
  EXPECT_NE(ToString(ErrorCode::kFailedPrecondition), ToString(ErrorCode::kInternal));
}

// The one code -> HTTP status and exit code table, written out here as the README and
// docs/reference/conventions.md state it; every code has a distinct name.
TEST(Error, OneTableForHttpAndExitCodes) {
  struct Row {
    ErrorCode code;
    int http, exit;
  };
  const Row rows[] = {{ErrorCode::kInvalidArgument, 400, 2},   {ErrorCode::kNotFound, 404, 2},
                      {ErrorCode::kFailedPrecondition, 409, 3}, {ErrorCode::kResourceExhausted, 429, 4},
                      {ErrorCode::kUnavailable, 503, 5},        {ErrorCode::kDeadlineExceeded, 504, 7},
                      {ErrorCode::kUnsupportedVersion, 502, 6}, {ErrorCode::kInternal, 500, 1},
                      {ErrorCode::kUnauthenticated, 401, 2},    {ErrorCode::kMethodNotAllowed, 405, 2},
                      {ErrorCode::kUnsupportedMediaType, 415, 2}};
  EXPECT_EQ(std::size(rows), std::size(kErrorCodes));
  for (const auto& r : rows) {
    EXPECT_EQ(HttpStatus(r.code), r.http) << ToString(r.code);
    EXPECT_EQ(ExitCode(r.code), r.exit) << ToString(r.code);
  }
  std::set<std::string_view> names;
  for (ErrorCode c : kErrorCodes) names.insert(ToString(c));
  EXPECT_EQ(names.size(), std::size(kErrorCodes));
}

// Numbers in messages read as a person writes them, and back as the same double.
TEST(Error, FormatNumberIsShortAndExact) {
  EXPECT_EQ(FormatNumber(600), "600");
  EXPECT_EQ(FormatNumber(0.01), "0.01");
  EXPECT_EQ(FormatNumber(-2.5), "-2.5");
  EXPECT_EQ(FormatNumber(1e-7), "1e-07");
  const double third = 1.0 / 3.0;
  EXPECT_EQ(std::stod(FormatNumber(third)), third);
}

// ThrowInvalid carries the message and the invalid-argument code.
TEST(Error, ThrowInvalidCarriesCodeAndMessage) {
  try {
    ThrowInvalid("ga.elitism: too large");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
    EXPECT_STREQ(e.what(), "ga.elitism: too large");
  }
}

}  // namespace evogait
