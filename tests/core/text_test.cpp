// The text codecs of core/text.h: numbers for machines round-trip, numbers for people carry
// four significant figures.
#include "core/text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/check.h"

namespace paa {
namespace {

TEST(FormatNumber, RoundTripsEveryDouble) {
  for (double v : {0.1, 1.0 / 3.0, 8.846200000000001e-05, -2.5e300, 5e-324, 259750.0}) {
    double back = 0.0;
    ASSERT_EQ(parse_decimal(format_number(v), &back), DecimalStatus::kOk);
    EXPECT_EQ(back, v) << format_number(v);
  }
}

TEST(TableNumber, FourSignificantFiguresPlainInsideTheDecadesScientificOutside) {
  EXPECT_EQ(table_number(0.99941234), "0.9994");
  EXPECT_EQ(table_number(259750.0), "259800");  // half away from zero on the decimal text
  EXPECT_EQ(table_number(20.0), "20");
  EXPECT_EQ(table_number(1.5), "1.5");
  EXPECT_EQ(table_number(8.846200000000001e-05), "8.846e-05");
  EXPECT_EQ(table_number(1.0e6), "1e+06");
  EXPECT_EQ(table_number(999999.0), "1e+06");  // rounds up into the next decade
  EXPECT_EQ(table_number(999.96), "1000");
  EXPECT_EQ(table_number(0.001), "0.001");
  EXPECT_EQ(table_number(0.00099999), "0.001");
  EXPECT_EQ(table_number(0.000123456), "1.235e-04");
  EXPECT_EQ(table_number(-147.0997), "-147.1");
  EXPECT_EQ(table_number(0.0), "0");
  EXPECT_EQ(table_number(-1e-300), "-1e-300");
  EXPECT_EQ(table_number(3.14159265, 2), "3.1");
  EXPECT_EQ(table_number(3.14159265, 6), "3.14159");
}

TEST(TableNumber, TheTextReadsBackWithinHalfAUnitOfTheLastFigure) {
  for (double v = 1.234567e-7; v < 1e9; v *= 3.7) {
    double back = 0.0;
    ASSERT_EQ(parse_decimal(table_number(v), &back), DecimalStatus::kOk) << table_number(v);
    EXPECT_LE(std::fabs(back - v), 5e-4 * std::fabs(v) * (1.0 + 1e-12)) << table_number(v);
  }
}

TEST(TableNumber, ANonFiniteValueIsAProgrammersError) {
  EXPECT_THROW(table_number(std::numeric_limits<double>::quiet_NaN()), ProgrammerError);
  EXPECT_THROW(table_number(std::numeric_limits<double>::infinity()), ProgrammerError);
}

// A name with control characters stays on one line (a TOML comment it is written into cannot
// be ended by it); every other byte is kept.
TEST(OneLine, ControlCharactersBecomeEscapesAndTheRestIsKept) {
  EXPECT_EQ(one_line("a';touch X;'b $(y) `z` & | \" \xc3\xa9"),
            "a';touch X;'b $(y) `z` & | \" \xc3\xa9");
  EXPECT_EQ(one_line("a\nb\rc\td\x1b\x7f"), "a\\nb\\rc\\td\\x1b\\x7f");
  EXPECT_EQ(one_line("line\n[device]\nbore = 1").find('\n'), std::string::npos);
  EXPECT_EQ(one_line(""), "");
}

}  // namespace
}  // namespace paa
