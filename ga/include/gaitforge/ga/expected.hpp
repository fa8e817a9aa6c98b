// A value or an error that names what went wrong and where: how ga reports bad files, flags and
// processes at its edges (C++20 has no std::expected).
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace gaitforge::ga {

struct Error {
  std::string message;
};

template <class T>
class Expected {
 public:
  Expected(T value) : state_(std::in_place_index<0>, std::move(value)) {}
  Expected(Error error) : state_(std::in_place_index<1>, std::move(error)) {}

  bool ok() const { return state_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & { return std::get<0>(state_); }
  const T& value() const& { return std::get<0>(state_); }
  T&& value() && { return std::get<0>(std::move(state_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  const Error& error() const { return std::get<1>(state_); }

 private:
  std::variant<T, Error> state_;
};

// Success or an error, for operations without a result.
using Status = Expected<std::monostate>;
inline Status success() { return std::monostate{}; }

}  // namespace gaitforge::ga
