#include "shared_state.hpp"

#include "websocket_session.hpp"

namespace gaitforge::view {

void SharedState::join(WebsocketSession* session) {
  sessions_.insert(session);
  ++stats_.sessions_opened;
}

void SharedState::leave(WebsocketSession* session) { sessions_.erase(session); }

void SharedState::publish(MessageKind kind, Payload payload) {
  latest_[static_cast<std::size_t>(kind)] = payload;
  for (WebsocketSession* session : sessions_) session->send(kind, payload);
}

void SharedState::command(std::string_view text) {
  ++stats_.commands;
  if (on_command_) on_command_(text);
}

}  // namespace gaitforge::view
