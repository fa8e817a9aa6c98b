// The agent against the recorded byte streams of the real rcssserver3d 0.7.3.
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "gaitforge/agent/agent_link.hpp"
#include "gaitforge/agent/gait_file.hpp"
#include "gaitforge/agent/trial.hpp"
#include "gaitforge/protocol/percept.hpp"
#include "replay_server.hpp"

namespace gaitforge::agent {
namespace {

std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream stream(line);
    for (std::string cell; std::getline(stream, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(std::move(cells));
  }
  return rows;
}

struct Replayed {
  Status result = Error{"not run"};
  int percepts = 0;
  std::vector<std::string> received;
  std::vector<std::vector<std::string>> trace;
  TrialOutcome outcome;
};

Replayed replay(const std::vector<std::string>& frames, AgentConfig config = {}) {
  const std::filesystem::path trace_path =
      std::filesystem::temp_directory_path() / fmt::format("gaitforge-agent-replay-{}.csv", static_cast<long>(::getpid()));
  testing::ReplayServer server(frames);
  Trial trial(config);
  Expected<TraceWriter> trace = TraceWriter::open(trace_path, config.robot_type);
  EXPECT_TRUE(trace.ok());
  trial.set_trace(&*trace);
  Replayed out;
  out.result = run_agent(trial, {"127.0.0.1", server.port(), std::nullopt}, {2.0, 5.0});
  EXPECT_TRUE(trial.close_trace().ok());
  out.percepts = trial.percepts();
  out.outcome = trial.outcome();
  out.received = server.received();
  out.trace = read_csv(trace_path);
  std::filesystem::remove(trace_path);
  return out;
}

void expect_trace_shows_recorded_angles(const std::string& fixture) {
  const std::vector<std::string> frames = testing::read_fixture_lines(fixture);
  ASSERT_GT(frames.size(), 100u);
  const Replayed run = replay(frames);
  // The recording ends, the stand-in closes: the agent says so instead of hanging.
  ASSERT_FALSE(run.result.ok());
  EXPECT_NE(run.result.error().message().find("the server closed the agent connection after"), std::string::npos)
      << run.result.error().message();
  EXPECT_EQ(run.percepts, static_cast<int>(frames.size()));
  ASSERT_EQ(run.trace.size(), frames.size() + 1);  // header + one row per percept
  const std::vector<std::string>& header = run.trace[0];
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const Expected<protocol::Percept> percept = protocol::parse_percept(frames[k]);
    ASSERT_TRUE(percept.ok());
    const std::vector<std::string>& row = run.trace[k + 1];
    ASSERT_EQ(row.size(), header.size()) << "row " << k;
    EXPECT_NEAR(std::stod(row[0]), *percept->time_s, 1e-9);
    for (const protocol::JointAngle& joint : percept->joints) {
      const auto column = std::find(header.begin(), header.end(), "measured_" + joint.name + "_deg");
      ASSERT_NE(column, header.end()) << joint.name;
      EXPECT_NEAR(std::stod(row[column - header.begin()]), joint.angle_deg, 1e-9) << fixture << " row " << k << " " << joint.name;
    }
    const auto gyro_x = std::find(header.begin(), header.end(), "gyro_x_deg_s");
    EXPECT_NEAR(std::stod(row[gyro_x - header.begin()]), percept->gyro->rate_deg_s[0], 1e-9);
  }
  // What the agent said: scene, init after the first percept, then velocities and (syn) every cycle.
  ASSERT_EQ(run.received.size(), frames.size() + 1);
  EXPECT_EQ(run.received[0], "(scene rsg/agent/nao/nao.rsg)(syn)");
  EXPECT_EQ(run.received[1].rfind("(init (unum 1)(teamname gaitforge))", 0), 0u) << run.received[1];
  for (std::size_t k = 1; k < run.received.size(); ++k) {
    EXPECT_EQ(run.received[k].substr(run.received[k].size() - 5), "(syn)");
    EXPECT_NE(run.received[k].find("(he1 0)"), std::string::npos);
    EXPECT_NE(run.received[k].find("(rle6 0)"), std::string::npos);
  }
}

TEST(AgentReplay, ParsesEveryPerceptOfTheRestRecording) { expect_trace_shows_recorded_angles("rest.txt"); }

TEST(AgentReplay, TraceShowsTheRecordedJointAnglesOfTheJointsRecording) {
  expect_trace_shows_recorded_angles("joints.txt");
}

TEST(AgentReplay, ReadsTheToeJointsOfTypeFour) {
  const std::vector<std::string> frames = testing::read_fixture_lines("hetero_type4.txt");
  AgentConfig config;
  config.robot_type = 4;
  const Replayed run = replay(frames, config);
  EXPECT_EQ(run.percepts, static_cast<int>(frames.size()));
  EXPECT_EQ(run.received[0], "(scene rsg/agent/nao/nao_hetero.rsg 4)(syn)");
  EXPECT_NE(run.received[5].find("(lle7 0)"), std::string::npos);
  const auto& header = run.trace[0];
  EXPECT_NE(std::find(header.begin(), header.end(), "measured_llj7_deg"), header.end());
}

TEST(AgentReplay, WithoutATrainerItWaitsForPlayOnThenRunsTheGaitForTheTrialLength) {
  // The kickoff recording: a monitor sent (kickOff Left) after frame 51, (playMode PlayOn) after 151.
  const std::vector<std::string> frames = testing::read_fixture_lines("kickoff.txt");
  AgentConfig config;
  Expected<GaitFile> gait = load_gait_file(std::filesystem::path(GAITFORGE_SOURCE_DIR) / "configs/gaits/crouch-sway.toml");
  ASSERT_TRUE(gait.ok()) << gait.error().message();
  config.gait = *gait;
  config.gait.trial.ramp_s = 0.5;
  config.run_length_s = 1.0;
  const Replayed run = replay(frames, config);
  ASSERT_TRUE(run.result.ok()) << run.result.error().message();
  const auto& header = run.trace[0];
  const auto phase = std::find(header.begin(), header.end(), "phase") - header.begin();
  const auto target_knee = std::find(header.begin(), header.end(), "target_llj4_deg") - header.begin();
  int first_ramp = -1, first_gait = -1, last = static_cast<int>(run.trace.size()) - 1;
  for (int k = 1; k <= last; ++k) {
    if (first_ramp < 0 && run.trace[k][phase] == "ramp") first_ramp = k;
    if (first_gait < 0 && run.trace[k][phase] == "gait") first_gait = k;
    if (run.trace[k][phase] == "await-play" || run.trace[k][phase] == "init") {
      EXPECT_TRUE(run.trace[k][target_knee].empty());
    }
  }
  // It moves from the first kick-off mode on, and not before.
  const Expected<protocol::Percept> ramp_percept = protocol::parse_percept(frames[first_ramp - 1]);
  EXPECT_EQ(ramp_percept->game_state->play_mode, "KickOff_Left");
  const Expected<protocol::Percept> before = protocol::parse_percept(frames[first_ramp - 2]);
  EXPECT_EQ(before->game_state->play_mode, "BeforeKickOff");
  EXPECT_EQ(first_gait - first_ramp, 25);  // 0.5 s of ramp
  EXPECT_EQ(run.trace[last][phase], "done");
  EXPECT_EQ(last - first_gait, 50);  // 1 s of gait, then done
  // The scene, then one reply per percept but the last: done, it disconnects.
  EXPECT_EQ(run.received.size(), static_cast<std::size_t>(last));
  // No monitor: the ball's distance from vision (it lies at the centre spot, the robot was
  // beamed to (-3, 0)), nothing to measure the walk with, no fall seen by the accelerometer.
  EXPECT_NEAR(run.outcome.d_ball_m, 3.0, 0.15);
  EXPECT_TRUE(std::isnan(run.outcome.distance_m));
  EXPECT_FALSE(run.outcome.fell);
  EXPECT_LT(run.outcome.theta_rad_s, 0.01);  // the recorded robot stood still
}

TEST(AgentReplay, RefusedInitIsAnErrorNotAHang) {
  // Percepts that never report (unum ...)(team ...): what a refused init looks like.
  const std::vector<std::string> frames(kInitTimeoutCycles + 20, testing::read_fixture_lines("rest.txt")[1]);
  const Replayed run = replay(frames);
  ASSERT_FALSE(run.result.ok());
  EXPECT_NE(run.result.error().message().find("the server refused init"), std::string::npos) << run.result.error().message();
}

TEST(AgentReplay, BadPerceptIsAnErrorNamingTheByte) {
  std::vector<std::string> frames = testing::read_fixture_lines("rest.txt");
  frames.resize(5);
  frames[4] = "(time (now 1.00))(GS (t 0.00) (pm BeforeKickOff))(HJ (n hj1) (ax 0.00)))";
  const Replayed run = replay(frames);
  ASSERT_FALSE(run.result.ok());
  EXPECT_NE(run.result.error().message().find("percept 5: "), std::string::npos) << run.result.error().message();
}

TEST(AgentReplay, UnreachableServerIsAnError) {
  boost::asio::io_context io;
  boost::asio::ip::tcp::acceptor probe(io, {boost::asio::ip::make_address("127.0.0.1"), 0});
  const int port = probe.local_endpoint().port();
  probe.close();
  Trial trial(AgentConfig{});
  const Status result = run_agent(trial, {"127.0.0.1", port, std::nullopt}, {2.0, 2.0});
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error().message().find(fmt::format("cannot connect to the agent port at 127.0.0.1:{}", port)), std::string::npos)
      << result.error().message();
}

}  // namespace
}  // namespace gaitforge::agent

