// The monitor port over real TCP: full frame, deltas of the same tree, trainer commands
// (PROTOCOL.md §8).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <Eigen/Geometry>

#include "gaitforge/protocol/monitor.hpp"
#include "gaitforge/protocol/monitor_log.hpp"
#include "gaitforge/protocol/percept.hpp"
#include "tcp_client.hpp"

namespace gaitforge::server::testing {
namespace {

// An agent that answers every percept with (syn) plus `extra` once.
struct SyncedAgent {
  explicit SyncedAgent(std::uint16_t port, std::string init) : client(port) {
    client.send_frame("(scene rsg/agent/nao/nao.rsg)");
    pending = std::move(init);
  }
  bool step(const std::string& commands = "") {
    if (!client.receive()) return false;
    client.send_frame(pending + commands + "(syn)");
    pending.clear();
    return true;
  }
  TcpClient client;
  std::string pending;
};

// Two agents whose bodies were built in different cycles are a percept apart: serve whoever has
// one, until `percepts` arrived in all.
bool pump(SyncedAgent& a, SyncedAgent& b, int percepts) {
  int got = 0;
  for (int round = 0; round < 400 && got < percepts; ++round) {
    for (SyncedAgent* agent : {&a, &b}) {
      if (!agent->client.receive(5ms)) continue;
      agent->client.send_frame(agent->pending + "(syn)");
      agent->pending.clear();
      ++got;
    }
  }
  return got >= percepts;
}

struct Monitor {
  explicit Monitor(std::uint16_t port) : client(port) {}
  // Applies the next frame; false on timeout or a frame the scene rejects.
  bool next(protocol::MonitorFrameKind* kind = nullptr) {
    auto payload = client.receive();
    if (!payload) return false;
    auto frame = protocol::parse_monitor_frame(*payload);
    EXPECT_TRUE(frame.ok()) << payload->substr(0, 200);
    if (!frame.ok()) return false;
    if (kind != nullptr) *kind = frame->kind;
    const Status applied = scene.apply(*frame);
    EXPECT_TRUE(applied.ok()) << "delta does not match the last full tree";
    return applied.ok();
  }
  TcpClient client;
  protocol::MonitorScene scene;
};

// `cycles` agent cycles, the monitor's frame (every second cycle) applied after each; the fouls
// of those frames appended to `fouls`.
bool run_watched(SyncedAgent& agent, Monitor& monitor, int cycles, std::vector<protocol::Foul>* fouls = nullptr) {
  for (int i = 0; i < cycles; ++i) {
    if (!agent.step()) return false;
    if (i % 2 == 1) {
      if (!monitor.next()) return false;
      const auto& seen = monitor.scene.state().fouls;
      if (fouls != nullptr) fouls->insert(fouls->end(), seen.begin(), seen.end());
    }
  }
  return true;
}

TEST(ServerMonitorPort, FullFrameOnConnectThenDeltasOfTheSameTreeAndAFullFrameForANewAgent) {
  RunningServer server(test_settings());
  Monitor monitor(server.monitor_port());
  protocol::MonitorFrameKind kind{};
  ASSERT_TRUE(monitor.next(&kind));
  EXPECT_EQ(kind, protocol::MonitorFrameKind::full);
  EXPECT_TRUE(protocol::find_ball(monitor.scene).has_value());

  SyncedAgent agent(server.agent_port(), "(init (unum 1)(teamname Reds))");
  int fulls = 0;
  int deltas = 0;
  for (int i = 0; i < 30; ++i) {
    ASSERT_TRUE(agent.step());
    if (i % 2 == 1) {
      ASSERT_TRUE(monitor.next(&kind));
      (kind == protocol::MonitorFrameKind::full ? fulls : deltas) += 1;
    }
  }
  EXPECT_GE(fulls, 1);  // body built, team colours
  EXPECT_GE(deltas, 10);
  const auto found = protocol::find_agent(monitor.scene, protocol::FieldSide::left, 1);
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(protocol::robot_meshes(monitor.scene, *found).size(), 12u);  // body, head, 4 arm and 6 leg meshes

  // A second agent is a structural change: the next frame is full.
  SyncedAgent second(server.agent_port(), "(init (unum 1)(teamname Blues))");
  ASSERT_TRUE(pump(agent, second, 6));
  bool saw_full = false;
  for (int i = 0; i < 4 && !saw_full; ++i) {
    ASSERT_TRUE(monitor.next(&kind));
    saw_full = kind == protocol::MonitorFrameKind::full;
  }
  EXPECT_TRUE(saw_full);
}

TEST(ServerMonitorPort, TrainerCommandsMoveBallAndRobotAndSetThePlayMode) {
  RunningServer server(test_settings());
  Monitor monitor(server.monitor_port());
  ASSERT_TRUE(monitor.next());
  SyncedAgent agent(server.agent_port(), "(init (unum 3)(teamname Reds))");
  for (int i = 0; i < 6; ++i) ASSERT_TRUE(agent.step());
  // Written before the agent's (syn): takes effect in the cycle that syn releases.
  monitor.client.send_frame("(ball (pos 3 -2 0.042))(agent (team Left)(unum 3)(move -5 1 0.4 -90))(playMode PlayOn)");
  ASSERT_TRUE(run_watched(agent, monitor, 10));
  const auto ball = protocol::find_ball(monitor.scene);
  ASSERT_TRUE(ball.has_value());
  const auto ball_at = protocol::translation(monitor.scene.nodes()[*ball].world);
  EXPECT_NEAR(ball_at[0], 3.0, 0.01);
  EXPECT_NEAR(ball_at[1], -2.0, 0.01);
  const auto robot = protocol::find_agent(monitor.scene, protocol::FieldSide::left, 3);
  ASSERT_TRUE(robot.has_value());
  const auto meshes = protocol::robot_meshes(monitor.scene, *robot);
  ASSERT_FALSE(meshes.empty());
  const auto torso = protocol::translation(meshes.front().body_world);
  EXPECT_NEAR(torso[0], -5.0, 0.05);
  EXPECT_NEAR(torso[1], 1.0, 0.05);
  EXPECT_EQ(monitor.scene.state().play_mode, 3);  // PlayOn
}

TEST(ServerMonitorPort, AFoulIsReportedToMonitorsAndTheOffenderMovedOutOfItsArea) {
  Settings settings = test_settings();
  settings.rules.max_players_inside_own_area = 0;  // one defender in the area is one too many
  RunningServer server(settings);
  Monitor monitor(server.monitor_port());
  ASSERT_TRUE(monitor.next());
  SyncedAgent agent(server.agent_port(), "(init (unum 3)(teamname Reds))");
  for (int i = 0; i < 6; ++i) ASSERT_TRUE(agent.step());
  monitor.client.send_frame("(agent (team Left)(unum 3)(move -14 0 0.4 -90))(playMode PlayOn)");
  std::vector<protocol::Foul> fouls;
  ASSERT_TRUE(run_watched(agent, monitor, 20, &fouls));
  ASSERT_EQ(fouls.size(), 1u);
  EXPECT_EQ(fouls[0], (protocol::Foul{1, 2, 1, 3}));  // illegal defence, left 3
  const auto robot = protocol::find_agent(monitor.scene, protocol::FieldSide::left, 3);
  ASSERT_TRUE(robot.has_value());
  const auto torso = protocol::translation(protocol::robot_meshes(monitor.scene, *robot).front().body_world);
  EXPECT_NEAR(torso[0], -15.0 + 1.8 + 0.4, 0.05);  // just outside the front edge
  EXPECT_NEAR(torso[1], 0.0, 0.05);
}

TEST(ServerMonitorPort, MonitorsSeeThePassModeScoreWait) {
  RunningServer server(test_settings());
  Monitor monitor(server.monitor_port());
  ASSERT_TRUE(monitor.next());
  SyncedAgent agent(server.agent_port(), "(init (unum 3)(teamname Reds))");
  for (int i = 0; i < 6; ++i) ASSERT_TRUE(agent.step());
  monitor.client.send_frame("(playMode pass_left)");
  ASSERT_TRUE(run_watched(agent, monitor, 220));  // PassModeDuration 4 s, then PlayOn with the wait running
  EXPECT_EQ(monitor.scene.state().play_mode, 3);  // PlayOn
  ASSERT_TRUE(monitor.scene.state().pass_mode_score_wait_left_s.has_value());
  EXPECT_GT(*monitor.scene.state().pass_mode_score_wait_left_s, 9.0);
  EXPECT_LT(*monitor.scene.state().pass_mode_score_wait_left_s, 10.0);
  EXPECT_FALSE(monitor.scene.state().pass_mode_score_wait_right_s.has_value());
}

TEST(ServerMonitorPort, BeamActsBeforeKickOffButNotInPlayOn) {
  RunningServer server(test_settings());
  Monitor monitor(server.monitor_port());
  ASSERT_TRUE(monitor.next());
  SyncedAgent agent(server.agent_port(), "(init (unum 1)(teamname Reds))");
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(agent.step());
  ASSERT_TRUE(agent.step("(beam -4 2 0)"));
  for (int i = 0; i < 8; ++i) {
    ASSERT_TRUE(agent.step());
    if (i % 2 == 1) {
      ASSERT_TRUE(monitor.next());
    }
  }
  auto torso_xy = [&] {
    const auto robot = protocol::find_agent(monitor.scene, protocol::FieldSide::left, 1);
    EXPECT_TRUE(robot.has_value());
    return protocol::translation(protocol::robot_meshes(monitor.scene, *robot).front().body_world);
  };
  EXPECT_NEAR(torso_xy()[0], -4.0, 0.06);
  EXPECT_NEAR(torso_xy()[1], 2.0, 0.06);
  monitor.client.send_frame("(playMode PlayOn)");
  ASSERT_TRUE(agent.step());
  ASSERT_TRUE(agent.step("(beam -8 -3 0)"));
  for (int i = 0; i < 8; ++i) {
    ASSERT_TRUE(agent.step());
    if (i % 2 == 1) {
      ASSERT_TRUE(monitor.next());
    }
  }
  EXPECT_NEAR(torso_xy()[0], -4.0, 0.1);
  EXPECT_NEAR(torso_xy()[1], 2.0, 0.1);
}

// The rotation part of a node's world transform (column-major 4x4).
Eigen::Matrix3d rotation_of(const protocol::Matrix4& m) {
  Eigen::Matrix3d r;
  for (int col = 0; col < 3; ++col) {
    for (int row = 0; row < 3; ++row) r(row, col) = m[static_cast<std::size_t>(col * 4 + row)];
  }
  return r;
}

Eigen::Matrix3d ball_rotation(const protocol::MonitorScene& scene) {
  const auto ball = protocol::find_ball(scene);
  EXPECT_TRUE(ball.has_value());
  return ball ? rotation_of(scene.nodes()[*ball].world) : Eigen::Matrix3d::Zero();
}

TEST(ServerMonitorPort, TheBallNodeShowsTheBallsRotation) {
  // monitor.txt frame 1: the real server's ball at rest, its rotation written in the SLT.
  std::ifstream in(std::string(GAITFORGE_FIXTURES_DIR) + "/monitor.txt");
  std::string first_line;
  ASSERT_TRUE(std::getline(in, first_line));
  auto recorded_frame = protocol::parse_monitor_frame(first_line);
  ASSERT_TRUE(recorded_frame.ok());
  protocol::MonitorScene recorded;
  ASSERT_TRUE(recorded.apply(*recorded_frame).ok());

  RunningServer server(test_settings());
  Monitor monitor(server.monitor_port());
  ASSERT_TRUE(monitor.next());
  EXPECT_EQ(ball_rotation(monitor.scene), ball_rotation(recorded));

  SyncedAgent agent(server.agent_port(), "(init (unum 2)(teamname Reds))");
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(agent.step());
  monitor.client.send_frame("(ball (pos 0 2 0.042)(vel 0.2 0 0))(playMode PlayOn)");
  for (int i = 0; i < 20; ++i) {
    ASSERT_TRUE(agent.step());
    if (i % 2 == 1) {
      ASSERT_TRUE(monitor.next());
    }
  }
  // Rolling along +x (about 0.08 m) the ball turns about +y by about the distance over the radius.
  const Eigen::Matrix3d r = ball_rotation(monitor.scene);
  const Eigen::AngleAxisd turn(r);
  const double rolled_m = protocol::translation(monitor.scene.nodes()[*protocol::find_ball(monitor.scene)].world)[0];
  ASSERT_GT(rolled_m, 0.02);
  EXPECT_NEAR(turn.axis().y(), 1.0, 0.01);
  EXPECT_NEAR(turn.angle(), rolled_m / 0.042, 0.1 * rolled_m / 0.042);
  EXPECT_LT((r * r.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-4);  // 6 digits written
}

TEST(ServerMonitorPort, KillRemovesTheRobotAndKillsimStopsTheServer) {
  RunningServer server(test_settings());
  Monitor monitor(server.monitor_port());
  ASSERT_TRUE(monitor.next());
  SyncedAgent victim(server.agent_port(), "(init (unum 4)(teamname Reds))");
  SyncedAgent other(server.agent_port(), "(init (unum 5)(teamname Reds))");
  ASSERT_TRUE(pump(victim, other, 8));
  monitor.client.send_frame("(kill (team Left)(unum 4))");
  ASSERT_TRUE(pump(victim, other, 10));
  // Frames sent before the kill may still be queued: read on until the scene shows the other
  // player without the victim.
  const auto killed_shown = [&] {
    return !protocol::find_agent(monitor.scene, protocol::FieldSide::left, 4).has_value() &&
           protocol::find_agent(monitor.scene, protocol::FieldSide::left, 5).has_value();
  };
  for (int frame = 0; frame < 40 && !killed_shown(); ++frame) {
    ASSERT_TRUE(other.step());
    ASSERT_TRUE(other.step());
    ASSERT_TRUE(monitor.next());
  }
  EXPECT_TRUE(killed_shown());
  // The killed agent keeps its socket but has no body: no percepts.
  int late_percepts = 0;
  while (victim.client.receive(200ms)) ++late_percepts;
  EXPECT_LE(late_percepts, 1);
  monitor.client.send_frame("(killsim)");
  EXPECT_TRUE(monitor.client.wait_closed(3000ms));
}

}  // namespace
}  // namespace gaitforge::server::testing

namespace gaitforge::server::testing {
namespace {

std::string temp_log_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()) + ".log")).string();
}

