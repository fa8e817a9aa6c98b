#include "gaitforge/ga/rng.hpp"

#include <algorithm>
#include <limits>
#include <sstream>

namespace gaitforge::ga {

double Rng::uniform(double low, double high) {
  // Rounding can land on `high`, never beyond it.
  return std::min(high, low + (high - low) * uniform01());
}

std::uint64_t Rng::below(std::uint64_t n) {
  // Reject the top partial copy of [0, n) so every value is equally likely.
  const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
  for (;;) {
    const std::uint64_t draw = engine_();
    if (draw < limit) return draw % n;
  }
}

std::string Rng::state() const {
  std::ostringstream text;
  text << engine_;
  return text.str();
}

Expected<Rng> Rng::from_state(std::string_view text) {
  Rng rng;
  std::istringstream in{std::string(text)};
  in >> rng.engine_;
  if (in.fail()) return Error{"not a mt19937_64 state"};
  return rng;
}

}  // namespace gaitforge::ga
