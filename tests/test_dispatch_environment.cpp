// The dispatcher's copy of FASTCORNER_KERNEL. It once kept the pointer getenv gave, so
// when a program changed the storage behind the variable after the choice (putenv of its
// own buffer, a review session's case), dispatch_info() reported a request the choice was
// not made from. A binary of its own: the choice is made once per process, and here it is
// made inside the test, after the variable was put in a buffer the test owns.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>

#include "fastcorner/fastcorner.hpp"

namespace {

char g_variable[] = "FASTCORNER_KERNEL=no-such-kernel";

TEST(DispatchEnvironment, TheRequestIsCopiedWhenTheChoiceIsMade) {
  ASSERT_EQ(putenv(g_variable), 0);
  const fastcorner::DispatchInfo before = fastcorner::dispatch_info();  // the choice, made now
  ASSERT_STREQ(before.requested, "no-such-kernel") << "the choice was made before this test";
  std::memcpy(g_variable + std::strlen("FASTCORNER_KERNEL="), "scalar", sizeof "scalar");
  const fastcorner::DispatchInfo after = fastcorner::dispatch_info();
  EXPECT_STREQ(after.requested, "no-such-kernel");
  EXPECT_STREQ(before.requested, "no-such-kernel");
  EXPECT_NE(std::strstr(after.fallback_reason, "names no kernel"), nullptr) << after.fallback_reason;
}

}  // namespace
