// Agent-sync mode is deterministic by contract: the same seed and the same agent give the same
// bytes, trainer commands included, and the same bytes as the commit that set the fixed hashes.
#include <cmath>
#include <future>
#include <thread>

#include <gtest/gtest.h>

#include "fnv1a.hpp"
#include "tcp_client.hpp"

namespace gaitforge::server::testing {
namespace {

struct TrialBytes {
  std::vector<std::string> percepts;
  std::vector<std::string> monitor_frames;
};

// One scripted trial on `server`: handshake, beam, then at percept 10 the trainer places robot
// and ball and starts play (written before that cycle's syn), then a periodic leg motion, for
// `cycles` cycles. Returns every percept and monitor frame received; the monitor is read on its
// own thread all along, so its frames never wait in a full socket buffer.
TrialBytes run_trial_on(RunningServer& server, int cycles = 120) {
  TrialBytes trial;
  // The monitor's first full frame comes before the agent connects, so both runs see one order.
  TcpClient monitor(server.monitor_port());
  auto first_monitor_frame = monitor.receive();
  if (!first_monitor_frame) ADD_FAILURE() << "no full frame on monitor connect";
  else trial.monitor_frames.push_back(*first_monitor_frame);
  std::atomic<bool> agent_done = false;
  std::thread monitor_reader([&] {
    // After the agent's last percept the server's frames of that cycle are already sent.
    while (true) {
      auto frame = monitor.receive(300ms);
      if (frame) trial.monitor_frames.push_back(*frame);
      else if (agent_done) break;
    }
  });
  TcpClient agent(server.agent_port());
  agent.send_frame("(scene rsg/agent/nao/nao_hetero.rsg 0)(syn)");
  for (int i = 0; i <= cycles; ++i) {
    auto percept = agent.receive();
    if (!percept) break;
    trial.percepts.push_back(*percept);
    if (i == cycles) break;  // the last cycle's percept and monitor frame are out: no further step
    std::string reply;
    if (i == 0) reply = "(init (unum 1)(teamname det))";
    if (i == 1) reply = "(beam -3 0 0)";
    if (i == 10) {
      monitor.send_frame("(agent (team Left)(unum 1)(move -13 0 0.4 -90))(playMode PlayOn)(ball (pos 2 0 0.042))");
    }
    const double phase = 2.0 * M_PI * i / 25.0;
    reply += "(lle3 " + std::to_string(2.0 * std::sin(phase)) + ")(rle3 " + std::to_string(-2.0 * std::sin(phase)) +
             ")(lle4 " + std::to_string(1.5 * std::cos(phase)) + ")";
    agent.send_frame(reply + "(syn)");
  }
  agent_done = true;
  monitor_reader.join();
  return trial;
}

TrialBytes run_trial(std::uint64_t seed) {
  Settings settings = test_settings();
  settings.seed = seed;
  RunningServer server(settings);
  return run_trial_on(server);
}

// What gaitforge-trial asks of a kept server: a fresh match with `seed`, waited for.
void start_new_trial(RunningServer& server, std::uint64_t seed) {
  std::promise<void> ready;
  server.server().new_trial(seed, [&ready] { ready.set_value(); });
  ASSERT_EQ(ready.get_future().wait_for(5s), std::future_status::ready);
}

std::uint64_t hash_of(const std::vector<std::string>& frames) {
  std::uint64_t hash = gaitforge::testing::kFnv1aOffset;
  for (const auto& frame : frames) {
    const auto size = static_cast<std::uint32_t>(frame.size());  // frame boundaries count too
    hash = gaitforge::testing::fnv1a(&size, sizeof size, hash);
    hash = gaitforge::testing::fnv1a(frame, hash);
  }
  return hash;
}

TEST(ServerDeterminism, TheSameSeedGivesTheSameBytes) {
  const auto first = run_trial(7);
  const auto second = run_trial(7);
  ASSERT_EQ(first.percepts.size(), 121u);
  ASSERT_EQ(first.percepts, second.percepts);
  ASSERT_GE(first.monitor_frames.size(), 60u);
  ASSERT_EQ(first.monitor_frames.size(), second.monitor_frames.size());
  for (std::size_t i = 0; i < first.monitor_frames.size(); ++i)
    ASSERT_EQ(first.monitor_frames[i], second.monitor_frames[i]) << "monitor frame " << i;
  // The trainer's move took effect: PlayOn shows in the percepts.
  bool play_on = false;
  for (const auto& frame : first.percepts) play_on = play_on || frame.find("(pm PlayOn)") != std::string::npos;
  EXPECT_TRUE(play_on);
}

TEST(ServerDeterminism, AnotherSeedGivesOtherNoise) {
  const auto first = run_trial(7);
  const auto other = run_trial(8);
  ASSERT_FALSE(first.percepts.empty());
  EXPECT_NE(first.percepts, other.percepts);
}

// The fixed-value guard: the trial's percept and monitor bytes hash to what they hashed when the
// constants were set (frame lengths included). A commit that changes a trajectory or a byte of
// either stream on purpose sets the printed values here and says why in its message
// (tests/README.md). Floating point is reproducible for one machine type, compiler and ODE build:
// the values hold for x86-64 (SSE2, no FMA contraction), Debian 12's GCC and its
// double-precision libode8 0.16.2, at any optimisation level (the ASan build is -O0).
constexpr std::uint64_t kPerceptHash = 0xce9bdcf83dafdd34ull;
constexpr std::uint64_t kMonitorHash = 0x340b3f576f273388ull;

TEST(ServerDeterminism, TheTrialHashesToTheFixedValues) {
  const auto trial = run_trial(7);
  ASSERT_EQ(trial.percepts.size(), 121u);
  const std::uint64_t percepts = hash_of(trial.percepts);
  const std::uint64_t monitor = hash_of(trial.monitor_frames);
  EXPECT_EQ(percepts, kPerceptHash) << "the percepts changed: their hash is now "
                                    << gaitforge::testing::hash_literal(percepts);
  EXPECT_EQ(monitor, kMonitorHash) << "the monitor stream changed (" << trial.monitor_frames.size()
                                   << " frames): its hash is now " << gaitforge::testing::hash_literal(monitor);
}

// A kept server's next trial is a fresh server's, byte for byte: after a trial with another
// seed, one cut off with its agent and monitor still connected, and one run to its end.
TEST(ServerDeterminism, ANewTrialOnAKeptServerGivesAFreshServersBytes) {
  Settings settings = test_settings();
  settings.seed = 8;
  RunningServer server(settings);
  const auto other = run_trial_on(server);
  ASSERT_EQ(other.percepts.size(), 121u);
  start_new_trial(server, 7);
  {
    // Left connected: the next new_trial drops them.
    TcpClient monitor(server.monitor_port());
    ASSERT_TRUE(monitor.receive());
    TcpClient agent(server.agent_port());
    agent.send_frame("(scene rsg/agent/nao/nao_hetero.rsg 0)(syn)");
    ASSERT_TRUE(agent.receive());
    agent.send_frame("(init (unum 1)(teamname det))(syn)");
    ASSERT_TRUE(agent.receive());
    agent.send_frame("(beam -3 0 0)(lle3 3)(syn)");
    ASSERT_TRUE(agent.receive());
    start_new_trial(server, 7);
  }
  for (int round = 0; round < 2; ++round) {
    if (round > 0) start_new_trial(server, 7);
    const auto trial = run_trial_on(server);
    ASSERT_EQ(trial.percepts.size(), 121u);
    EXPECT_EQ(hash_of(trial.percepts), kPerceptHash) << "round " << round;
    EXPECT_EQ(hash_of(trial.monitor_frames), kMonitorHash) << "round " << round << ", " << trial.monitor_frames.size()
                                                           << " frames";
  }
}

}  // namespace
}  // namespace gaitforge::server::testing
