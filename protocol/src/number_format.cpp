// Locale-free number formatting with std::to_chars (exactly printf's rounding).
#include "gaitforge/protocol/number_format.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace gaitforge::protocol {

namespace {

constexpr std::size_t kBuffer = 400;  // "%.2f" of DBL_MAX has 312 characters

void append_non_finite(std::string& out, double value) {
  // glibc printf: "nan", "-nan", "inf", "-inf".
  if (std::signbit(value)) out.push_back('-');
  out.append(std::isnan(value) ? "nan" : "inf");
}

// "%g" with 6 significant digits for 1e-4 <= |value| < 1e6 away from a rounding tie, where the
// text is fixed-point: the value scaled to six integer digits, rounded, the point put back and
// trailing zeros dropped. False (nothing appended) elsewhere.
bool append_general6_fast(std::string& out, double value) {
  static constexpr double kPowers[] = {1e-4, 1e-3, 1e-2, 1e-1, 1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6};
  static constexpr double kScales[] = {1e9, 1e8, 1e7, 1e6, 1e5, 1e4, 1e3, 1e2, 1e1, 1e0};
  const double magnitude = std::fabs(value);
  if (!(magnitude >= kPowers[0] && magnitude < kPowers[10])) return false;
  int exponent = 0;  // kPowers[exponent] <= magnitude < kPowers[exponent + 1]
  while (magnitude >= kPowers[exponent + 1]) ++exponent;
  // The scales are exact, so `scaled` carries one rounding error, far below the tie margin.
  const double scaled = magnitude * kScales[exponent];
  const double rounded = std::nearbyint(scaled);
  if (scaled < 1e5 || rounded >= 1e6 || std::fabs(std::fabs(scaled - rounded) - 0.5) <= 1e-6) return false;
  char digits[6];
  auto integer = static_cast<unsigned>(rounded);
  for (int i = 5; i >= 0; --i, integer /= 10) digits[i] = static_cast<char>('0' + integer % 10);
  const int before_point = exponent - 3;  // digits before the point; <= 0: "0." and zeros first
  int last = 5;                           // the last digit written: trailing zeros after the point go
  while (last >= std::max(before_point, 0) && digits[last] == '0') --last;
  char text[16];
  int n = 0;
  if (std::signbit(value)) text[n++] = '-';
  if (before_point <= 0) {
    text[n++] = '0';
    text[n++] = '.';
    for (int i = before_point; i < 0; ++i) text[n++] = '0';
    for (int i = 0; i <= last; ++i) text[n++] = digits[i];
  } else {
    for (int i = 0; i < before_point; ++i) text[n++] = digits[i];
    if (last >= before_point) {
      text[n++] = '.';
      for (int i = before_point; i <= last; ++i) text[n++] = digits[i];
    }
  }
  out.append(text, static_cast<std::size_t>(n));
  return true;
}

}  // namespace

void append_fixed2(std::string& out, double value) {
  if (!std::isfinite(value)) return append_non_finite(out, value);
  // Fast path: when value*100 is not near a rounding tie, the rounded integer is the answer.
  const double scaled = value * 100.0;
  if (std::fabs(scaled) < 1e9) {  // there an ulp of `scaled` is far below the 1e-6 margin
    const double rounded = std::nearbyint(scaled);
    const double distance = std::fabs(std::fabs(scaled - rounded) - 0.5);
    if (distance > 1e-6) {
      const auto cents = static_cast<std::int64_t>(rounded);
      if (std::signbit(value)) out.push_back('-');
      const std::uint64_t magnitude = cents < 0 ? static_cast<std::uint64_t>(-cents) : static_cast<std::uint64_t>(cents);
      char digits[24];
      auto [end, ec] = std::to_chars(digits, digits + sizeof digits, magnitude / 100);
      (void)ec;
      out.append(digits, end);
      const auto frac = static_cast<unsigned>(magnitude % 100);
      const char tail[3] = {'.', static_cast<char>('0' + frac / 10), static_cast<char>('0' + frac % 10)};
      out.append(tail, 3);
      return;
    }
  }
  char buffer[kBuffer];
  const auto result = std::to_chars(buffer, buffer + kBuffer, value, std::chars_format::fixed, 2);
  out.append(buffer, result.ptr);
}

void append_stream_default(std::string& out, double value) {
  if (!std::isfinite(value)) return append_non_finite(out, value);
  if (append_general6_fast(out, value)) return;
  char buffer[kBuffer];
  const auto result = std::to_chars(buffer, buffer + kBuffer, value, std::chars_format::general, 6);
  out.append(buffer, result.ptr);
}

void append_shortest(std::string& out, double value) {
  if (!std::isfinite(value)) return append_non_finite(out, value);
  char buffer[kBuffer];
  const auto result = std::to_chars(buffer, buffer + kBuffer, value);
  out.append(buffer, result.ptr);
}

void append_int(std::string& out, std::int64_t value) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

}  // namespace gaitforge::protocol
