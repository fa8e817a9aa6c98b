// Errors as values: what went wrong in a frame and at which byte.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>
#include <utility>
#include <variant>

namespace gaitforge::protocol {

// A problem found in input bytes. `offset` counts from the start of the frame (or of the byte
// stream, for the frame decoder). `reason` is a static English phrase; it never dangles.
struct Error {
  std::size_t offset = 0;
  std::string_view reason;

  friend bool operator==(const Error&, const Error&) = default;
};

// A value or an Error. Small on purpose: ok(), value(), error(), and * / -> for the value.
template <class T>
class Result {
 public:
  Result(T value) : state_(std::move(value)) {}          // NOLINT: implicit by design
  Result(Error error) : state_(std::move(error)) {}      // NOLINT: implicit by design

  bool ok() const { return state_.index() == 0; }
  explicit operator bool() const { return ok(); }

  // Precondition: ok().
  T& value() & { return std::get<0>(state_); }
  const T& value() const& { return std::get<0>(state_); }
  T&& value() && { return std::get<0>(std::move(state_)); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

  // Precondition: !ok().
  const Error& error() const { return std::get<1>(state_); }

 private:
  std::variant<T, Error> state_;
};

// Success or an Error, for functions that fill an output parameter.
class Status {
 public:
  Status() = default;
  Status(Error error) : error_(error) {}  // NOLINT: implicit by design

  bool ok() const { return !error_.has_value(); }
  explicit operator bool() const { return ok(); }
  // Precondition: !ok().
  const Error& error() const { return *error_; }
  const std::optional<Error>& maybe_error() const { return error_; }

 private:
  std::optional<Error> error_;
};

}  // namespace gaitforge::protocol
