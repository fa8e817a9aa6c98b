// One TCP client of either port: length-prefixed frames in (reassembled, size-limited), frames
// out (newest wins when the client reads slowly), and the limits that get a broken or hostile
// client dropped with one log line. Lives on the server's one io_context thread.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>

#include <boost/asio/ip/tcp.hpp>

#include "gaitforge/protocol/framing.hpp"
#include "gaitforge/server/settings.hpp"

namespace gaitforge::server {

using Clock = std::chrono::steady_clock;

class Connection : public std::enable_shared_from_this<Connection> {
 public:
  // `send_buffer_bytes` fixes the kernel's send buffer: it bounds the memory a client that stops
  // reading can hold, and lets the stall limit see such a client soon.
  Connection(boost::asio::ip::tcp::socket socket, std::string label, const NetworkSettings& limits,
             int send_buffer_bytes);

  // Starts watching the socket for input.
  void start();

  // Reads what the socket holds now, without blocking, into frames().
  void read_available();

  // Complete frames received and not yet taken, oldest first.
  bool has_frame() const { return !frames_.empty(); }
  std::string take_frame();

  // Queues `payload` as one frame. If the client has not taken the previous frame yet, that one
  // is replaced (newest wins) and false is returned.
  bool send(std::string_view payload);

  // A frame is waiting behind the one being written.
  bool has_pending_frame() const { return !pending_.empty(); }

  // Drops the client: one log line (a warning unless `orderly`), socket closed.
  void close(std::string_view reason, bool orderly = false);
  bool open() const { return open_; }
  const std::string& label() const { return label_; }
  std::uint64_t skipped_frames() const { return skipped_frames_; }

  // Half a frame that never completes, or a client that stopped reading: dropped.
  void check_timeouts(Clock::time_point now);

 private:
  void arm_read();
  void start_write(std::string framed);

  boost::asio::ip::tcp::socket socket_;
  std::string label_;
  NetworkSettings limits_;
  protocol::FrameDecoder decoder_;
  std::deque<std::string> frames_;
  std::size_t queued_bytes_ = 0;
  bool read_armed_ = false;
  std::optional<Clock::time_point> partial_since_;
  std::string in_flight_;
  std::string pending_;
  bool writing_ = false;
  Clock::time_point write_started_{};
  std::uint64_t skipped_frames_ = 0;
  bool open_ = true;
  std::array<char, 64 * 1024> buffer_{};
};

}  // namespace gaitforge::server
