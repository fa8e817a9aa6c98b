// Internal: the exact fast path for the plain decimals every SimSpark peer writes.
#pragma once

#include <cstdint>
#include <string_view>

namespace gaitforge::protocol::detail {

inline constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

inline unsigned digit_value(char c) { return static_cast<unsigned>(static_cast<unsigned char>(c)) - '0'; }

// "[+-]digits[.digits]" with at most 15 digits: mantissa and power of ten are exact doubles, so
// one division is correctly rounded (Clinger's fast path). Covers every number the server sends;
// its "%.2f" shape (two fraction digits) skips the fraction loop.
inline bool parse_simple_decimal(std::string_view s, double& value) {
  const char* p = s.data();
  const char* end = p + s.size();
  bool negative = false;
  if (p != end && (*p == '-' || *p == '+')) negative = *p++ == '-';
  std::uint64_t mantissa = 0;
  int fraction_digits = 0;
  std::uint64_t cents = 0;
  if (end - p >= 4 && end[-3] == '.' && digit_value(end[-2]) < 10 && digit_value(end[-1]) < 10) {
    cents = digit_value(end[-2]) * 10 + digit_value(end[-1]);
    fraction_digits = 2;
    end -= 3;
    if (end - p > 13) return false;
  }
  const char* const digits_start = p;
  for (unsigned d; p != end && (d = digit_value(*p)) < 10; ++p) mantissa = mantissa * 10 + d;
  std::ptrdiff_t digits = p - digits_start;
  if (fraction_digits == 2) {
    if (p != end || digits == 0) return false;
    mantissa = mantissa * 100 + cents;
  } else {
    if (p != end) {
      if (*p != '.') return false;
      const char* const fraction_start = ++p;
      for (unsigned d; p != end && (d = digit_value(*p)) < 10; ++p) mantissa = mantissa * 10 + d;
      if (p != end) return false;
      fraction_digits = static_cast<int>(p - fraction_start);
      digits += fraction_digits;
    }
    if (digits == 0 || digits > 15) return false;
  }
  const double magnitude = static_cast<double>(mantissa) / kPow10[fraction_digits];
  value = negative ? -magnitude : magnitude;
  return true;
}

}  // namespace gaitforge::protocol::detail
