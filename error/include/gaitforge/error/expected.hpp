// Errors as values, for every gaitforge library: an Error names what went wrong (and, in input
// bytes, where); Expected<T> is a value or an Error; Status is success or an Error.
// (C++20 has no std::expected.)
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>

namespace gaitforge {

class Error {
 public:
  // A message built at run time: file, line, key, what was wrong.
  explicit Error(std::string message) : owned_(std::move(message)) {}
  // A problem at a byte (or node) of some input, told by a phrase with static storage (a
  // string literal). Allocates nothing, so a parser's error path stays as cheap as its
  // success path; the phrase is viewed, never copied, and must outlive every copy.
  Error(std::size_t offset, std::string_view static_phrase) : phrase_(static_phrase), offset_(offset) {}

  std::string_view message() const { return phrase_.data() != nullptr ? phrase_ : std::string_view(owned_); }
  // Where in the input, for errors about input bytes: counted from the start of the frame
  // (or of the stream, or the node index), as the function returning the error says.
  std::optional<std::size_t> offset() const { return offset_; }

  friend bool operator==(const Error& a, const Error& b) {
    return a.message() == b.message() && a.offset_ == b.offset_;
  }

 private:
  std::string owned_;
  std::string_view phrase_;  // when set, the message; owned_ stays empty
  std::optional<std::size_t> offset_;
};

template <class T>
class Expected {
 public:
  Expected(T value) : state_(std::in_place_index<0>, std::move(value)) {}    // NOLINT: implicit by design
  Expected(Error error) : state_(std::in_place_index<1>, std::move(error)) {}  // NOLINT: implicit by design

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

// Success or an Error, for operations without a result (or that fill an output parameter).
class Status {
 public:
  Status() = default;
  Status(Error error) : error_(std::move(error)) {}  // NOLINT: implicit by design

  bool ok() const { return !error_.has_value(); }
  explicit operator bool() const { return ok(); }
  // Precondition: !ok().
  const Error& error() const { return *error_; }
  const std::optional<Error>& maybe_error() const { return error_; }

 private:
  std::optional<Error> error_;
};

inline Status success() { return {}; }

}  // namespace gaitforge
