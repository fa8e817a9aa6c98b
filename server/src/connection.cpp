#include "connection.hpp"

#include <boost/asio/error.hpp>
#include <boost/asio/write.hpp>
#include <spdlog/spdlog.h>

namespace gaitforge::server {
namespace {

// Stop reading from a client whose unprocessed frames pass this (TCP then holds it back).
constexpr std::size_t kMaxQueuedBytes = 4u << 20;

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

}  // namespace

Connection::Connection(boost::asio::ip::tcp::socket socket, std::string label, const NetworkSettings& limits,
                       int send_buffer_bytes)
    : socket_(std::move(socket)), label_(std::move(label)), limits_(limits), decoder_(limits.max_frame_bytes) {
  boost::system::error_code ignored;
  socket_.non_blocking(true, ignored);
  socket_.set_option(boost::asio::ip::tcp::no_delay(true), ignored);
  socket_.set_option(boost::asio::socket_base::send_buffer_size(send_buffer_bytes), ignored);
}

void Connection::start() { arm_read(); }

void Connection::arm_read() {
  if (!open_ || read_armed_ || queued_bytes_ > kMaxQueuedBytes) return;
  read_armed_ = true;
  socket_.async_wait(boost::asio::ip::tcp::socket::wait_read,
                     [self = shared_from_this()](const boost::system::error_code& error) {
                       self->read_armed_ = false;
                       if (error || !self->open_) return;
                       self->read_available();
                       self->arm_read();
                     });
}

void Connection::read_available() {
  while (open_ && queued_bytes_ <= kMaxQueuedBytes) {
    boost::system::error_code error;
    const std::size_t n = socket_.read_some(boost::asio::buffer(buffer_), error);
    if (error == boost::asio::error::would_block || error == boost::asio::error::try_again) return;
    if (error) {
      if (decoder_.buffered_bytes() > 0) {
        close(fmt::format("vanished in the middle of a frame ({} bytes of it received)", decoder_.buffered_bytes()));
      } else {
        // A peer that closes with our data unread resets the connection: still an ordinary exit.
        const bool orderly = error == boost::asio::error::eof || error == boost::asio::error::connection_reset;
        close(orderly ? "disconnected" : "connection lost: " + error.message(), orderly);
      }
      return;
    }
    decoder_.feed(std::string_view(buffer_.data(), n));
    while (auto frame = decoder_.next()) {
      frames_.emplace_back(*frame);
      queued_bytes_ += frame->size();
    }
    if (decoder_.failed()) {
      close(fmt::format("{} (limit {} bytes) at stream byte {}", decoder_.error().reason,
                        decoder_.max_frame_bytes(), decoder_.error().offset));
      return;
    }
    if (decoder_.buffered_bytes() == 0) {
      partial_since_.reset();
    } else if (!partial_since_) {
      partial_since_ = Clock::now();
    }
  }
}

std::string Connection::take_frame() {
  std::string frame = std::move(frames_.front());
  frames_.pop_front();
  queued_bytes_ -= frame.size();
  arm_read();
  return frame;
}

bool Connection::send(std::string_view payload) {
  if (!open_) return true;
  std::string framed;
  framed.reserve(payload.size() + 4);
  protocol::append_frame(payload, framed);
  if (writing_) {
    const bool replaced = !pending_.empty();
    if (replaced) ++skipped_frames_;
    pending_ = std::move(framed);
    return !replaced;
  }
  start_write(std::move(framed));
  return true;
}

void Connection::start_write(std::string framed) {
  in_flight_ = std::move(framed);
  writing_ = true;
  write_started_ = Clock::now();
  boost::asio::async_write(socket_, boost::asio::buffer(in_flight_),
                           [self = shared_from_this()](const boost::system::error_code& error, std::size_t) {
                             self->writing_ = false;
                             if (!self->open_) return;
                             if (error) {
                               self->close("send failed: " + error.message());
                               return;
                             }
                             if (!self->pending_.empty()) {
                               std::string next = std::move(self->pending_);
                               self->pending_.clear();
                               self->start_write(std::move(next));
                             }
                           });
}

void Connection::check_timeouts(Clock::time_point now) {
  if (!open_) return;
  if (partial_since_ && seconds(now - *partial_since_) > limits_.partial_frame_timeout_s) {
    close(fmt::format("sent {} bytes of a frame and then nothing for {} s", decoder_.buffered_bytes(),
                      limits_.partial_frame_timeout_s));
  } else if (writing_ && seconds(now - write_started_) > limits_.send_stall_timeout_s) {
    close(fmt::format("stopped reading: a frame waited {} s to be sent, {} frames skipped",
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
  queued_bytes_ = 0;
  pending_.clear();
}

}  // namespace gaitforge::server
