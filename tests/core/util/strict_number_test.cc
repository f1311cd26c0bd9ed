#include "core/util/strict_number.h"

#include <gtest/gtest.h>

#include "core/util/check.h"

namespace ag {
namespace {

TEST(StrictNumberTest, PlainDecimalsParse) {
  EXPECT_EQ(*ParseStrictDouble("0"), 0.0);
  EXPECT_EQ(*ParseStrictDouble("-1.5"), -1.5);
  EXPECT_EQ(*ParseStrictDouble("+2"), 2.0);
  EXPECT_EQ(*ParseStrictDouble("1e3"), 1000.0);
  EXPECT_EQ(*ParseStrictDouble("2.5E-2"), 0.025);
  EXPECT_EQ(*ParseStrictDouble(".5"), 0.5);
  EXPECT_EQ(*ParseStrictDouble("5."), 5.0);
  EXPECT_EQ(*ParseStrictDouble("0.1"), 0.1);  // correctly rounded, in any locale
  EXPECT_EQ(*ParseStrictInt("42"), 42);
  EXPECT_EQ(*ParseStrictInt("-7"), -7);
}

TEST(StrictNumberTest, EverythingElseIsRefused) {
  for (const char* bad : {"", " 1", "1 ", "0x10", "0X1p3", "inf", "-inf", "nan", "NaN", "1e",
                          "1e+", "e5", ".", "-", "+", "1,5", "1.2.3", "12abc", "--1", "+-1",
                          "1e999", "-1e999", "1e-999", "5e-324", "\xff", "1\n"}) {
    EXPECT_FALSE(ParseStrictDouble(bad).has_value()) << "'" << bad << "'";
  }
  for (const char* bad : {"", "1.0", "1e3", "0x10", " 1", "9223372036854775808", "1_000"})
    EXPECT_FALSE(ParseStrictInt(bad).has_value()) << "'" << bad << "'";
  EXPECT_EQ(*ParseStrictInt("9223372036854775807"), 9223372036854775807LL);
}

TEST(StrictNumberTest, ErrorsNameWhereAndShowTheTextSafely) {
  try {
    ParseNumberOrThrow("0x1\x01junk", "telemetry.csv: line 3");
    ADD_FAILURE();
  } catch (const CheckError& e) {
    EXPECT_NE(std::string(e.what()).find("telemetry.csv: line 3: not a number: '0x1?junk'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(QuoteForError(std::string(100, 'a'), 5), "aaaaa...");
}

}  // namespace
}  // namespace ag
