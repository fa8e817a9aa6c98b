// FNV-1a, 64 bits: the fixed-value hash of the determinism guards (tests/README.md).
#pragma once

#include <cinttypes>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace gaitforge::testing {

inline constexpr std::uint64_t kFnv1aOffset = 0xcbf29ce484222325ull;

// Continues `hash` over `n` bytes at `data`; start from kFnv1aOffset.
inline std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t hash = kFnv1aOffset) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    hash ^= bytes[i];
    hash *= 0x100000001b3ull;
  }
  return hash;
}

inline std::uint64_t fnv1a(std::string_view bytes, std::uint64_t hash = kFnv1aOffset) {
  return fnv1a(bytes.data(), bytes.size(), hash);
}

// "0x" and 16 hex digits, as the constants in the tests are written.
inline std::string hash_literal(std::uint64_t hash) {
  char text[19];
  std::snprintf(text, sizeof text, "0x%016" PRIx64, hash);
  return text;
}

}  // namespace gaitforge::testing
