// Locale-free number formatting with std::to_chars (exactly printf's rounding).
#include "gaitforge/protocol/number_format.hpp"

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
