// The agent port over real TCP: handshakes, percepts, sync mode, two teams (PROTOCOL.md §3-§6).
#include <algorithm>
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "gaitforge/protocol/percept.hpp"
#include "gaitforge/server/config_file.hpp"
#include "tcp_client.hpp"

namespace gaitforge::server::testing {
namespace {

protocol::Percept parse(const std::string& frame) {
  auto parsed = protocol::parse_percept(frame);
  EXPECT_TRUE(parsed.ok()) << frame;
  return parsed.ok() ? *parsed : protocol::Percept{};
}

std::string receive_percept(TcpClient& client) {
  auto frame = client.receive();
  EXPECT_TRUE(frame.has_value()) << "no percept";
  return frame.value_or("");
}

// The UT Austin Villa base agent's order (PROTOCOL.md §3.1).
TEST(ServerAgentPort, UtAustinVillaHandshakeGetsItsNumberOnceInTheThirdPercept) {
  RunningServer server(test_settings());
  TcpClient agent(server.agent_port());
  agent.send_frame("(scene rsg/agent/nao/nao_hetero.rsg 0)(syn)");
  std::vector<protocol::Percept> percepts;
  for (int i = 0; i < 8; ++i) {
    percepts.push_back(parse(receive_percept(agent)));
    agent.send_frame(i == 0 ? "(init (unum 2)(teamname UTAustinVilla_Base))(syn)" : "(syn)");
  }
  const auto& first = percepts[0];
  ASSERT_TRUE(first.game_state.has_value());
  EXPECT_FALSE(first.game_state->unum.has_value());
  EXPECT_EQ(first.game_state->play_mode, "BeforeKickOff");
  EXPECT_TRUE(first.gyro.has_value());
  EXPECT_TRUE(first.acc.has_value());
  EXPECT_EQ(first.joints.size(), 22u);
  EXPECT_TRUE(first.vision.has_value());  // the first percept is a vision cycle
  for (std::size_t i = 0; i < percepts.size(); ++i) {
    const auto& gs = *percepts[i].game_state;
    if (i == 2) {
      EXPECT_EQ(gs.unum, 2);
      EXPECT_EQ(gs.team, "left");
    } else {
      EXPECT_FALSE(gs.unum.has_value()) << "percept " << i;
    }
  }
}

TEST(ServerAgentPort, NaiveInitInTheSceneFrameIsDroppedAndALaterInitWorks) {
  RunningServer server(test_settings());
  TcpClient agent(server.agent_port());
  agent.send_frame("(scene rsg/agent/nao/nao.rsg)(init (unum 1)(teamname naive))(syn)");
  for (int i = 0; i < 5; ++i) {
    EXPECT_FALSE(parse(receive_percept(agent)).game_state->unum.has_value());
    agent.send_frame(i == 4 ? "(init (unum 1)(teamname naive))(syn)" : "(syn)");
  }
  bool numbered = false;
  for (int i = 0; i < 4 && !numbered; ++i) {
    numbered = parse(receive_percept(agent)).game_state->unum == 1;
    agent.send_frame("(syn)");
  }
  EXPECT_TRUE(numbered);
}

TEST(ServerAgentPort, PerceptsEveryCycleSmallNeverRepeatedVisionEveryThird) {
  RunningServer server(test_settings());
  TcpClient agent(server.agent_port());
  agent.send_frame("(scene rsg/agent/nao/nao.rsg)");
  std::string previous;
  double previous_time = 0.0;
  for (int i = 0; i < 60; ++i) {
    const std::string frame = receive_percept(agent);
    EXPECT_LT(frame.size(), 16u * 1024u);
    EXPECT_NE(frame, previous);
    const protocol::Percept p = parse(frame);
    ASSERT_TRUE(p.time_s.has_value());
    if (i > 0) {
      EXPECT_NEAR(*p.time_s - previous_time, 0.02, 1e-9);
    }
    EXPECT_EQ(p.vision.has_value(), i % 3 == 0) << "percept " << i;
    // Wire format: predicates back to back, one space after the name, two decimals.
    EXPECT_EQ(frame.rfind("(time (now ", 0), 0u);
    EXPECT_NE(frame.find(")(GS ("), std::string::npos);
    EXPECT_EQ(frame.find('\n'), std::string::npos);
    previous = frame;
    previous_time = *p.time_s;
    agent.send_frame(i == 0 ? "(init (unum 1)(teamname t))(syn)" : "(lle4 -1)(syn)");
  }
}

TEST(ServerAgentPort, AVelocitySentInReplyToPerceptKShowsInPerceptKPlusTwo) {
  RunningServer server(test_settings());
  TcpClient agent(server.agent_port());
  agent.send_frame("(scene rsg/agent/nao/nao.rsg)");
  std::vector<double> neck;
  for (int i = 0; i < 12; ++i) {
    const protocol::Percept p = parse(receive_percept(agent));
    const auto joint = std::find_if(p.joints.begin(), p.joints.end(), [](const auto& j) { return j.name == "hj1"; });
    neck.push_back(joint->angle_deg);
    agent.send_frame(i == 5 ? "(he1 1)(syn)" : "(syn)");
  }
  EXPECT_NEAR(neck[6], neck[5], 0.02);
  EXPECT_NEAR(neck[7] - neck[6], 1.146, 0.05);  // 1 rad/s for 0.02 s
}

TEST(ServerAgentPort, SyncModeRunsExactlyOneCycleForEachSyn) {
  RunningServer server(test_settings());
  TcpClient agent(server.agent_port());
  agent.send_frame("(scene rsg/agent/nao/nao.rsg)");
  constexpr int kSyns = 25;
  int received = 0;
  for (int i = 0; i < kSyns; ++i) {
    receive_percept(agent);
    ++received;
    agent.send_frame("(syn)");
  }
  // Three cycles needed no syn: the one that built the body (it sends no percept, as recorded),
  // the one that made the first percept, and the one that sent it.
  ASSERT_TRUE(server.wait_cycles(kSyns + 3));
  EXPECT_TRUE(agent.receive(1000ms).has_value());
  EXPECT_FALSE(agent.receive(300ms).has_value());
  EXPECT_EQ(server.stats().cycles.load(), kSyns + 3);
}

TEST(ServerAgentPort, NoCycleRunsBeforeTheFirstScene) {
  RunningServer server(test_settings());
  TcpClient agent(server.agent_port());
  EXPECT_FALSE(agent.receive(300ms).has_value());
  EXPECT_EQ(server.stats().cycles.load(), 0);
}

TEST(ServerAgentPort, ASilentAgentIsDroppedAndTheOthersGoOn) {
  Settings settings = test_settings();
  settings.timing.sync_timeout_s = 0.3;
  RunningServer server(settings);
  TcpClient steady(server.agent_port());
  TcpClient silent(server.agent_port());
  steady.send_frame("(scene rsg/agent/nao/nao.rsg)");
  silent.send_frame("(scene rsg/agent/nao/nao.rsg)");
  // `silent` gets percepts but never sends a (syn).
  int received = 0;
  for (int i = 0; i < 40; ++i) {
    if (!steady.receive(3000ms)) break;
    ++received;
    steady.send_frame("(syn)");
  }
  EXPECT_EQ(received, 40);
  EXPECT_TRUE(silent.wait_closed(2000ms));
  EXPECT_EQ(server.stats().agent_connections.load(), 1);
}

TEST(ServerAgentPort, TwoTeamsSeveralAgentsSayAndHear) {
  RunningServer server(test_settings());
  std::vector<TcpClient> agents;
  const std::vector<std::string> inits = {"(init (unum 1)(teamname A))", "(init (unum 2)(teamname A))",
                                          "(init (unum 1)(teamname B))"};
  for (std::size_t i = 0; i < inits.size(); ++i) {
    agents.emplace_back(server.agent_port());
    agents.back().send_frame("(scene rsg/agent/nao/nao.rsg)");
  }
  std::vector<std::set<std::string>> team_of(agents.size());
  std::vector<std::vector<protocol::Hear>> heard(agents.size());
  std::vector<int> percepts(agents.size(), 0);
  // Agents whose bodies were built in different cycles are a percept apart: serve whoever has one.
  constexpr int kPercepts = 14;
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (*std::min_element(percepts.begin(), percepts.end()) < kPercepts &&
         std::chrono::steady_clock::now() < deadline) {
    for (std::size_t i = 0; i < agents.size(); ++i) {
      auto frame = agents[i].receive(5ms);
      if (!frame) continue;
      const protocol::Percept p = parse(*frame);
      if (p.game_state->team) team_of[i].insert(*p.game_state->team);
      for (const auto& h : p.hear) heard[i].push_back(h);
      std::string reply = percepts[i] == 0 ? inits[i] : "";
      // Agent 0 talks every cycle from its 4th percept on: a listener hears at most one per 2 cycles.
      if (i == 0 && percepts[i] >= 4) reply += "(say msg" + std::to_string(percepts[i]) + ")";
      agents[i].send_frame(reply + "(syn)");
      ++percepts[i];
    }
  }
  ASSERT_GE(*std::min_element(percepts.begin(), percepts.end()), kPercepts);
  EXPECT_EQ(team_of[0], std::set<std::string>{"left"});
  EXPECT_EQ(team_of[1], std::set<std::string>{"left"});
  EXPECT_EQ(team_of[2], std::set<std::string>{"right"});
  // The speaker hears itself every time, as "self".
  ASSERT_GE(heard[0].size(), 6u);
  EXPECT_FALSE(heard[0][0].direction_deg.has_value());
  EXPECT_EQ(heard[0][0].team, "A");
  // A teammate and an opponent hear it with a direction, at most every second cycle.
  for (std::size_t listener : {1u, 2u}) {
    ASSERT_GE(heard[listener].size(), 2u) << listener;
    EXPECT_LE(heard[listener].size(), heard[0].size() / 2 + 1) << listener;
    EXPECT_TRUE(heard[listener][0].direction_deg.has_value());
    EXPECT_EQ(heard[listener][0].team, "A");
    EXPECT_EQ(heard[listener][0].message.rfind("msg", 0), 0u);
  }
}

TEST(ServerAgentPort, HeteroTypeFourHasToeJoints) {
  RunningServer server(test_settings());
  TcpClient agent(server.agent_port());
  agent.send_frame("(scene rsg/agent/nao/nao_hetero.rsg 4)");
  const protocol::Percept p = parse(receive_percept(agent));
  EXPECT_EQ(p.joints.size(), 24u);
  const bool toes = std::any_of(p.joints.begin(), p.joints.end(), [](const auto& j) { return j.name == "llj7"; });
  EXPECT_TRUE(toes);
}

TEST(ServerAgentPort, RealTimeModeSendsPerceptsWithoutWaitingForSyn) {
  Settings settings = test_settings(false);
  settings.timing.realtime = true;
  RunningServer server(settings);
  TcpClient agent(server.agent_port());
  agent.send_frame("(scene rsg/agent/nao/nao.rsg)");
  double previous = 0.0;
  for (int i = 0; i < 5; ++i) {
    const protocol::Percept p = parse(receive_percept(agent));
    // Whole cycles of 0.02 s; a reader slower than 50 Hz may skip percepts (newest wins).
    EXPECT_GT(*p.time_s, previous);
    EXPECT_NEAR(std::remainder(*p.time_s, 0.02), 0.0, 1e-9);
    previous = *p.time_s;
  }
}

// What configs/server/optimisation.toml gives a base code's optimisation agent: the beam lands
// exactly where asked whatever the seed, and every See carries mypos, myorien and ballpos.
std::vector<protocol::Vision> beamed_agents_vision(std::uint64_t seed) {
  Settings settings = test_settings();
  const Status applied = apply_config_file(GAITFORGE_SOURCE_DIR "/configs/server/optimisation.toml", settings);
  EXPECT_TRUE(applied.ok()) << applied.error().message();
  settings.seed = seed;
  RunningServer server(settings);
  TcpClient agent(server.agent_port());
  agent.send_frame("(scene rsg/agent/nao/nao.rsg)(syn)");
  std::vector<protocol::Vision> seen;
  for (int i = 0; i < 30; ++i) {
    const protocol::Percept percept = parse(receive_percept(agent));
    if (percept.vision) seen.push_back(*percept.vision);
    agent.send_frame(i == 0 ? "(init (unum 1)(teamname Tuners))(syn)" : i == 2 ? "(beam -3 2 45)(syn)" : "(syn)");
  }
  return seen;
}

TEST(ServerAgentPort, TheOptimisationConfigGivesExactBeamsAndGroundTruthSenses) {
  const std::vector<protocol::Vision> first = beamed_agents_vision(1);
  const std::vector<protocol::Vision> second = beamed_agents_vision(2);
  ASSERT_GE(first.size(), 5u);
  ASSERT_EQ(first.size(), second.size());
  const protocol::Vision& last = first.back();
  ASSERT_TRUE(last.mypos_m && last.myorien_deg && last.ballpos_m);
  EXPECT_NEAR((*last.mypos_m)[0], -3.0, 0.05);
  EXPECT_NEAR((*last.mypos_m)[1], 2.0, 0.05);
  EXPECT_NEAR((*last.ballpos_m)[0], 0.0, 1e-6);
  // Beam noise would put the robot elsewhere with another seed (up to 5 cm and 10 degrees).
  EXPECT_EQ(*last.mypos_m, *second.back().mypos_m);
  EXPECT_EQ(*last.myorien_deg, *second.back().myorien_deg);
}

}  // namespace
}  // namespace gaitforge::server::testing