protocol::MonitorLogReader open_log(const std::string& path) {
  auto opened = protocol::MonitorLogReader::open(path);
  if (!opened.ok()) ADD_FAILURE() << opened.error().message();
  return std::move(opened).value();
}

// Live monitor frames of a watched run: the connect frame, then one per second cycle (cycle 2i
// is frame i). A foul in the run (an illegal defence) must reach the log too.
struct WatchedRun {
  explicit WatchedRun(const Settings& settings, int cycles) {
    RunningServer server(settings);
    TcpClient monitor(server.monitor_port());
    auto first = monitor.receive();
    EXPECT_TRUE(first.has_value());
    frames.push_back(first.value_or(""));
    SyncedAgent agent(server.agent_port(), "(init (unum 3)(teamname Reds))");
    for (int i = 0; i < cycles; ++i) {
      EXPECT_TRUE(agent.step());
      if (i == 3) monitor.send_frame("(agent (team Left)(unum 3)(move -14 0 0.4 -90))(playMode PlayOn)");
      if (i % 2 == 1) {
        auto frame = monitor.receive();
        EXPECT_TRUE(frame.has_value());
        frames.push_back(frame.value_or(""));
      }
    }
  }
  std::vector<std::string> frames;
};

std::size_t count_fouls(protocol::MonitorLogReader& log) {
  std::size_t fouls = 0;
  for (std::size_t i = 0; i < log.size(); ++i) fouls += log.frame(i)->state.fouls.size();
  return fouls;
}

