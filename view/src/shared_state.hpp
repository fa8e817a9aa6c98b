// What every browser tab shares: the latest message of each kind, one immutable payload per
// message handed to all sessions, and the commands tabs send back.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_set>

#include "gaitforge/view/viewer.hpp"

namespace gaitforge::view {

class WebsocketSession;

// A session sends at most one message of each kind at a time and keeps only the newest waiting
// one per kind, so a slow tab skips frames instead of queueing them: its memory is bounded by
// the kinds, whatever the frame rate.
enum class MessageKind : std::uint8_t {
  hello,    // the robot model, once per tab
  overlay,  // the trial's trace and fitness, the run's generations
  status,   // source connected or not, log player state
  scene,    // one frame of the scene
};
inline constexpr std::size_t kMessageKinds = 4;

using Payload = std::shared_ptr<const std::string>;


class SharedState {
 public:
  void join(WebsocketSession* session);
  void leave(WebsocketSession* session);
  std::size_t sessions() const { return sessions_.size(); }

  // Stores the payload as the latest of its kind and hands it to every session.
  void publish(MessageKind kind, Payload payload);
  // The latest of a kind (null before the first), for a session that just opened.
  const Payload& latest(MessageKind kind) const { return latest_[static_cast<std::size_t>(kind)]; }

  // A command text from a tab ("play", "seek 120", ...), handed to the source.
  void set_command_handler(std::function<void(std::string_view)> handler) { on_command_ = std::move(handler); }
  void command(std::string_view text);

  ViewerStats& stats() { return stats_; }
  const ViewerStats& stats() const { return stats_; }

 private:
  std::unordered_set<WebsocketSession*> sessions_;
  std::array<Payload, kMessageKinds> latest_;
  std::function<void(std::string_view)> on_command_;
  ViewerStats stats_;
};

}  // namespace gaitforge::view
