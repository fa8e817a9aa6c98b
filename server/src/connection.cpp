#include "connection.hpp"

#include <boost/asio/error.hpp>
#include <boost/asio/post.hpp>
#include <spdlog/spdlog.h>

namespace gaitforge::server {
namespace {

// Stop reading from a client whose unprocessed frames pass this (TCP then holds it back).
constexpr std::size_t kMaxUnprocessedBytes = 4u << 20;

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

}  // namespace

Connection::Connection(boost::asio::ip::tcp::socket socket, std::string label, const NetworkSettings& limits,
                       SlowReader policy, int send_buffer_bytes, std::size_t queue_cap_bytes)
    : socket_(std::move(socket)),
      label_(std::move(label)),
      limits_(limits),
      policy_(policy),
      queue_cap_bytes_(queue_cap_bytes),
      decoder_(limits.max_frame_bytes) {
  boost::system::error_code ignored;
  socket_.non_blocking(true, ignored);
  socket_.set_option(boost::asio::ip::tcp::no_delay(true), ignored);
  socket_.set_option(boost::asio::socket_base::send_buffer_size(send_buffer_bytes), ignored);
}

void Connection::start() { arm_read(); }

void Connection::when_ready(boost::asio::ip::tcp::socket::wait_type what, bool Connection::*armed,
                            void (Connection::*then)()) {
  if (!open_ || this->*armed) return;
  this->*armed = true;
  socket_.async_wait(what, [self = shared_from_this(), armed, then](const boost::system::error_code& error) {
    (*self).*armed = false;
    if (error || !self->open_) return;
    ((*self).*then)();
  });
}

void Connection::arm_read() {
  if (!open_ || read_armed_ || unprocessed_bytes_ > kMaxUnprocessedBytes) return;
  read_armed_ = true;
  // A read, not a wait for readability: Asio re-arms every wait with an epoll_ctl, while a read
  // starts with a recv (the one that used to end each read loop with EAGAIN) and only then waits.
  socket_.async_read_some(boost::asio::buffer(buffer_),
                          [self = shared_from_this()](const boost::system::error_code& error, std::size_t n) {
                            self->read_armed_ = false;
                            if (error == boost::asio::error::operation_aborted || !self->open_) return;
                            if (self->take(n, error)) self->arm_read();
                          });
}

void Connection::read_available() {
  while (open_ && unprocessed_bytes_ <= kMaxUnprocessedBytes) {
    boost::system::error_code error;
    const std::size_t n = socket_.read_some(boost::asio::buffer(buffer_), error);
    if (error == boost::asio::error::would_block || error == boost::asio::error::try_again) return;
    if (!take(n, error)) return;
  }
}

bool Connection::take(std::size_t n, const boost::system::error_code& error) {
  if (error) {
    if (decoder_.buffered_bytes() > 0) {
      close(fmt::format("vanished in the middle of a frame ({} bytes of it received)", decoder_.buffered_bytes()));
    } else {
      // A peer that closes with our data unread resets the connection: still an ordinary exit.
      const bool orderly = error == boost::asio::error::eof || error == boost::asio::error::connection_reset;
      close(orderly ? "disconnected" : "connection lost: " + error.message(), orderly);
    }
    return false;
  }
  decoder_.feed(std::string_view(buffer_.data(), n));
  while (auto frame = decoder_.next()) {
    frames_.emplace_back(*frame);
    unprocessed_bytes_ += frame->size();
  }
  if (decoder_.failed()) {
    close(fmt::format("{} (limit {} bytes) at stream byte {}", decoder_.error().message(),
                      decoder_.max_frame_bytes(), *decoder_.error().offset()));
    return false;
  }
  if (decoder_.buffered_bytes() == 0) {
    partial_since_.reset();
  } else if (!partial_since_) {
    partial_since_ = Clock::now();
  }
  return true;
}

std::string Connection::take_frame() {
  std::string frame = std::move(frames_.front());
  frames_.pop_front();
  const bool was_over_limit = unprocessed_bytes_ > kMaxUnprocessedBytes;
  unprocessed_bytes_ -= frame.size();
  // Reading stopped above the limit starts again from the io_context: a read armed here could
  // complete at once, its bytes waiting in the buffer for a handler while read_available()
  // reads the bytes after them.
  if (was_over_limit && unprocessed_bytes_ <= kMaxUnprocessedBytes) {
    boost::asio::post(socket_.get_executor(), [self = shared_from_this()] { self->arm_read(); });
  }
  return frame;
}

bool Connection::send(std::string_view payload) {
  if (!open_) return true;
  std::string framed;
  framed.reserve(payload.size() + 4);
  protocol::append_frame(payload, framed);
  bool skipped = false;
  if (policy_ == SlowReader::newest_wins && outgoing_.size() >= 2) {
    queued_send_bytes_ -= outgoing_.back().size();
    outgoing_.pop_back();
    skipped = true;
  } else if (policy_ == SlowReader::skip_when_full && !outgoing_.empty() &&
             queued_send_bytes_ + framed.size() > queue_cap_bytes_) {
    ++skipped_frames_;
    return false;
  }
  if (skipped) ++skipped_frames_;
  if (outgoing_.empty()) last_send_progress_ = Clock::now();
  queued_send_bytes_ += framed.size();
  outgoing_.push_back(std::move(framed));
  if (!write_armed_) flush();
  return !skipped;
}

void Connection::flush() {
  while (open_ && !outgoing_.empty()) {
    const std::string& front = outgoing_.front();
    boost::system::error_code error;
    const std::size_t n =
        socket_.write_some(boost::asio::buffer(front.data() + front_written_, front.size() - front_written_), error);
    if (error == boost::asio::error::would_block || error == boost::asio::error::try_again) {
      when_ready(boost::asio::ip::tcp::socket::wait_write, &Connection::write_armed_, &Connection::flush);
      return;
    }
    if (error) {
      close("send failed: " + error.message());
      return;
    }
    front_written_ += n;
    queued_send_bytes_ -= n;
    last_send_progress_ = Clock::now();
    if (front_written_ == front.size()) {
      outgoing_.pop_front();
      front_written_ = 0;
    }
  }
}


void Connection::check_timeouts(Clock::time_point now) {
  if (!open_) return;
  if (partial_since_ && seconds(now - *partial_since_) > limits_.partial_frame_timeout_s) {
    close(fmt::format("sent {} bytes of a frame and then nothing for {} s", decoder_.buffered_bytes(),
                      limits_.partial_frame_timeout_s));
  } else if (policy_ == SlowReader::newest_wins && !outgoing_.empty() &&
             seconds(now - last_send_progress_) > limits_.send_stall_timeout_s) {
    close(fmt::format("stopped reading: its send queue did not move for {} s, {} frames skipped",
                      limits_.send_stall_timeout_s, skipped_frames_));
  }
}

void Connection::close(std::string_view reason, bool orderly) {
  if (!open_) return;
  open_ = false;
  if (orderly) {
    spdlog::info("{}: {}", label_, reason);
  } else {
    spdlog::warn("{}: dropped: {}", label_, reason);
  }
  boost::system::error_code ignored;
  socket_.shutdown(boost::asio::ip::tcp::socket::shutdown_both, ignored);
  socket_.close(ignored);
  frames_.clear();
  unprocessed_bytes_ = 0;
  outgoing_.clear();
  front_written_ = 0;
  queued_send_bytes_ = 0;
}

}  // namespace gaitforge::server
