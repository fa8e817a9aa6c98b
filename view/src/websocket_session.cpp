#include "websocket_session.hpp"

#include <spdlog/spdlog.h>

namespace gaitforge::view {

namespace beast = boost::beast;
namespace websocket = beast::websocket;

namespace {
// Commands are a word and a number ("seek 1200"); anything longer is not from our page.
constexpr std::size_t kMaxCommandBytes = 256;
// The kernel's share of a tab that stops reading (doubled by the kernel): a few scene messages
// of a 22-robot game, then frames are skipped here.
constexpr int kSendBufferBytes = 64 * 1024;
}  // namespace

WebsocketSession::WebsocketSession(beast::tcp_stream&& stream, SharedState& state)
    : socket_(std::move(stream)), state_(state) {}

WebsocketSession::~WebsocketSession() {
  if (joined_) state_.leave(this);
}

void WebsocketSession::run(beast::http::request<beast::http::string_body> request) {
  beast::get_lowest_layer(socket_).expires_never();  // the websocket stream keeps its own timeouts
  boost::system::error_code ignored;
  beast::get_lowest_layer(socket_).socket().set_option(boost::asio::socket_base::send_buffer_size(kSendBufferBytes),
                                                       ignored);
  auto timeouts = websocket::stream_base::timeout::suggested(beast::role_type::server);
  timeouts.keep_alive_pings = true;  // a tab that only watches sends nothing but pongs
  socket_.set_option(timeouts);
  socket_.set_option(websocket::stream_base::decorator(
      [](websocket::response_type& response) { response.set(beast::http::field::server, "gaitforge-view"); }));
  socket_.read_message_max(kMaxCommandBytes);
  socket_.text(true);
  socket_.async_accept(request, beast::bind_front_handler(&WebsocketSession::on_accept, shared_from_this()));
}

void WebsocketSession::on_accept(beast::error_code error) {
  if (error) return;
  state_.join(this);
  joined_ = true;
  for (std::size_t kind = 0; kind < kMessageKinds; ++kind) {
    if (const Payload& latest = state_.latest(static_cast<MessageKind>(kind))) send(static_cast<MessageKind>(kind), latest);
  }
  read_next();
}

void WebsocketSession::read_next() {
  socket_.async_read(incoming_, beast::bind_front_handler(&WebsocketSession::on_read, shared_from_this()));
}

void WebsocketSession::on_read(beast::error_code error, std::size_t) {
  if (error) return;  // closed, or a message over the limit: the tab is gone
  const std::string text = beast::buffers_to_string(incoming_.data());
  incoming_.consume(incoming_.size());
  state_.command(text);
  read_next();
}

void WebsocketSession::send(MessageKind kind, const Payload& payload) {
  Payload& slot = waiting_[static_cast<std::size_t>(kind)];
  if (slot) ++state_.stats().skipped_messages;
  slot = payload;
  if (!in_flight_) write_next();
}

void WebsocketSession::write_next() {
  for (Payload& slot : waiting_) {  // in kind order: hello before status before scene
    if (!slot) continue;
    in_flight_ = std::move(slot);
    slot.reset();
    socket_.async_write(boost::asio::buffer(*in_flight_),
                        beast::bind_front_handler(&WebsocketSession::on_write, shared_from_this()));
    return;
  }
}

void WebsocketSession::on_write(beast::error_code error, std::size_t bytes) {
  in_flight_.reset();
  if (error) return;
  ++state_.stats().sent_messages;
  state_.stats().sent_bytes += static_cast<std::int64_t>(bytes);
  write_next();
}

}  // namespace gaitforge::view
