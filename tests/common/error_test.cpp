#include "evogait/common/error.h"

#include <gtest/gtest.h>

namespace evogait {

// Every error code has a distinct, stable name used by the service shells.
TEST(Error, CodesHaveDistinctNames) {
  EXPECT_EQ(ToString(ErrorCode::kInvalidArgument), "invalid_argument");
  EXPECT_EQ(ToString(ErrorCode::kNotFound), "not_found");
  EXPECT_NE(ToString(ErrorCode::kInternal), ToString(ErrorCode::kResourceExhausted));
  EXPECT_NE(ToString(ErrorCode::kFailedPrecondition), ToString(ErrorCode::kInternal));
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