// Logging every frame: until the log's own periodic full frame (3 s) its lines are the live
// frames byte for byte; after it the scene differs by at most the two streams' delta thresholds.
TEST(ServerMonitorLog, EveryFrameLogIsTheLiveStreamAndReplaysFrameForFrame) {
  Settings settings = test_settings();
  settings.rules.max_players_inside_own_area = 0;
  settings.monitor_log.path = temp_log_path("every-frame");
  settings.monitor_log.every_frame = true;
  const WatchedRun run(settings, 200);
  protocol::MonitorLogReader log = open_log(settings.monitor_log.path);
  // Cycles 2, 4, ..., 200 and perhaps the cycle that the last (syn) released before the stop.
  ASSERT_GE(log.size(), 100u);
  ASSERT_EQ(run.frames.size(), 101u);
  // Full lines: the first, the ones of the spawn (body, team colours), then one 3 s (75 lines)
  // after the last of those.
  std::vector<std::size_t> fulls;
  for (std::size_t k = 0; k < 100; ++k) {
    if (log.lines()[k].kind == protocol::MonitorFrameKind::full) fulls.push_back(k);
  }
  ASSERT_GE(fulls.size(), 2u);
  const std::size_t periodic_full = fulls.back();
  EXPECT_EQ(periodic_full - fulls[fulls.size() - 2], 75u) << "a full line every 3 s of simulated time";
  EXPECT_LT(fulls[fulls.size() - 2], 5u);
  protocol::MonitorScene live;
  protocol::MonitorScene replayed;
  ASSERT_TRUE(live.apply(*protocol::parse_monitor_frame(run.frames[0])).ok());
  for (std::size_t k = 0; k < 100; ++k) {
    auto line = log.frame(k);
    ASSERT_TRUE(line.ok());
    ASSERT_TRUE(replayed.apply(*line).ok());
    ASSERT_TRUE(live.apply(*protocol::parse_monitor_frame(run.frames[k + 1])).ok());
    if (k < periodic_full) {
      std::string bytes;
      protocol::write_monitor_frame(*line, bytes);
      ASSERT_EQ(bytes, run.frames[k + 1]) << "line " << k + 1;
    }
    ASSERT_EQ(replayed.nodes().size(), live.nodes().size());
    for (std::size_t n = 0; n < live.nodes().size(); ++n) {
      for (int c = 12; c < 15; ++c) ASSERT_NEAR(replayed.nodes()[n].world[c], live.nodes()[n].world[c], 0.0101);
    }
  }
  EXPECT_EQ(count_fouls(log), 1u);
  std::filesystem::remove(settings.monitor_log.path);
}

