// The text helpers of io/text.hpp: trimming, case folding, unquoting, splitting, reading
// numbers, and the one number formatter whose exact output every written file depends on.
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "io/text.hpp"

using namespace girdle;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// What an ostream with setprecision(digits) writes: the text the writers produced before
/// they called formatNumber, which must not change by a byte.
std::string streamed(double x, int digits) {
  std::ostringstream s;
  s << std::setprecision(digits) << x;
  return s.str();
}

}  // namespace

TEST(Text, TrimLowerUnquote) {
  EXPECT_EQ(trim(" \t a b \r\n\f\v"), "a b");
  EXPECT_EQ(trim(" \t\r\n"), "");
  EXPECT_EQ(lower("DLTa Time"), "dlta time");
  EXPECT_EQ(unquote("  \" endheader \"\r"), "endheader");
  EXPECT_EQ(unquote("\"a\"b\""), "a\"b");  // one enclosing pair only
  EXPECT_EQ(unquote("\""), "\"");
  EXPECT_EQ(unquote("plain"), "plain");
}

TEST(Text, ClipForMessageKeepsShortValuesWhole) {
  EXPECT_EQ(clipForMessage(std::string(60, 'x')), std::string(60, 'x'));
  EXPECT_EQ(clipForMessage(std::string(61, 'x')), std::string(40, 'x') + "... (61 characters)");
}

TEST(Text, SplittingKeepsEmptyFieldsAndDropsCarriageReturns) {
  EXPECT_EQ(splitFields(" a , ,b,", ','), (std::vector<std::string>{"a", "", "b", ""}));
  EXPECT_EQ(splitFields("", ','), (std::vector<std::string>{""}));
  EXPECT_EQ(splitWhitespace(" 1\t2 \r\n 3 "), (std::vector<std::string>{"1", "2", "3"}));
  EXPECT_EQ(splitLines("a\r\nb\n\nc"), (std::vector<std::string>{"a", "b", "", "c"}));
}

TEST(Text, ParseNumberReadsTheWholeText) {
  EXPECT_EQ(parseNumber("1.5"), 1.5);
  EXPECT_EQ(parseNumber("+2e3"), 2000.0);
  EXPECT_EQ(parseNumber("-0.25"), -0.25);
  EXPECT_TRUE(std::isnan(*parseNumber("nan")));
  EXPECT_EQ(parseNumber("-inf"), -kInf);
  EXPECT_EQ(parseNumber("1e999"), kInf);  // beyond double: strtod's answer
  EXPECT_EQ(parseNumber("1e-999"), 0.0);
  for (const char* bad : {"", " 1", "1 ", "1,5", "0x1p3", "abc", "1e", "+", "--1"})
    EXPECT_FALSE(parseNumber(bad).has_value()) << bad;
}

TEST(Text, NumberListStopsAtTheFirstBadWord) {
  const NumberList ok = readNumberList(" 0 -9.80665\n 0 ");
  EXPECT_EQ(ok.values, (std::vector<double>{0.0, -9.80665, 0.0}));
  EXPECT_FALSE(ok.bad_word.has_value());
  const NumberList bad = readNumberList("1 2 nan 4");
  EXPECT_EQ(bad.values, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(bad.bad_word, "nan");  // not finite
  EXPECT_EQ(readNumberList("1 two").bad_word, "two");
}

TEST(Text, FormatNumberShortestRoundTrips) {
  EXPECT_EQ(formatNumber(0.1), "0.1");
  EXPECT_EQ(formatNumber(1.0), "1");
  EXPECT_EQ(formatNumber(-0.0), "-0");
  EXPECT_EQ(formatNumber(1e21), "1e+21");
  EXPECT_EQ(formatNumber(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(formatNumber(kNaN), "nan");
  EXPECT_EQ(formatNumber(-kInf), "-inf");
  for (double x : {0.1 + 0.2, 1.0 / 7.0, 6.02214076e23, 5e-324}) EXPECT_EQ(*parseNumber(formatNumber(x)), x);
}

TEST(Text, FormatNumberSignificantDigitsIsWhatAStreamWrites) {
  EXPECT_EQ(formatNumber(1.0 / 3.0, significantDigits(10)), "0.3333333333");
  EXPECT_EQ(formatNumber(123456789.0, significantDigits(6)), "1.23457e+08");
  EXPECT_EQ(formatNumber(0.5, significantDigits(6)), "0.5");
  EXPECT_EQ(formatNumber(30.0, significantDigits(6)), "30");
  EXPECT_EQ(formatNumber(1e-5, significantDigits(4)), "1e-05");
  EXPECT_EQ(formatNumber(kInf, significantDigits(10)), "inf");
  for (int digits : {4, 6, 8, 10, 12})
    for (double x : {0.0, -0.0, 1.0 / 3.0, -2.5e-7, 123456.789, 1e300, kNaN, -kInf, 9.99999999999})
      EXPECT_EQ(formatNumber(x, significantDigits(digits)), streamed(x, digits)) << x << " at " << digits;
}

TEST(Text, FormatNumberFixedDecimals) {
  EXPECT_EQ(formatNumber(0.5, fixedDecimals(9)), "0.500000000");
  EXPECT_EQ(formatNumber(-12.3456, fixedDecimals(1)), "-12.3");
  EXPECT_EQ(formatNumber(2.5, fixedDecimals(0)), "2");  // round half to even, as printf
  EXPECT_EQ(formatNumber(1e308, fixedDecimals(2)).size(), 309u + 3u);
}
