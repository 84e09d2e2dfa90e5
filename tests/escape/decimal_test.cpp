// Decimal text as deep-zoom coordinates take it: what check_decimal accepts,
// and log10_of_decimal beyond double's range.

#include <gtest/gtest.h>

#include <string>

#include <glint/escape/decimal.h>

namespace glint::escape {
namespace {

TEST(Decimal, AcceptsSignsFractionsAndExponents) {
  for (const char* text : {"0", "-1.5", "+.25", "3.", "1e14", "1.00e014", "-2E-300", "7e+999999999"})
    EXPECT_TRUE(check_decimal(text, "re").ok()) << text;
}

TEST(Decimal, RejectsWithTheNumbersNameAndTheReason) {
  const auto reason = [](std::string_view text) {
    const Status status = check_decimal(text, "im");
    return status.ok() ? std::string("accepted") : status.error().what;
  };
  EXPECT_EQ(reason(""), "im '' is not a decimal number: it is empty");
  EXPECT_EQ(reason("."), "im '.' is not a decimal number: expected digits");
  EXPECT_EQ(reason("1e"), "im '1e' is not a decimal number: expected digits after the exponent mark");
  EXPECT_EQ(reason("1e1000000000"), "im '1e1000000000' is not a decimal number: the exponent is beyond +-10^9");
  EXPECT_EQ(reason("0.7x5"), "im '0.7x5' is not a decimal number: unexpected 'x'");
  EXPECT_NE(reason(std::string(max_decimal_length + 1, '1')).find("longer than 200000 characters"), std::string::npos);
  EXPECT_TRUE(check_decimal(std::string(max_decimal_length, '1'), "im").ok());
}

TEST(Decimal, Log10ReadsTheMagnitudeFromTheDigitsAndTheExponent) {
  EXPECT_DOUBLE_EQ(*log10_of_decimal("1", "zoom"), 0.0);
  EXPECT_DOUBLE_EQ(*log10_of_decimal("1000", "zoom"), 3.0);
  EXPECT_DOUBLE_EQ(*log10_of_decimal("0.001", "zoom"), -3.0);
  EXPECT_NEAR(*log10_of_decimal("2.5e227", "zoom"), 227.39794000867204, 1e-12);
  EXPECT_NEAR(*log10_of_decimal("00031.6227766e1084", "zoom"), 1085.5, 1e-9);
  EXPECT_DOUBLE_EQ(*log10_of_decimal("1e-5000", "zoom"), -5000.0);
}

TEST(Decimal, Log10NeedsAPositiveNumber) {
  for (const char* text : {"0", "0.000e5", "-1", "x"}) {
    const Result<double> log10 = log10_of_decimal(text, "zoom");
    ASSERT_FALSE(log10.ok()) << text;
    EXPECT_EQ(log10.error().what.rfind("zoom ", 0), 0u) << log10.error().what;
  }
}

}  // namespace
}  // namespace glint::escape
