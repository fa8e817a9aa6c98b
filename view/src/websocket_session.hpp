// One browser tab's WebSocket: messages out under the newest-only rule of SharedState, command
// texts in.
#pragma once

#include <array>
#include <memory>

#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include "shared_state.hpp"

namespace gaitforge::view {

class WebsocketSession : public std::enable_shared_from_this<WebsocketSession> {
 public:
  WebsocketSession(boost::beast::tcp_stream&& stream, SharedState& state);
  ~WebsocketSession();

  // Completes the upgrade that `request` asked for, then sends the latest messages.
  void run(boost::beast::http::request<boost::beast::http::string_body> request);

  // Writes now if idle, else keeps `payload` as the waiting message of its kind (replacing an
  // older one, which is then skipped).
  void send(MessageKind kind, const Payload& payload);

 private:
  void on_accept(boost::beast::error_code error);
  void read_next();
  void on_read(boost::beast::error_code error, std::size_t bytes);
  void write_next();
  void on_write(boost::beast::error_code error, std::size_t bytes);

  boost::beast::websocket::stream<boost::beast::tcp_stream> socket_;
  boost::beast::flat_buffer incoming_;
  SharedState& state_;
  std::array<Payload, kMessageKinds> waiting_;
  Payload in_flight_;
  bool joined_ = false;
};

}  // namespace gaitforge::view
