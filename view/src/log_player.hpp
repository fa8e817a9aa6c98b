// The replay source: a monitor log played at a chosen speed, paused, stepped and sought by the
// tabs' commands ("play", "pause", "speed 2", "seek 120", "step -1"). One player for all tabs:
// every tab sees the same line, as every tab of a live game sees the same moment.
#pragma once

#include <string_view>

#include <boost/asio/steady_timer.hpp>

#include "gaitforge/protocol/monitor_log.hpp"
#include "gaitforge/view/page_messages.hpp"
#include "shared_state.hpp"

namespace gaitforge::view {

class LogPlayer {
 public:
  LogPlayer(boost::asio::io_context& io, SharedState& state, protocol::MonitorLogReader log);
  void start();
  void stop();
  void command(std::string_view text);
  // Replays `log` from its first line instead (a tab opened another generation of a run).
  void replace(protocol::MonitorLogReader log);

  // The simulated time between lines: the most common positive step of the game clock (0.2 s
  // for upstream's logger, 0.04 s for every-frame logs), 0.2 s when the clock never runs.
  static double estimate_step_s(const std::vector<protocol::MonitorLogLine>& lines);

 private:
  void tick();
  void go_to(std::size_t line);
  void publish_scene();
  void publish_status();

  SharedState& state_;
  protocol::MonitorLogReader log_;
  boost::asio::steady_timer tick_;
  protocol::MonitorScene scene_;
  void reset_status();

  SourceStatus status_;
  std::size_t line_ = 0;    // the line scene_ shows
  double pending_s_ = 0.0;  // simulated time played but not yet a whole line
  bool stopped_ = false;
  std::int64_t frames_ = 0;
};

}  // namespace gaitforge::view
