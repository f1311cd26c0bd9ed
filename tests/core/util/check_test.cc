#include "core/util/check.h"

#include <gtest/gtest.h>

namespace ag {
namespace {

TEST(CheckTest, ThrowCheckPassesSilentlyWhenTrue) { EXPECT_NO_THROW(THROW_CHECK(1 + 1 == 2)); }

TEST(CheckTest, ThrowCheckNamesConditionLocationAndMessage) {
  const int zoom = 12;
  try {
    THROW_CHECK_MSG(zoom <= 9, "zoom " << zoom << " is too large");
    FAIL() << "expected a CheckError";
  } catch (const CheckError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("zoom 12 is too large"), std::string::npos) << what;
    EXPECT_NE(what.find("zoom <= 9"), std::string::npos) << what;
    EXPECT_NE(what.find("check_test.cc"), std::string::npos) << what;
  }
}

TEST(CheckTest, CheckErrorIsARuntimeError) { EXPECT_THROW(THROW_CHECK(false), std::runtime_error); }

TEST(CheckDeathTest, CheckAbortsOnViolatedInvariant) {
  EXPECT_DEATH(CHECK_MSG(2 < 1, "invariant broken"), "invariant broken");
}

}  // namespace
}  // namespace ag
