// Internal: the exact fast paths for the plain decimals every SimSpark peer writes.
#pragma once

#include <bit>
#include <cstdint>
#include <string_view>

namespace gaitforge::protocol::detail {

inline unsigned digit_value(char c) { return static_cast<unsigned>(static_cast<unsigned char>(c)) - '0'; }

// The sign bit set on a non-negative double, without a branch: signs are as often one way as
// the other. (-0.00 gives -0.0, as strtod.)
inline double with_sign(double magnitude, bool negative) {
  return std::bit_cast<double>(std::bit_cast<std::uint64_t>(magnitude) | std::uint64_t{negative} << 63);
}

// "-?\d{1,13}\.\d\d", the "%.2f" shape of every number the server sends. At most 15 digits:
// the mantissa and 100 are exact doubles, so one division is correctly rounded (Clinger's fast
// path) and the result is strtod's.
inline bool parse_two_decimals(std::string_view s, double& value) {
  if (s.size() < 4) return false;
  const char* p = s.data();
  const char* const dot = p + s.size() - 3;
  const bool negative = *p == '-';
  p += negative;
  if (*dot != '.' || p == dot || dot - p > 13) return false;
  std::uint64_t mantissa = 0;
  for (; p != dot; ++p) {
    const unsigned digit = digit_value(*p);
    if (digit > 9) return false;
    mantissa = mantissa * 10 + digit;
  }
  const unsigned tenths = digit_value(dot[1]);
  const unsigned hundredths = digit_value(dot[2]);
  if (tenths > 9 || hundredths > 9) return false;
  mantissa = mantissa * 100 + tenths * 10 + hundredths;
  value = with_sign(static_cast<double>(mantissa) / 100.0, negative);
  return true;
}

// "[+-]digits[.digits]" with at most 15 digits (monitor and agent numbers), by the same exact
// division. False for anything else (exponents, hex, inf, ...), which needs the full parser.
bool parse_plain_decimal(std::string_view s, double& value);

}  // namespace gaitforge::protocol::detail