namespace gaitforge::agent {
namespace {

TEST(AgentTrial, PlacesItselfWithTheTrainerOnceTheMonitorShowsItsBody) {
  const std::vector<std::string> percepts = testing::read_fixture_lines("monitor.agent.txt");
  const std::vector<std::string> monitor = testing::read_fixture_lines("monitor.txt");
  AgentConfig config;
  config.use_trainer = true;
  config.gait.trial.start_x_m = -13.0;
  config.gait.trial.start_yaw_deg = 0.0;  // facing +x: the trainer's yaw -90
  Trial trial(config);
  std::vector<std::string> trainer;
  std::size_t k = 0;
  // Percepts until init took effect; the monitor has not shown the robot yet.
  for (; k < percepts.size() && !trial.unum(); ++k) ASSERT_TRUE(trial.on_percept(percepts[k]).ok());
  ASSERT_EQ(trial.unum(), 1);
  ASSERT_TRUE(trial.on_percept(percepts[k++]).ok());
  EXPECT_EQ(trial.phase(), Phase::awaiting_body);
  for (const std::string& frame : {monitor[0], monitor[1], monitor[2]}) ASSERT_TRUE(trial.on_monitor_frame(frame).ok());
  Expected<CycleOutput> out = trial.on_percept(percepts[k++]);
  ASSERT_TRUE(out.ok());
  ASSERT_EQ(out->trainer_frames.size(), 1u);
  EXPECT_EQ(out->trainer_frames[0], "(agent (team Left)(unum 1)(move -13 0 0.4 -90))");
  EXPECT_EQ(trial.phase(), Phase::placing);
  // The recorded server never moves the robot to (-13, 0): the agent gives up with a reason.
  Expected<CycleOutput> last = out;
  for (int i = 0; i <= kPlaceTimeoutCycles + 1 && last.ok(); ++i) last = trial.on_percept(percepts[k++]);
  ASSERT_FALSE(last.ok());
  EXPECT_NE(last.error().message().find("did not carry out the trainer move to (-13, 0)"), std::string::npos) << last.error().message();
}

}  // namespace
}  // namespace gaitforge::agent
