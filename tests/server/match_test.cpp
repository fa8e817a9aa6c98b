// The match without sockets: percept values against the sim, the monitor scene against the
// recorded rcssserver3d stream.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

#include <gtest/gtest.h>
#include <spdlog/sinks/ringbuffer_sink.h>
#include <spdlog/spdlog.h>

#include "gaitforge/protocol/monitor.hpp"
#include "gaitforge/protocol/percept.hpp"
#include "match.hpp"

namespace gaitforge::server {
namespace {

std::vector<std::string> fixture_lines(const std::string& name) {
  std::ifstream in(std::string(GAITFORGE_FIXTURES_DIR) + "/" + name);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

protocol::Percept percept_of(const Match& match, AgentId id) {
  const std::string* text = match.percept(id);
  EXPECT_NE(text, nullptr);
  auto parsed = protocol::parse_percept(text != nullptr ? *text : "");
  EXPECT_TRUE(parsed.ok());
  return parsed.ok() ? *parsed : protocol::Percept{};
}

double round2(double v) { return std::round(v * 100.0) / 100.0; }

// The default logger's lines while it lives ("level message").
class LogCapture {
 public:
  LogCapture() : previous_(spdlog::default_logger()) {
    sink_->set_pattern("%l %v");
    spdlog::set_default_logger(std::make_shared<spdlog::logger>("capture", sink_));
  }
  ~LogCapture() { spdlog::set_default_logger(previous_); }
  LogCapture(const LogCapture&) = delete;
  LogCapture& operator=(const LogCapture&) = delete;

  std::vector<std::string> warnings() const {
    std::vector<std::string> out;
    for (const std::string& line : sink_->last_formatted()) {
      if (line.rfind("warning", 0) == 0) out.push_back(line);
    }
    return out;
  }

 private:
  std::shared_ptr<spdlog::sinks::ringbuffer_sink_mt> sink_ = std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(64);
  std::shared_ptr<spdlog::logger> previous_;
};

// A robot that did init as team "ref", unum 1.
struct Fixture {
  explicit Fixture(Settings settings = {}) : match(settings) {
    id = match.connect_agent();
    match.agent_frame(id, "(scene rsg/agent/nao/nao.rsg)");
    match.step();
    match.agent_frame(id, "(init (unum 1)(teamname ref))");
    match.step();
  }
  Match match;
  AgentId id = 0;
};

TEST(ServerMatch, PerceptValuesAreTheSimsRoundedToTwoDecimals) {
  Fixture f;
  f.match.agent_frame(f.id, "(lle4 -1)(rae1 2)");
  for (int i = 0; i < 5; ++i) f.match.step();
  const protocol::Percept p = percept_of(f.match, f.id);
  const sim::RobotId robot = *f.match.robot_of(f.id);
  const sim::RobotSensors sensors = sim::read_sensors(f.match.world(), robot);
  ASSERT_EQ(p.joints.size(), 22u);
  for (const auto& joint : p.joints) {
    const auto id = nao::joint_by_perceptor(joint.name);
    ASSERT_TRUE(id.has_value()) << joint.name;
    EXPECT_DOUBLE_EQ(joint.angle_deg, round2(sensors.angle_deg[static_cast<std::size_t>(nao::index(*id))])) << joint.name;
  }
  EXPECT_DOUBLE_EQ(p.gyro->rate_deg_s[0], round2(sensors.gyro_deg_s.x()));
  EXPECT_DOUBLE_EQ(p.acc->acc_m_s2[2], round2(sensors.acc_m_s2.z()));
  EXPECT_DOUBLE_EQ(*p.time_s, round2(sim::time_s(f.match.world())));
  const auto knee = std::find_if(p.joints.begin(), p.joints.end(), [](const auto& j) { return j.name == "llj4"; });
  EXPECT_LT(knee->angle_deg, -1.0);  // bent by the command
  for (const auto& frp : p.force_resistance) {
    const auto index = frp.name == "rf" ? 0 : 1;
    EXPECT_DOUBLE_EQ(frp.f_n[2], round2(sensors.frp[static_cast<std::size_t>(index)].force_n.z())) << frp.name;
  }
}

TEST(ServerMatch, GroundTruthSensesWhenConfigured) {
  Settings settings;
  settings.senses = {true, true, true};
  Fixture f(settings);
  std::optional<protocol::Vision> vision;
  for (int i = 0; i < 3 && !vision; ++i) {
    f.match.step();
    vision = percept_of(f.match, f.id).vision;
  }
  ASSERT_TRUE(vision.has_value());
  ASSERT_TRUE(vision->mypos_m.has_value());
  ASSERT_TRUE(vision->myorien_deg.has_value());
  ASSERT_TRUE(vision->ballpos_m.has_value());
  const auto truth = sim::robot_truth(f.match.world(), *f.match.robot_of(f.id));
  EXPECT_NEAR((*vision->mypos_m)[0], truth.torso.position_m.x(), 0.05);  // camera above the torso
  EXPECT_NEAR((*vision->mypos_m)[1], truth.torso.position_m.y(), 0.05);
  EXPECT_NEAR((*vision->ballpos_m)[0], 0.0, 0.01);
  EXPECT_NEAR((*vision->ballpos_m)[2], 0.042, 0.01);
  EXPECT_NEAR(*vision->myorien_deg, 0.0, 1.0);  // the line-up faces the opponent goal
}

// The shape of a scene tree: node kinds, meshes, materials and nesting, no numbers.
std::string shape(const protocol::SceneNode& node) {
  std::ostringstream out;
  out << '(' << static_cast<int>(node.kind) << ' ' << node.load;
  for (const auto& p : node.load_params) out << ' ' << p;
  for (const auto& m : node.materials) out << ' ' << m;
  out << node.material << (node.transparent ? " T" : "");
  if (node.visible) out << " v" << *node.visible;
  for (const auto& child : node.children) out << shape(child);
  out << ')';
  return out.str();
}

std::vector<std::string> shapes(const protocol::MonitorFrame& frame) {
  std::vector<std::string> out;
  for (const auto& node : frame.nodes) out.push_back(shape(node));
  return out;
}

TEST(ServerMatch, MonitorFramesHaveTheRecordedTreeNodeOrderAndItems) {
  // monitor.txt frame 3: full state after init of team "ref", unum 1; frame 4: the first delta.
  const auto recorded = fixture_lines("monitor.txt");
  ASSERT_GE(recorded.size(), 5u);
  auto real_full = protocol::parse_monitor_frame(recorded[2]);
  auto real_delta = protocol::parse_monitor_frame(recorded[3]);
  ASSERT_TRUE(real_full.ok() && real_delta.ok());

  Fixture f;
  f.match.agent_frame(f.id, "(beam -3 0 0)");
  f.match.step();
  auto ours_full = protocol::parse_monitor_frame(f.match.full_monitor_frame());
  f.match.step();
  auto ours_delta = protocol::parse_monitor_frame(f.match.delta_monitor_frame());
  ASSERT_TRUE(ours_full.ok() && ours_delta.ok());

  EXPECT_EQ(shapes(*ours_full), shapes(*real_full));
  EXPECT_EQ(shapes(*ours_delta), shapes(*real_delta));
  EXPECT_EQ(ours_full->state.parameters, real_full->state.parameters);
  EXPECT_EQ(ours_full->state.play_modes, real_full->state.play_modes);
  EXPECT_EQ(ours_full->state.team_left, real_full->state.team_left);
  EXPECT_EQ(ours_full->state.play_mode, real_full->state.play_mode);
  // Static nodes carry the recorded numbers: lights, goals, walls, flags.
  for (std::size_t i = 0; i < 14; ++i) {
    std::function<void(const protocol::SceneNode&, const protocol::SceneNode&)> same =
        [&](const protocol::SceneNode& a, const protocol::SceneNode& b) {
          ASSERT_EQ(a.slt.has_value(), b.slt.has_value());
          if (a.slt) {
            for (std::size_t k = 0; k < 16; ++k) EXPECT_NEAR((*a.slt)[k], (*b.slt)[k], 1e-6) << "node " << i;
          }
          EXPECT_EQ(a.scale, b.scale);
          ASSERT_EQ(a.children.size(), b.children.size());
          for (std::size_t c = 0; c < a.children.size(); ++c) same(a.children[c], b.children[c]);
        };
    same(ours_full->nodes[i], real_full->nodes[i]);
  }
}

TEST(ServerMatch, AGroundTruthStreamIsTheSceneFromTheBallOnWithTheSameStateAndTheLogKeepsItAll) {
  Settings ground_truth;
  ground_truth.monitor_stream.ground_truth_only = true;
  Fixture standard;
  Fixture ours(ground_truth);
  for (Fixture* f : {&standard, &ours}) {
    f->match.agent_frame(f->id, "(beam -3 0 0)(lle4 -1)(rae1 2)");
    f->match.step();
  }
  auto standard_full = protocol::parse_monitor_frame(standard.match.full_monitor_frame());
  auto ours_full = protocol::parse_monitor_frame(ours.match.full_monitor_frame());
  ASSERT_TRUE(standard_full.ok() && ours_full.ok());
  ASSERT_EQ(ours_full->nodes.size(), 2u);  // the ball and the one robot
  const auto ball = standard_full->nodes.end() - 2;
  EXPECT_EQ(ours_full->nodes, std::vector<protocol::SceneNode>(ball, standard_full->nodes.end()));
  EXPECT_EQ(ours_full->state, standard_full->state);
  for (int i = 0; i < 6; ++i) {
    for (Fixture* f : {&standard, &ours}) f->match.step();
    auto standard_delta = protocol::parse_monitor_frame(standard.match.delta_monitor_frame());
    auto ours_delta = protocol::parse_monitor_frame(ours.match.delta_monitor_frame());
    ASSERT_TRUE(standard_delta.ok() && ours_delta.ok());
    EXPECT_EQ(ours_delta->nodes, std::vector<protocol::SceneNode>(standard_delta->nodes.end() - 2, standard_delta->nodes.end()));
    EXPECT_EQ(ours_delta->state, standard_delta->state);
  }
  EXPECT_EQ(ours.match.full_monitor_frame(MonitorChannel::log), standard.match.full_monitor_frame(MonitorChannel::log));
}

TEST(ServerMatch, SceneNodesWithOnlyTheirPosesMovedEqualNodesBuiltAnew) {
  // Delta frames move the last full frame's tree instead of building the scene again.
  Fixture f;
  const Settings settings;
  const sim::RobotId robot = *f.match.robot_of(f.id);
  std::vector<sim::Transform> before;
  std::vector<sim::Transform> after;
  sim::body_transforms(f.match.world(), robot, before);
  const sim::BallState ball_before = sim::ball(f.match.world());
  f.match.agent_frame(f.id, "(lle4 -1)(rae1 2)");
  f.match.trainer_frame("(ball (pos 1 1 0.5)(vel 1 0.5 0))");
  for (int i = 0; i < 5; ++i) f.match.step();
  sim::body_transforms(f.match.world(), robot, after);
  const sim::BallState ball_after = sim::ball(f.match.world());
  ASSERT_NE(before.front().position_m, after.front().position_m);
  ASSERT_NE(ball_before.position_m, ball_after.position_m);

  AgentScene scene{before, 0, 1, false};
  protocol::SceneNode moved = agent_node(scene);
  ASSERT_TRUE(move_agent_node(moved, after));
  scene.bodies = after;
  EXPECT_EQ(moved, agent_node(scene));
  protocol::SceneNode ball = ball_node(ball_before, settings.field);
  move_ball_node(ball, ball_after);
  EXPECT_EQ(ball, ball_node(ball_after, settings.field));
  // A body built or removed since is a new tree shape: nothing moved.
  EXPECT_FALSE(move_agent_node(moved, {}));
  EXPECT_EQ(moved, agent_node(scene));
  protocol::SceneNode bodiless = agent_node(AgentScene{});
  EXPECT_FALSE(move_agent_node(bodiless, after));
  EXPECT_TRUE(move_agent_node(bodiless, {}));
}

TEST(ServerMatch, TrainerCommandsActAtTheNextStepInArrivalOrder) {
  Fixture f;
  f.match.trainer_frame("(ball (pos 1 1 0.042))(ball (pos 4 -3 0.042))(playMode PlayOn)");
  EXPECT_EQ(f.match.game().play_mode(), PlayMode::before_kick_off);
  f.match.step();
  EXPECT_EQ(f.match.game().play_mode(), PlayMode::play_on);
  EXPECT_NEAR(sim::ball(f.match.world()).position_m.x(), 4.0, 0.01);
  f.match.trainer_frame("(agent (team Left)(unum 1)(move -13 0 0.4 -90))");
  f.match.step();
  const auto truth = sim::robot_truth(f.match.world(), *f.match.robot_of(f.id));
  EXPECT_NEAR(truth.torso.position_m.x(), -13.0, 0.01);
  EXPECT_NEAR(truth.torso.position_m.y(), 0.0, 0.01);
  // Yaw -90 faces +x: the body's forward axis (+y) points along global +x.
  EXPECT_NEAR(truth.torso.rotation.col(1).x(), 1.0, 0.01);
}

TEST(ServerMatch, InitFailuresLeaveTheRobotTeamlessHighAbove) {
  Match match{Settings{}};
  const AgentId a = match.connect_agent();
  const AgentId b = match.connect_agent();
  const AgentId c = match.connect_agent();
  for (AgentId id : {a, b, c}) match.agent_frame(id, "(scene rsg/agent/nao/nao.rsg)");
  match.step();
  match.agent_frame(a, "(init (unum 1)(teamname A))");
  match.agent_frame(b, "(init (unum 1)(teamname A))");  // taken
  match.agent_frame(c, "(init (unum 1)(teamname B))");
  match.step();
  EXPECT_EQ(percept_of(match, a).game_state->team, "left");
  EXPECT_FALSE(percept_of(match, b).game_state->team.has_value());
  EXPECT_EQ(percept_of(match, c).game_state->team, "right");
  EXPECT_GT(sim::robot_truth(match.world(), *match.robot_of(b)).torso.position_m.z(), 9.0);
}

TEST(ServerMatch, KickOffTimeScoreDropBallAndFullStateRequests) {
  Fixture f;
  f.match.full_monitor_frame();
  EXPECT_FALSE(f.match.needs_full_frame());
  // The time first: a kick-off running for longer than 15 s of game time ends in a drop ball.
  f.match.trainer_frame("(time 42)(kickOff Right)(score (left 2)(right 1))(reqfullstate)");
  f.match.step();
  EXPECT_EQ(f.match.game().play_mode(), PlayMode::kick_off_right);
  EXPECT_NEAR(f.match.game().game_time_s(), 42.02, 1e-9);  // set, then one step of the clock
  EXPECT_EQ(f.match.game().score_left(), 2);
  EXPECT_EQ(f.match.game().score_right(), 1);
  EXPECT_TRUE(f.match.needs_full_frame());
  const protocol::Percept p = percept_of(f.match, f.id);
  EXPECT_EQ(p.game_state->play_mode, "KickOff_Right");
  EXPECT_EQ(p.game_state->score_left, 2);
  f.match.trainer_frame("(ball (pos 14.5 1 0.042))(dropBall)");
  f.match.step();
  EXPECT_EQ(f.match.game().play_mode(), PlayMode::play_on);
  EXPECT_NEAR(sim::ball(f.match.world()).position_m.x(), 13.2, 0.02);  // out of the penalty area
}

TEST(ServerMatch, AgentActsOnlyOnAPlayerNamedByTeamAndNumberAsUpstream) {
  Fixture f;
  const auto torso_xy = [&] {
    const auto at = sim::robot_truth(f.match.world(), *f.match.robot_of(f.id)).torso.position_m;
    return std::pair{at.x(), at.y()};
  };
  const auto before = torso_xy();
  // rcssserver3d's agent command without both team and unum clears the selection, moving nobody.
  f.match.trainer_frame("(select (team Left)(unum 1))(agent (pos -2 3 0.5))(agent (team Left)(pos -2 3 0.5))");
  f.match.step();
  EXPECT_NEAR(torso_xy().first, before.first, 0.01);
  EXPECT_NEAR(torso_xy().second, before.second, 0.01);
  // On the own half: before kick-off the referee would push it back from the other one.
  f.match.trainer_frame("(agent (team Left)(unum 1)(pos -2 3 0.5))");
  f.match.step();
  EXPECT_NEAR(torso_xy().first, -2.0, 0.01);
  EXPECT_NEAR(torso_xy().second, 3.0, 0.01);
}

TEST(ServerMatch, Rcssmonitor3dsInitIsIgnoredWithoutAWarningAnUnknownCommandWithOneOncePerClient) {
  Fixture f;
  LogCapture log;
  WarnedKinds warned;
  f.match.trainer_frame("(init)", &warned);
  f.match.trainer_frame("(cheat 1)", &warned);
  f.match.trainer_frame("(cheat 2)(init)", &warned);  // the same kind again: not logged again
  f.match.step();
  const std::vector<std::string> warnings = log.warnings();
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("(cheat 1)"), std::string::npos) << warnings[0];
}

TEST(ServerMatch, AnAgentsIgnoredInputIsLoggedOncePerKindAndPredicate) {
  Fixture f;
  LogCapture log;
  for (int cycle = 0; cycle < 5; ++cycle) {
    // lle7 is a toe: robot type 0 has none.
    f.match.agent_frame(f.id, "(foo 1)(lle7 0.5)(scene rsg/agent/nao/nao.rsg)(bar 2)");
    f.match.step();
  }
  const std::vector<std::string> warnings = log.warnings();
  auto lines_with = [&](std::string_view text) {
    return std::count_if(warnings.begin(), warnings.end(),
                         [&](const std::string& line) { return line.find(text) != std::string::npos; });
  };
  EXPECT_EQ(lines_with("predicate foo"), 1);
  EXPECT_EQ(lines_with("predicate bar"), 1);
  EXPECT_EQ(lines_with("predicate lle7"), 1);
  EXPECT_EQ(lines_with("a second scene is ignored"), 1);
}

TEST(ServerMatch, AgentPosMovesAFallenRobotRigidly) {
  Fixture f;
  const sim::RobotId robot = *f.match.robot_of(f.id);
  auto torso = [&] { return sim::robot_truth(f.match.world(), robot).torso; };
  for (int cycle = 0; cycle < 300 && torso().position_m.z() >= 0.15; ++cycle) {
    f.match.agent_frame(f.id, "(lle3 -6)(rle3 -6)(lle4 6)(rle4 6)");
    f.match.step();
  }
  ASSERT_LT(torso().position_m.z(), 0.15) << "the robot did not fall";
  f.match.trainer_frame("(agent (team Left)(unum 1)(pos -2 3 0.3))");
  f.match.step();
  EXPECT_NEAR(torso().position_m.x(), -2.0, 0.05);
  // Still lying: pos keeps the tilt (move and beam would stand it up).
  EXPECT_LT(torso().rotation(2, 2), 0.5);
}

TEST(ServerMatch, AnIncapableRobotIsLiftedAndPutBesideTheFieldStillLying) {
  Settings settings;
  settings.rules.goalie_ground_max_s = settings.rules.goalie_not_standing_max_s = 0.5;
  Fixture f(settings);
  f.match.trainer_frame("(playMode PlayOn)");
  const sim::RobotId robot = *f.match.robot_of(f.id);
  auto torso = [&] { return sim::robot_truth(f.match.world(), robot).torso; };
  // Folded at the hips it falls over.
  int cycle = 0;
  for (; cycle < 300 && torso().position_m.z() >= 0.15; ++cycle) {
    f.match.agent_frame(f.id, "(lle3 -6)(rle3 -6)(lle4 6)(rle4 6)");
    f.match.step();
  }
  ASSERT_LT(torso().position_m.z(), 0.15) << "the robot did not fall";
  f.match.agent_frame(f.id, "(lle3 0)(rle3 0)(lle4 0)(rle4 0)");
  Eigen::Matrix3d lying = torso().rotation;
  bool lifted = false;
  for (int i = 0; i < 200 && !lifted; ++i) {
    lying = torso().rotation;
    f.match.step();
    lifted = torso().position_m.z() > 0.9;
  }
  ASSERT_TRUE(lifted) << "not sent off after 0.5 s on the ground";
  // One physics step of settling lies between the two.
  EXPECT_LT((torso().rotation - lying).norm(), 0.2) << "lifted rigidly, tilt kept";
  const double lying_up = lying.col(2).z();
  EXPECT_LT(lying_up, 0.7) << "the torso lies";
  for (int i = 0; i < 60 && std::abs(torso().position_m.y()) < 10.0; ++i) f.match.step();
  EXPECT_NEAR(std::abs(torso().position_m.y()), 10.5, 0.05);
  EXPECT_NEAR(torso().position_m.x(), -0.6 * (7 - 1), 0.05);
  EXPECT_LT(torso().rotation.col(2).z(), 0.7) << "placed beside the field as it was, not stood up";
}

}  // namespace
}  // namespace gaitforge::server
