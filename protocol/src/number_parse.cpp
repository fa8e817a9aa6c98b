// Number parsing of atoms without allocation or locale (PROTOCOL.md §2.1: atof semantics).
#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

#include "decimal_fast_path.hpp"
#include "gaitforge/protocol/sexp.hpp"

namespace gaitforge::protocol {

namespace {

// std::from_chars over [first, last) in `format`; on overflow/underflow gives +-inf / +-0 as strtod.
const char* from_chars_like_strtod(const char* first, const char* last, double& value,
                                   std::chars_format format) {
  const auto [ptr, ec] = std::from_chars(first, last, value, format);
  if (ec == std::errc::invalid_argument) return first;
  if (ec == std::errc::result_out_of_range) {
    bool tiny = false;
    for (const char* q = first; q + 1 < ptr; ++q) {
      if ((*q == 'e' || *q == 'E' || *q == 'p' || *q == 'P') && q[1] == '-') tiny = true;
    }
    const bool negative = *first == '-';
    value = tiny ? 0.0 : std::numeric_limits<double>::infinity();
    if (negative) value = -value;
  }
  return ptr;
}

}  // namespace

namespace detail {

bool parse_plain_decimal(std::string_view s, double& value) {
  constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  const char* p = s.data();
  const char* const end = p + s.size();
  const bool negative = p != end && *p == '-';
  if (p != end && (*p == '-' || *p == '+')) ++p;
  std::uint64_t mantissa = 0;
  const char* const digits_start = p;
  for (unsigned d; p != end && (d = digit_value(*p)) < 10; ++p) mantissa = mantissa * 10 + d;
  std::ptrdiff_t digits = p - digits_start;
  int fraction_digits = 0;
  if (p != end) {
    if (*p != '.') return false;
    const char* const fraction_start = ++p;
    for (unsigned d; p != end && (d = digit_value(*p)) < 10; ++p) mantissa = mantissa * 10 + d;
    if (p != end) return false;
    fraction_digits = static_cast<int>(p - fraction_start);
    digits += fraction_digits;
  }
  if (digits == 0 || digits > 15) return false;
  value = with_sign(static_cast<double>(mantissa) / kPow10[fraction_digits], negative);
  return true;
}

}  // namespace detail

double to_double_lenient(std::string_view atom) {
  double value = 0.0;
  if (detail::parse_two_decimals(atom, value) || detail::parse_plain_decimal(atom, value)) return value;
  const char* p = atom.data();
  const char* const end = p + atom.size();
  bool negative = false;
  if (p < end && (*p == '+' || *p == '-')) negative = *p++ == '-';
  if (p == end || *p == '+' || *p == '-') return 0.0;
  if (end - p > 2 && p[0] == '0' && (p[1] == 'x' || p[1] == 'X')) {
    value = 0.0;  // "0x" alone reads as 0, like strtod
    from_chars_like_strtod(p + 2, end, value, std::chars_format::hex);
  } else {
    value = 0.0;
    from_chars_like_strtod(p, end, value, std::chars_format::general);
  }
  return negative ? -value : value;
}

std::optional<double> to_double_strict(std::string_view atom) {
  double value = 0.0;
  if (detail::parse_two_decimals(atom, value) || detail::parse_plain_decimal(atom, value)) return value;
  const char* p = atom.data();
  const char* const end = p + atom.size();
  if (p < end && *p == '+') ++p;
  if (p == end || *p == '+' || (p != atom.data() && *p == '-')) return std::nullopt;
  const char* stop = from_chars_like_strtod(p, end, value, std::chars_format::general);
  if (stop != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

int to_int_lenient(std::string_view atom) {
  const double value = to_double_lenient(atom);
  if (std::isnan(value)) return 0;
  if (value <= static_cast<double>(std::numeric_limits<int>::min())) return std::numeric_limits<int>::min();
  if (value >= static_cast<double>(std::numeric_limits<int>::max())) return std::numeric_limits<int>::max();
  return static_cast<int>(value);
}

std::optional<int> to_int_strict(std::string_view atom) {
  const char* p = atom.data();
  const char* const end = p + atom.size();
  if (p < end && *p == '+') ++p;
  if (p == end || *p == '+') return std::nullopt;
  int value = 0;
  const auto [ptr, ec] = std::from_chars(p, end, value);
  if (ec != std::errc{} || ptr != end) return std::nullopt;
  return value;
}

}  // namespace gaitforge::protocol
