#include "gaitforge/protocol/framing.hpp"

namespace gaitforge::protocol {

namespace {
constexpr std::size_t kPrefixBytes = 4;

std::uint32_t read_be32(const char* p) {
  const auto byte = [p](int i) { return static_cast<std::uint32_t>(static_cast<unsigned char>(p[i])); };
  return byte(0) << 24 | byte(1) << 16 | byte(2) << 8 | byte(3);
}
}  // namespace

void append_frame(std::string_view payload, std::string& out) {
  const auto n = static_cast<std::uint32_t>(payload.size());
  const char prefix[kPrefixBytes] = {static_cast<char>(n >> 24), static_cast<char>(n >> 16),
                                     static_cast<char>(n >> 8), static_cast<char>(n)};
  out.append(prefix, kPrefixBytes);
  out.append(payload);
}

FrameDecoder::FrameDecoder(std::size_t max_frame_bytes) : max_frame_bytes_(max_frame_bytes) {}

void FrameDecoder::feed(std::string_view bytes) {
  if (failed() || bytes.empty()) return;
  // Drop what was handed out already, so the buffer holds only unconsumed bytes.
  if (read_pos_ > 0) {
    buffer_.erase(0, read_pos_);
    read_pos_ = 0;
    // Give back the room of a big frame once it is gone.
    constexpr std::size_t kKeepBytes = std::size_t{64} << 10;
    if (buffer_.capacity() > kKeepBytes && buffer_.capacity() > 4 * (buffer_.size() + bytes.size())) {
      buffer_.shrink_to_fit();
    }
  }
  buffer_.append(bytes);
}

std::optional<std::string_view> FrameDecoder::next() {
  if (failed()) return std::nullopt;
  const std::size_t available = buffer_.size() - read_pos_;
  if (available < kPrefixBytes) return std::nullopt;
  const std::size_t length = read_be32(buffer_.data() + read_pos_);
  if (length > max_frame_bytes_) {
    error_ = Error{static_cast<std::size_t>(consumed_), "frame length prefix exceeds the maximum frame size"};
    buffer_.clear();
    buffer_.shrink_to_fit();
    read_pos_ = 0;
    return std::nullopt;
  }
  if (available - kPrefixBytes < length) return std::nullopt;
  const std::string_view frame(buffer_.data() + read_pos_ + kPrefixBytes, length);
  read_pos_ += kPrefixBytes + length;
  consumed_ += kPrefixBytes + length;
  return frame;
}

}  // namespace gaitforge::protocol
