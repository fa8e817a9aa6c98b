// The live source: a monitor-port connection to a SimSpark server, read all the time (an unread
// monitor socket stalls a sync-mode rcssserver3d), frames applied to one MonitorScene, a scene
// message published at most every 40 ms while tabs are open. A lost server is reported to the
// page and reconnected.
#pragma once

#include <array>
#include <string>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>

#include "gaitforge/protocol/framing.hpp"
#include "gaitforge/protocol/monitor.hpp"
#include "gaitforge/view/page_messages.hpp"
#include "shared_state.hpp"

namespace gaitforge::view {

class LiveSource {
 public:
  LiveSource(boost::asio::io_context& io, SharedState& state, std::string host, std::uint16_t port, double reconnect_s);
  void start();
  void stop();

 private:
  void connect();
  void on_connect(boost::system::error_code error);
  void read_next();
  void on_read(boost::system::error_code error, std::size_t bytes);
  void lost(const std::string& why);
  void request_full_state();
  void tick();
  void publish_status();

  SharedState& state_;
  std::string host_;
  std::uint16_t port_;
  double reconnect_s_;
  boost::asio::ip::tcp::resolver resolver_;
  boost::asio::ip::tcp::socket socket_;
  boost::asio::steady_timer retry_;
  boost::asio::steady_timer tick_;
  std::array<char, 64 * 1024> buffer_{};
  protocol::FrameDecoder decoder_;
  protocol::MonitorScene scene_;
  SourceStatus status_;
  std::string request_;  // (reqfullstate) being written
  bool changed_ = false;
  bool stopped_ = false;
  std::int64_t frames_ = 0;
};

}  // namespace gaitforge::view
