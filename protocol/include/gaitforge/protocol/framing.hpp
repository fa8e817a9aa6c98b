// Framing of both SimSpark ports (PROTOCOL.md §1): a 4-byte big-endian payload length, then the
// payload. No terminator, no NUL.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "gaitforge/error/expected.hpp"

namespace gaitforge::protocol {

// Generous for every real peer (percepts are 1.5-4 KiB, full monitor frames about 10 KiB with one
// robot, a few hundred KiB with 22), small enough that a hostile prefix costs nothing.
inline constexpr std::size_t kDefaultMaxFrameBytes = std::size_t{1} << 20;

// Appends the 4-byte big-endian length of `payload` and then `payload` to `out`.
// Precondition: payload.size() <= UINT32_MAX.
void append_frame(std::string_view payload, std::string& out);

// Reassembles frames from arbitrary chunks of a byte stream: partial frames, several frames per
// chunk, a prefix split over chunks. Holds only the bytes not yet handed out as frames; a length
// prefix is never used to reserve memory, so a 2 GiB prefix costs 4 bytes and an error.
//
//   FrameDecoder decoder;
//   decoder.feed(chunk);
//   while (auto frame = decoder.next()) handle(*frame);
//   if (decoder.failed()) drop_client(decoder.error());
class FrameDecoder {
 public:
  explicit FrameDecoder(std::size_t max_frame_bytes = kDefaultMaxFrameBytes);

  // Appends received bytes. Ignored once the decoder has failed.
  void feed(std::string_view bytes);

  // The next complete frame's payload (possibly empty), or nullopt if none is complete yet or the
  // decoder has failed. The view stays valid until the next call of feed() or next().
  std::optional<std::string_view> next();

  // A length prefix above max_frame_bytes() makes the decoder fail for good: the stream cannot be
  // resynchronised. error().offset() is the stream offset of that prefix.
  bool failed() const { return error_.has_value(); }
  // Precondition: failed().
  const Error& error() const { return *error_; }

  std::size_t max_frame_bytes() const { return max_frame_bytes_; }
  // Bytes received but not yet returned as frames (a partial frame, or whole frames not yet taken).
  std::size_t buffered_bytes() const { return buffer_.size() - read_pos_; }
  // Total bytes consumed as complete frames (prefixes included) since construction.
  std::uint64_t consumed_bytes() const { return consumed_; }

 private:
  std::size_t max_frame_bytes_;
  std::string buffer_;
  std::size_t read_pos_ = 0;
  std::uint64_t consumed_ = 0;
  std::optional<Error> error_;
};

}  // namespace gaitforge::protocol
