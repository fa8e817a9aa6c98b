// A monitor-port client that sends trainer commands and never reads, as the optimisation agents
// of other teams' base codes do: it keeps its connection, every command acts, its send queue
// stays under the cap, and once it reads it gets a full frame before any delta (ARCHITECTURE.md,
// "Leniency as rcssserver3d, limits against abuse").
#include <cmath>
#include <string>
#include <utility>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "gaitforge/protocol/monitor.hpp"
#include "gaitforge/protocol/percept.hpp"
#include "tcp_client.hpp"

namespace gaitforge::server::testing {
namespace {

constexpr double kStallLimitS = 0.5;
// Small enough that the kernel's buffers fill in a few hundred frames.
constexpr int kTrainerReceiveBufferBytes = 4096;
constexpr double kMonitorStepS = 0.04;

Settings stall_settings(bool sync) {
  Settings settings = test_settings(sync);
  settings.timing.realtime = !sync;
  settings.network.send_stall_timeout_s = kStallLimitS;
  settings.network.partial_frame_timeout_s = kStallLimitS;
  return settings;
}

// The agent: answers every percept with (syn) and reports the left score of its GS.
struct ScoreWatchingAgent {
  explicit ScoreWatchingAgent(std::uint16_t port) : client(port) {
    client.send_frame("(scene rsg/agent/nao/nao.rsg)");
  }
  // The next percept's left score; nullopt when no percept came.
  std::optional<int> step() {
    auto frame = client.receive(3000ms);
    if (!frame) return std::nullopt;
    client.send_frame(std::exchange(init, "") + "(syn)");
    auto percept = protocol::parse_percept(*frame);
    if (!percept.ok() || !percept->game_state) return -1;
    return percept->game_state->score_left.value_or(-1);
  }
  TcpClient client;
  std::string init = "(init (unum 1)(teamname Optimisers))";
};

// Runs the trainer session: score commands one after another (each with a (reqfullstate), as
// RoboViz sends on kick-offs, so that full frames fill the buffers quickly), each waited for in
// the agent's percepts, until the trainer's queue has been at its cap for several stall limits.
void run_never_reading_trainer(bool sync) {
  RunningServer server(stall_settings(sync));
  TcpClient trainer(server.monitor_port(), kTrainerReceiveBufferBytes);
  ScoreWatchingAgent agent(server.agent_port());
  trainer.send_frame("(playMode PlayOn)");

  // In sync mode a command written before the agent's (syn) shows in the second percept after,
  // now and then (loopback under load) one cycle later; in real time within a few cycles.
  const int max_percepts_per_command = sync ? 3 : 25;
  int sent = 0;
  int applied = 0;
  int percepts_waited = 0;
  std::optional<std::chrono::steady_clock::time_point> capped_since;
  const auto give_up = std::chrono::steady_clock::now() + 60s;
  const auto stalled_long_enough = [&] {
    return capped_since && std::chrono::steady_clock::now() - *capped_since > 6 * std::chrono::duration<double>(kStallLimitS);
  };
  while (!stalled_long_enough()) {
    ASSERT_LT(std::chrono::steady_clock::now(), give_up) << "the trainer's queue never reached its cap";
    const std::optional<int> score = agent.step();
    ASSERT_TRUE(score.has_value()) << "the agent got no percept after " << applied << " commands";
    if (*score == sent) {
      if (sent > 0) ++applied;
      ++sent;
      trainer.send_frame(fmt::format("(score (left {})(right 0))(reqfullstate)", sent));
      percepts_waited = 0;
    } else {
      ASSERT_LT(++percepts_waited, max_percepts_per_command) << "command " << sent << " did not take effect";
    }
    if (!capped_since && server.stats().monitor_frames_skipped.load() > 0) capped_since = std::chrono::steady_clock::now();
  }
  EXPECT_EQ(applied, sent - 1);  // the last one is still on its way
  EXPECT_GT(applied, 20);
  EXPECT_EQ(server.stats().monitor_connections.load(), 1);
  EXPECT_EQ(server.stats().dropped_clients.load(), 0);
  EXPECT_GT(server.stats().monitor_frames_skipped.load(), 0);
  EXPECT_LE(server.stats().peak_monitor_queue_bytes.load(), static_cast<std::int64_t>(kMonitorSendQueueCapBytes));

  // Now it reads: the stream it gets is the frames queued before the cap, in order, then, after
  // the frames it skipped (a jump in game time), a full frame before any delta.
  protocol::MonitorScene scene;
  std::optional<double> previous_time_s;
  bool resynchronised = false;
  for (int cycle = 0; cycle < 5000 && !resynchronised; ++cycle) {
    ASSERT_TRUE(agent.step().has_value());
    while (auto payload = trainer.receive(cycle % 2 == 0 ? 0ms : 20ms)) {
      auto frame = protocol::parse_monitor_frame(*payload);
      ASSERT_TRUE(frame.ok()) << payload->substr(0, 200);
      ASSERT_TRUE(frame->state.time_s.has_value());
      const double time_s = *frame->state.time_s;
      const bool after_a_gap = previous_time_s && time_s - *previous_time_s > kMonitorStepS * 1.5;
      if (after_a_gap) {
        ASSERT_EQ(frame->kind, protocol::MonitorFrameKind::full)
            << "a delta after skipped frames, at game time " << time_s << " after " << *previous_time_s;
        resynchronised = true;
      }
      ASSERT_TRUE(scene.apply(*frame).ok()) << "at game time " << time_s;
      previous_time_s = time_s;
    }
  }
  EXPECT_TRUE(resynchronised);
  EXPECT_EQ(scene.state().score_left, sent);
  EXPECT_EQ(server.stats().dropped_clients.load(), 0);
}

TEST(ServerTrainerClients, ATrainerThatNeverReadsKeepsItsConnectionAndItsCommandsInRealTime) {
  run_never_reading_trainer(false);
}

TEST(ServerTrainerClients, ATrainerThatNeverReadsKeepsItsConnectionAndItsCommandsInSyncMode) {
  run_never_reading_trainer(true);
}

}  // namespace
}  // namespace gaitforge::server::testing
