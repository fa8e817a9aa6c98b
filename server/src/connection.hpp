// One TCP client of either port: length-prefixed frames in (reassembled, size-limited), frames
// out under the port's slow-reader policy, and the limits that get a broken or hostile client
// dropped with one log line. Lives on the server's one io_context thread.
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

// What a client that reads slower than frames come gets.
enum class SlowReader {
  // Agents: one frame being written and one waiting, the newest replacing the waiting one; a
  // queue that does not move for send_stall_timeout_s drops the client.
  newest_wins,
  // Monitors: frames queue in order up to a fixed cap; a frame that does not fit is skipped and
  // the client is never dropped for not reading (trainer clients of other teams never read).
  skip_when_full,
};

class Connection : public std::enable_shared_from_this<Connection> {
 public:
  // `send_buffer_bytes` fixes the kernel's send buffer: with the queue cap it bounds the memory
  // a client that stops reading can hold. `queue_cap_bytes` is the skip_when_full cap.
  Connection(boost::asio::ip::tcp::socket socket, std::string label, const NetworkSettings& limits,
             SlowReader policy, int send_buffer_bytes, std::size_t queue_cap_bytes = 0);

  // Starts watching the socket for input.
  void start();

  // Reads what the socket holds now, without blocking, into frames().
  void read_available();

  // Complete frames received and not yet taken, oldest first.
  bool has_frame() const { return !frames_.empty(); }
  std::string take_frame();

  // Queues `payload` as one frame. False when a frame was skipped: under newest_wins the one
  // it replaced, under skip_when_full this one (an empty queue always takes a frame).
  bool send(std::string_view payload);

  // Bytes handed to send() that the kernel has not taken yet.
  std::size_t queued_send_bytes() const { return queued_send_bytes_; }

  // Drops the client: one log line (a warning unless `orderly`), socket closed.
  void close(std::string_view reason, bool orderly = false);
  bool open() const { return open_; }
  const std::string& label() const { return label_; }
  std::uint64_t skipped_frames() const { return skipped_frames_; }

  // Half a frame that never completes, or an agent that stopped reading: dropped.
  void check_timeouts(Clock::time_point now);

 private:
  // Runs `then` once the socket is ready for `what`, unless that wait is already on (`armed`).
  void when_ready(boost::asio::ip::tcp::socket::wait_type what, bool Connection::*armed, void (Connection::*then)());
  void arm_read();
  // Takes what a read returned (frames, or the end of the connection); false once closed.
  bool take(std::size_t n, const boost::system::error_code& error);
  void flush();

  boost::asio::ip::tcp::socket socket_;
  std::string label_;
  NetworkSettings limits_;
  SlowReader policy_;
  std::size_t queue_cap_bytes_;
  protocol::FrameDecoder decoder_;
  std::deque<std::string> frames_;
  std::size_t unprocessed_bytes_ = 0;
  bool read_armed_ = false;
  std::optional<Clock::time_point> partial_since_;
  std::deque<std::string> outgoing_;  // framed; the front is being written
  std::size_t front_written_ = 0;     // bytes of the front already taken by the kernel
  std::size_t queued_send_bytes_ = 0;
  bool write_armed_ = false;
  Clock::time_point last_send_progress_{};
  std::uint64_t skipped_frames_ = 0;
  bool open_ = true;
  std::array<char, 64 * 1024> buffer_{};
};

}  // namespace gaitforge::server
