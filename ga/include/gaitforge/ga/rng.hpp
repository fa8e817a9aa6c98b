// The one random generator of the GA: std::mt19937_64 (its output sequence and its textual state
// are fixed by the C++ standard) with distribution code of our own, because the std
// distributions differ between standard libraries and a run must replay bit for bit.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <string_view>

#include "gaitforge/error/expected.hpp"

namespace gaitforge::ga {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1): the top 53 bits of one draw.
  double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // Uniform in [low, high].
  double uniform(double low, double high);
  bool bernoulli(double probability) { return uniform01() < probability; }
  // Uniform integer in [0, n), n > 0, without modulo bias.
  std::uint64_t below(std::uint64_t n);

  // The engine's state as the standard's text form, and back.
  std::string state() const;
  static Expected<Rng> from_state(std::string_view text);

 private:
  Rng() = default;
  std::mt19937_64 engine_;
};

}  // namespace gaitforge::ga
