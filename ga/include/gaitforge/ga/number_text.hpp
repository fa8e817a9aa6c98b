// Doubles as the shortest text that reads back to the same bits, always with a '.' or exponent
// so TOML reads a float; and strict parsing of numbers from text.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace gaitforge::ga {

std::string format_double(double value);
// The whole of `text` (surrounding blanks allowed) as a double, or nothing.
std::optional<double> parse_double(std::string_view text);

}  // namespace gaitforge::ga
