#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "gaitforge/protocol/sexp.hpp"

namespace gaitforge::protocol {
namespace {

TEST(protocol_numbers, LenientReadsLikeAtof) {
  // std::atof in the "C" locale is the reference the real server uses.
  for (const char* atom : {"1", "1.0", "+1", "-1", "1e-3", ".5", "-.5", "5.", "abc", "", "1x", "-0.00",
                           "0.00", "12.34", "-61.32", "9.81", "1e+2", "1E2", "0x10", "0x1p3", "0x", "+-1",
                           "--1", "-", "+", ".", "e5", "3.7", "123456789012345678", "1e999", "-1e999",
                           "1e-999", "0.1e-320", "00012", "1.5e", "1.5e+", "12.5abc", "inf", "-inf", "infinity"}) {
    const double ours = to_double_lenient(atom);
    const double theirs = std::atof(atom);
    EXPECT_EQ(ours, theirs) << "atom '" << atom << "'";
    EXPECT_EQ(std::signbit(ours), std::signbit(theirs)) << "atom '" << atom << "'";
  }
  EXPECT_TRUE(std::isnan(to_double_lenient("nan")));
  EXPECT_TRUE(std::isnan(to_double_lenient("-nan")));
}

TEST(protocol_numbers, LenientIntegersTruncateLikeACast) {
  EXPECT_EQ(to_int_lenient("3.7"), 3);
  EXPECT_EQ(to_int_lenient("-3.7"), -3);
  EXPECT_EQ(to_int_lenient("abc"), 0);
  EXPECT_EQ(to_int_lenient("7"), 7);
  EXPECT_EQ(to_int_lenient("nan"), 0);
  EXPECT_EQ(to_int_lenient("1e30"), std::numeric_limits<int>::max());
  EXPECT_EQ(to_int_lenient("-1e30"), std::numeric_limits<int>::min());
}

TEST(protocol_numbers, StrictNeedsTheWholeAtomToBeAFiniteNumber) {
  EXPECT_EQ(to_double_strict("12.34"), 12.34);
  EXPECT_EQ(to_double_strict("+1"), 1.0);
  EXPECT_EQ(to_double_strict(".5"), 0.5);
  EXPECT_EQ(to_double_strict("1e-3"), 1e-3);
  EXPECT_EQ(to_double_strict("-4.37114e-08"), -4.37114e-08);
  for (const char* bad : {"", "abc", "1x", "inf", "nan", "1e999", "+-1", "0x10", "1.5e", " 1", "+"}) {
    EXPECT_FALSE(to_double_strict(bad).has_value()) << bad;
  }
  EXPECT_EQ(to_int_strict("11"), 11);
  EXPECT_EQ(to_int_strict("+3"), 3);
  EXPECT_EQ(to_int_strict("-1"), -1);
  for (const char* bad : {"", "3.7", "x", "99999999999", "1e2", "+"}) {
    EXPECT_FALSE(to_int_strict(bad).has_value()) << bad;
  }
}

TEST(protocol_numbers, FastPathAgreesWithFullParser) {
  // Two-decimal values as the server prints them, over a wide range.
  for (long cents = -2000000; cents <= 2000000; cents += 997) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", static_cast<double>(cents) / 100.0);
    EXPECT_EQ(to_double_lenient(text), std::strtod(text, nullptr)) << text;
  }
}

TEST(protocol_numbers, EveryDecimalShapeAgreesWithStrtod) {
  // The two-decimal fast path, the general plain-decimal path and the full parser must give
  // strtod's bits for every shape, including the lengths where one path hands over to the next.
  const char* const formats[] = {"%.2f", "%+.2f", "%.1f", "%.3f", "%.0f", "%.6f", "%.2e"};
  const double magnitudes[] = {0.0, 0.004, 0.005, 0.015, 0.125, 1.0, 9.995, 61.32, 179.99, 12345.675,
                               9999999999999.99, 12345678901234.56, 123456789012345.6, 4.37114e-08};
  for (const char* format : formats) {
    for (const double magnitude : magnitudes) {
      for (const double value : {magnitude, -magnitude}) {
        char text[64];
        std::snprintf(text, sizeof text, format, value);
        const double expected = std::strtod(text, nullptr);
        EXPECT_EQ(std::bit_cast<std::uint64_t>(to_double_lenient(text)), std::bit_cast<std::uint64_t>(expected)) << text;
        EXPECT_EQ(std::bit_cast<std::uint64_t>(*to_double_strict(text)), std::bit_cast<std::uint64_t>(expected)) << text;
      }
    }
  }
}

}  // namespace
}  // namespace gaitforge::protocol
