#include "live_source.hpp"

#include <chrono>

#include <boost/asio/connect.hpp>
#include <boost/asio/write.hpp>
#include <spdlog/spdlog.h>

namespace gaitforge::view {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;

namespace {
constexpr auto kPublishPeriod = std::chrono::milliseconds(40);  // 25 Hz, the monitor rate
}  // namespace

LiveSource::LiveSource(asio::io_context& io, SharedState& state, std::string host, std::uint16_t port,
                       double reconnect_s)
    : state_(state),
      host_(std::move(host)),
      port_(port),
      reconnect_s_(reconnect_s),
      resolver_(io),
      socket_(io),
      retry_(io),
      tick_(io) {
  status_.live = true;
  status_.source = host_ + ":" + std::to_string(port_);
}

void LiveSource::start() {
  status_.message = "connecting to " + status_.source;
  publish_status();
  connect();
  tick();
}

void LiveSource::stop() {
  stopped_ = true;
  boost::system::error_code ignored;
  socket_.close(ignored);
  resolver_.cancel();
  retry_.cancel();
  tick_.cancel();
}

void LiveSource::connect() {
  resolver_.async_resolve(host_, std::to_string(port_), [this](boost::system::error_code error, tcp::resolver::results_type results) {
    if (stopped_) return;
    if (error) {
      lost("cannot resolve " + host_ + ": " + error.message());
      return;
    }
    asio::async_connect(socket_, results,
                        [this](boost::system::error_code e, const tcp::endpoint&) { on_connect(e); });
  });
}

void LiveSource::on_connect(boost::system::error_code error) {
  if (stopped_) return;
  if (error) {
    lost("cannot connect to " + status_.source + ": " + error.message());
    return;
  }
  ++state_.stats().connections;
  decoder_ = protocol::FrameDecoder();
  scene_ = protocol::MonitorScene();  // the server sends a full frame on connect
  status_.connected = true;
  status_.message = "connected to " + status_.source;
  spdlog::info("{}", status_.message);
  publish_status();
  read_next();
}

void LiveSource::read_next() {
  socket_.async_read_some(asio::buffer(buffer_), [this](boost::system::error_code error, std::size_t bytes) {
    on_read(error, bytes);
  });
}

void LiveSource::on_read(boost::system::error_code error, std::size_t bytes) {
  if (stopped_) return;
  if (error) {
    lost(error == asio::error::eof ? "the server closed the connection" : "connection lost: " + error.message());
    return;
  }
  decoder_.feed(std::string_view(buffer_.data(), bytes));
  while (auto payload = decoder_.next()) {
    auto frame = protocol::parse_monitor_frame(*payload);
    if (!frame.ok()) {
      spdlog::warn("monitor frame {}: {} at byte {}; frame skipped", frames_ + 1, frame.error().message(),
                   *frame.error().offset());
      request_full_state();
      continue;
    }
    if (const Status applied = scene_.apply(*frame); !applied.ok()) {
      // A delta that does not fit the tree: ask for a full state, as RoboViz does on kick-off.
      spdlog::warn("monitor frame {}: {} (node {}); asking for a full state", frames_ + 1, applied.error().message(),
                   *applied.error().offset());
      request_full_state();
      continue;
    }
    ++frames_;
    ++state_.stats().source_frames;
    changed_ = true;
  }
  if (decoder_.failed()) {
    lost("the server sent a frame over the size limit");
    return;
  }
  read_next();
}

void LiveSource::request_full_state() {
  if (!request_.empty()) return;  // one request in flight is enough
  request_.clear();
  protocol::append_frame("(reqfullstate)", request_);
  asio::async_write(socket_, asio::buffer(request_), [this](boost::system::error_code, std::size_t) { request_.clear(); });
}

void LiveSource::lost(const std::string& why) {
  boost::system::error_code ignored;
  socket_.close(ignored);
  request_.clear();
  const bool was_connected = status_.connected;
  status_.connected = false;
  status_.message = why + "; reconnecting every " + fmt::format("{:g}", reconnect_s_) + " s";
  if (was_connected || state_.stats().connections == 0) spdlog::warn("{}", status_.message);
  publish_status();
  retry_.expires_after(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(reconnect_s_)));
  retry_.async_wait([this](boost::system::error_code error) {
    if (!error && !stopped_) connect();
  });
}

void LiveSource::tick() {
  if (changed_ && state_.sessions() > 0 && scene_.has_scene()) {
    ++state_.stats().published;
    state_.publish(MessageKind::scene, std::make_shared<const std::string>(scene_message(scene_, frames_, std::nullopt)));
    changed_ = false;
  }
  tick_.expires_after(kPublishPeriod);
  tick_.async_wait([this](boost::system::error_code error) {
    if (!error && !stopped_) tick();
  });
}

void LiveSource::publish_status() {
  state_.publish(MessageKind::status, std::make_shared<const std::string>(status_message(status_)));
}

}  // namespace gaitforge::view
