// Agent-sync mode is deterministic by contract: the same seed and the same agent give the same
// bytes, trainer commands included.
#include <cmath>

#include <gtest/gtest.h>

#include "tcp_client.hpp"

namespace gaitforge::server::testing {
namespace {

// One scripted trial: handshake, beam, then at percept 10 the trainer places robot and ball and
// starts play (written before that cycle's syn), then a periodic leg motion. Returns every
// percept and monitor frame received.
std::vector<std::string> run_trial(std::uint64_t seed) {
  Settings settings = test_settings();
  settings.seed = seed;
  RunningServer server(settings);
  std::vector<std::string> stream;
  // The monitor's first full frame comes before the agent connects, so both runs see one order.
  TcpClient monitor(server.monitor_port());
  auto first_monitor_frame = monitor.receive();
  if (!first_monitor_frame) ADD_FAILURE() << "no full frame on monitor connect";
  else stream.push_back(*first_monitor_frame);
  TcpClient agent(server.agent_port());
  agent.send_frame("(scene rsg/agent/nao/nao_hetero.rsg 0)(syn)");
  for (int i = 0; i < 120; ++i) {
    auto percept = agent.receive();
    if (!percept) break;
    stream.push_back(*percept);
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
  while (auto frame = monitor.receive(300ms)) stream.push_back(*frame);
  return stream;
}

TEST(ServerDeterminism, TheSameSeedGivesTheSameBytes) {
  const auto first = run_trial(7);
  const auto second = run_trial(7);
  ASSERT_GE(first.size(), 120u);
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) ASSERT_EQ(first[i], second[i]) << "frame " << i;
  // The trainer's move took effect: PlayOn shows in the percepts.
  bool play_on = false;
  for (const auto& frame : first) play_on = play_on || frame.find("(pm PlayOn)") != std::string::npos;
  EXPECT_TRUE(play_on);
}

TEST(ServerDeterminism, AnotherSeedGivesOtherNoise) {
  const auto first = run_trial(7);
  const auto other = run_trial(8);
  ASSERT_FALSE(first.empty());
  EXPECT_NE(first, other);
}

}  // namespace
}  // namespace gaitforge::server::testing