// The default log: a line every 0.2 s (every 5th live frame), full first and every 3 s.
TEST(ServerMonitorLog, DefaultLogHasALineEveryFifthFrameWithFullFramesEvery3Seconds) {
  Settings settings = test_settings();
  settings.rules.max_players_inside_own_area = 0;
  settings.monitor_log.path = temp_log_path("default-step");
  const WatchedRun run(settings, 400);
  protocol::MonitorLogReader log = open_log(settings.monitor_log.path);
  ASSERT_GE(log.size(), 40u);  // cycles 10, 20, ..., 400 (and perhaps 410 before the stop)
  std::vector<std::size_t> fulls;
  for (std::size_t k = 0; k < log.size(); ++k) {
    if (log.lines()[k].kind == protocol::MonitorFrameKind::full) fulls.push_back(k);
  }
  EXPECT_EQ(fulls, (std::vector<std::size_t>{0, 15, 30}));
  // The game clock runs from PlayOn (cycle 4): a line every 0.2 s of it.
  const double last_s = log.lines()[39].time_s;
  EXPECT_NEAR(log.lines()[38].time_s, last_s - 0.2, 1e-6);
  EXPECT_EQ(log.line_at_time(last_s - 1.0 + 1e-6), 35u);
  protocol::MonitorScene live;
  protocol::MonitorScene replayed;
  std::size_t applied = 0;
  for (std::size_t k = 0; k < 40; ++k) {
    ASSERT_TRUE(replayed.apply(*log.frame(k)).ok()) << "line " << k + 1;
    for (const std::size_t frame = 5 * (k + 1); applied <= frame; ++applied) {
      ASSERT_TRUE(live.apply(*protocol::parse_monitor_frame(run.frames[applied])).ok());
    }
    ASSERT_EQ(replayed.nodes().size(), live.nodes().size());
    for (std::size_t n = 0; n < live.nodes().size(); ++n) {
      for (int c = 12; c < 15; ++c) ASSERT_NEAR(replayed.nodes()[n].world[c], live.nodes()[n].world[c], 0.0101) << "line " << k + 1;
    }
  }
  EXPECT_EQ(count_fouls(log), 1u);
  std::filesystem::remove(settings.monitor_log.path);
}

TEST(ServerMonitorLog, AnUnwritableLogFileIsAnErrorNamingIt) {
  Settings settings = test_settings();
  settings.monitor_log.path = "/nonexistent-dir/game.log";
  auto created = Server::create(settings);
  ASSERT_FALSE(created.ok());
  EXPECT_NE(created.error().message().find("/nonexistent-dir/game.log"), std::string::npos);
}

}  // namespace
}  // namespace gaitforge::server::testing
