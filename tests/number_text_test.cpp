// Numbers written for people (slasim/io/number_text.hpp): decimals for inch designs as before,
// significant digits for the small values of millimetre ones.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "slasim/io/number_text.hpp"

namespace slasim::io {
namespace {

TEST(NumberText, SmallValuesKeepThreeSignificantDigits) {
  EXPECT_EQ(fixedText(-0.02760, 3), "-0.0276");   // a camber gain in deg/mm (was -0.028)
  EXPECT_EQ(fixedText(-0.0016, 3), "-0.00160");   // an optimised toe gain (was -0.002)
  EXPECT_EQ(fixedText(0.000280, 3), "0.000280");
  EXPECT_EQ(fixedText(-0.0000123456, 3), "-0.0000123");
  EXPECT_EQ(fixedText(0.05, 2), "0.0500");
}

TEST(NumberText, ValuesFromATenthUpKeepTheirDecimals) {
  EXPECT_EQ(fixedText(1.2213, 3), "1.221");
  EXPECT_EQ(fixedText(-0.467, 3), "-0.467");
  EXPECT_EQ(fixedText(5.33633, 3), "5.336");
  EXPECT_EQ(fixedText(13.04, 1), "13.0");
  EXPECT_EQ(fixedText(695620.0, 3), "695620.000");
  EXPECT_EQ(fixedText(0.04807, 5), "0.04807");  // more decimals asked for than needed: as asked
}

TEST(NumberText, RoundOffIsZeroAndZeroHasNoSign) {
  EXPECT_EQ(fixedText(1e-17, 3), "0.000");
  EXPECT_EQ(fixedText(-3e-12, 3), "0.000");
  EXPECT_EQ(fixedText(-0.0, 3), "0.000");
  EXPECT_EQ(fixedText(-0.0004999, 0), "-0.000500");  // small, not round-off: its digits
}

TEST(NumberText, NotFiniteIsNotANumber) {
  EXPECT_EQ(fixedText(std::numeric_limits<double>::quiet_NaN(), 3), "n/a");
  EXPECT_EQ(fixedText(std::numeric_limits<double>::infinity(), 3), "n/a");
}

}  // namespace
}  // namespace slasim::io
