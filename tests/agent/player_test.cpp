// The player behaviour's parts without a server: the ball from vision, the player file, and the
// state machine fed with percepts as the server writes them.
#include "gaitforge/agent/player.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "gaitforge/agent/ball_sight.hpp"
#include "gaitforge/agent/body_motion.hpp"
#include "gaitforge/agent/player_file.hpp"
#include "gaitforge/protocol/percept.hpp"

namespace gaitforge::agent {
namespace {

const std::filesystem::path kPlayer = std::filesystem::path(GAITFORGE_SOURCE_DIR) / "configs" / "player" / "default.toml";

protocol::Vision ball_at(double distance_m, double horizontal_deg, double vertical_deg) {
  protocol::Vision vision;
  vision.objects.push_back({"B", {distance_m, horizontal_deg, vertical_deg}});
  return vision;
}

TEST(AgentBallSight, TheRecordedStandingSightIsOneMetreAhead) {
  // rcssserver3d 0.7.3, standing, head straight: (B (pol 1.12 0.03 -26.47)); the camera is 0.54 m up.
  BallSight sight;
  sight.see(ball_at(1.12, 0.03, -26.47), 0.0, 0.0, 3.0);
  ASSERT_TRUE(sight.latest());
  EXPECT_NEAR(sight.latest()->distance_m, 1.12 * std::cos(26.47 * std::numbers::pi / 180.0), 1e-9);
  EXPECT_NEAR(sight.latest()->bearing_deg, 0.03, 1e-9);
  EXPECT_NEAR(sight.latest()->elevation_deg, -26.47, 1e-9);
  EXPECT_TRUE(sight.seen_within(3.05, 0.1));
  EXPECT_FALSE(sight.seen_within(3.2, 0.1));
}

TEST(AgentBallSight, TheNeckAnglesTurnTheCameraReadingIntoTheTorsoFrame) {
  BallSight sight;
  sight.see(ball_at(2.0, 10.0, 0.0), 90.0, 0.0, 0.0);  // head turned left: the ball is 100 deg to the left
  EXPECT_NEAR(sight.latest()->bearing_deg, 100.0, 1e-9);
  EXPECT_NEAR(sight.latest()->distance_m, 2.0, 1e-9);
  sight.see(ball_at(2.0, 0.0, 5.0), 0.0, -30.0, 0.0);  // head pitched down 30 deg: 25 deg below
  EXPECT_NEAR(sight.latest()->elevation_deg, -25.0, 1e-9);
  EXPECT_NEAR(sight.latest()->bearing_deg, 0.0, 1e-9);
  sight.see(ball_at(2.0, 0.0, 0.0), -60.0, -30.0, 0.0);  // pitch, then yaw: 60 deg to the right, 30 below
  EXPECT_NEAR(sight.latest()->bearing_deg, -60.0, 1e-9);
  EXPECT_NEAR(sight.latest()->elevation_deg, -30.0, 1e-9);
}

TEST(AgentBallSight, GroundTruthSensesWinAndTheGyroTurnsTheEstimate) {
  protocol::Vision vision = ball_at(9.0, 50.0, 0.0);
  vision.mypos_m = protocol::Vec3{1.0, 1.0, 0.54};
  vision.myorien_deg = 90.0;
  vision.ballpos_m = protocol::Vec3{0.0, 1.0, 0.04};
  BallSight sight;
  sight.see(vision, 0.0, 0.0, 0.0);
  EXPECT_NEAR(sight.latest()->distance_m, 1.0, 1e-9);
  EXPECT_NEAR(sight.latest()->bearing_deg, 90.0, 1e-9);  // facing +y, the ball at -x: to the left
  sight.turn(45.0, 1.0);  // the body turned 45 deg to the left
  EXPECT_NEAR(sight.latest()->bearing_deg, 45.0, 1e-9);
  sight.turn(-400.0, 1.0);
  EXPECT_NEAR(sight.latest()->bearing_deg, 85.0, 1e-9);  // wrapped to (-180, 180]
}

TEST(AgentPlayerFile, TheDefaultLoadsAndBadValuesNameFileLineAndKey) {
  const Expected<PlayerFile> file = load_player_file(kPlayer);
  ASSERT_TRUE(file.ok()) << file.error().message();
  EXPECT_FALSE(file->walk.gait.joints.empty());
  EXPECT_FALSE(file->turn_left.gait.joints.empty());
  EXPECT_LT(file->approach.stop_distance_m, file->approach.restart_distance_m);

  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gaitforge-player-file-test";
  std::filesystem::create_directories(dir);
  auto write = [&](const std::string& text) {
    std::ofstream(dir / "p.toml") << text;
    return load_player_file(dir / "p.toml");
  };
  const std::string gaits = "[gaits]\nwalk = \"" + (kPlayer.parent_path() / "../gaits/walk-2h-best.toml").string() +
                            "\"\nturn_left = \"" + (kPlayer.parent_path() / "../gaits/turn-left-best.toml").string() +
                            "\"\nturn_right = \"" + (kPlayer.parent_path() / "../gaits/turn-right-best.toml").string() + "\"\n";
  EXPECT_TRUE(write(gaits).ok());
  Expected<PlayerFile> bad = write(gaits + "[approach]\nstop_distance_m = 0.9\n");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message().find("restart_distance_m: must be more than stop_distance_m"), std::string::npos)
      << bad.error().message();
  bad = write(gaits + "[approach]\nwalk_fade_s = 0\n");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message().find("approach.walk_fade_s: must be > 0"), std::string::npos) << bad.error().message();
  bad = write(gaits + "[approach]\nstop_m = 0.3\n");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message().find("p.toml:6: approach.stop_m: unknown key"), std::string::npos) << bad.error().message();
  bad = write("[gaits]\nwalk = \"nowhere.toml\"\n");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message().find("gaits.walk"), std::string::npos) << bad.error().message();
  bad = write(gaits + "[motions]\ngetup_front = \"" + (kPlayer.parent_path() / "../gaits/walk-2h-best.toml").string() + "\"\n");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message().find("not a keyframe motion"), std::string::npos) << bad.error().message();
  std::filesystem::remove_all(dir);
}

TEST(AgentPlayerFile, ARobotTypesOwnGetupsReplaceOnlyTheSidesItNames) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gaitforge-player-getups-test";
  std::filesystem::create_directories(dir);
  const std::filesystem::path configs = kPlayer.parent_path().parent_path();
  auto quoted = [&](const std::string& relative) { return "\"" + (configs / relative).string() + "\"\n"; };
  std::ofstream(dir / "p.toml") << "[gaits]\nwalk = " << quoted("gaits/walk-2h-best.toml")
                                << "turn_left = " << quoted("gaits/turn-left-best.toml")
                                << "turn_right = " << quoted("gaits/turn-right-best.toml")
                                << "[motions]\ngetup_front = " << quoted("motions/getup-front.toml")
                                << "getup_back = " << quoted("motions/getup-back.toml")
                                << "[motions.type3]\ngetup_back = " << quoted("motions/lay-down-back.toml");
  const Expected<PlayerFile> file = load_player_file(dir / "p.toml");
  ASSERT_TRUE(file.ok()) << file.error().message();
  const KeyframeMotion front = *load_gait_file(configs / "motions/getup-front.toml")->motion;
  const KeyframeMotion back = *load_gait_file(configs / "motions/getup-back.toml")->motion;
  const KeyframeMotion lay_down_back = *load_gait_file(configs / "motions/lay-down-back.toml")->motion;
  auto same = [](const std::optional<KeyframeMotion>& motion, const KeyframeMotion& expected) {
    if (!motion || motion->keyframes.size() != expected.keyframes.size()) return false;
    for (std::size_t i = 0; i < expected.keyframes.size(); ++i) {
      if (motion->keyframes[i].duration_s != expected.keyframes[i].duration_s) return false;
    }
    return true;
  };
  ASSERT_NE(back.keyframes.size(), lay_down_back.keyframes.size());  // so that `same` tells them apart
  for (int type = 0; type < nao::kRobotTypeCount; ++type) {
    EXPECT_TRUE(same(file->getup_of_type(type).front, front)) << "type " << type;
    EXPECT_TRUE(same(file->getup_of_type(type).back, type == 3 ? lay_down_back : back)) << "type " << type;
  }
  EXPECT_THROW(static_cast<void>(file->getup_of_type(nao::kRobotTypeCount)), std::out_of_range);

  std::ofstream(dir / "p.toml", std::ios::app) << "getup_side = " << quoted("motions/getup-back.toml");
  const Expected<PlayerFile> bad = load_player_file(dir / "p.toml");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message().find("motions.type3.getup_side: unknown key"), std::string::npos) << bad.error().message();
  std::filesystem::remove_all(dir);
}

TEST(AgentBodyMotion, TheWalksHeadingControlSteersTowardTheCommandedHeadingAfterTheRamp) {
  const Expected<PlayerFile> file = load_player_file(kPlayer);
  ASSERT_TRUE(file.ok()) << file.error().message();
  ASSERT_FALSE(file->walk.heading.terms.empty());
  const double gain = file->walk.heading.terms.front().gain_deg_per_deg;
  ASSERT_GT(gain, 0.0);
  const JointAngles standing{};
  BodyMotion steered, straight;
  steered.start(&file->walk, 0.0, 1.0, standing);
  straight.start(&file->walk, 0.0, 1.0, standing);
  const int hip_roll = nao::index(nao::JointId::l_hip_roll);
  JointAngles next{}, after{}, next_straight{}, after_straight{};
  for (double t = 0.02; t < 1.5; t += 0.02) {
    steered.update(0.0, 0.02);
    straight.update(0.0, 0.02);
    steered.heading().command_heading_deg(10.0);
    steered.targets_deg(t, 0.02, Eigen::Vector3d::Zero(), next, after);
    straight.targets_deg(t, 0.02, Eigen::Vector3d::Zero(), next_straight, after_straight);
    const double expected = t < 1.0 ? 0.0 : gain * 10.0;  // the ramp is open loop
    EXPECT_NEAR(next[hip_roll] - next_straight[hip_roll], expected, 1e-9) << t;
    EXPECT_NEAR(after[hip_roll] - after_straight[hip_roll], expected, 1e-9) << t;
  }
  // A new start (another gait or standing) resets the estimate and the command.
  steered.start(nullptr, 2.0, 1.0, standing);
  EXPECT_EQ(steered.heading().commanded_heading_deg(), 0.0);
  EXPECT_FALSE(steered.heading().steers());
}

// Feeds the player percepts as rcssserver3d writes them: standing, a play mode, a ball sighting.
class AgentPlayerStates : public ::testing::Test {
 protected:
  void SetUp() override {
    Expected<PlayerFile> file = load_player_file(kPlayer);
    ASSERT_TRUE(file.ok()) << file.error().message();
    player_.emplace(PlayerConfig{"gaitforge", 3, 0, std::array<double, 3>{-4.0, 1.0, 0.0}, std::move(*file)});
  }

  // One cycle; `ball` (distance, horizontal deg) is seen when given.
  CycleOutput cycle(const std::string& play_mode, std::optional<std::pair<double, double>> ball = std::nullopt,
                    protocol::Vec3 acc = {0.0, 0.0, 9.81}) {
    protocol::Percept p;
    time_s_ += 0.02;
    p.time_s = time_s_;
    p.game_state = protocol::GameState{};
    p.game_state->play_mode = play_mode;
    if (first_gs_) {
      p.game_state->unum = 3;
      p.game_state->team = "left";
      first_gs_ = false;
    }
    p.acc = protocol::Accelerometer{"torso", acc};
    p.gyro = protocol::GyroRate{};
    p.joints.push_back({"hj1", 0.0});
    p.joints.push_back({"hj2", 0.0});
    if (ball) p.vision = ball_at(ball->first, ball->second, -20.0);
    std::string frame;
    protocol::write_percept(p, frame);
    Expected<CycleOutput> out = player_->on_percept(frame);
    EXPECT_TRUE(out.ok()) << (out.ok() ? "" : out.error().message());
    return out.ok() ? *out : CycleOutput{};
  }

  std::optional<Player> player_;
  double time_s_ = 0.0;
  bool first_gs_ = false;
};

TEST_F(AgentPlayerStates, ItBeamsAfterInitAndHoldsStillBeforeKickOff) {
  EXPECT_NE(player_->opening_frame().find("(scene rsg/agent/nao/nao.rsg)"), std::string::npos);
  EXPECT_NE(cycle("BeforeKickOff").agent_frame.find("(init (unum 3)(teamname gaitforge))"), std::string::npos);
  first_gs_ = true;
  const CycleOutput beamed = cycle("BeforeKickOff");
  EXPECT_NE(beamed.agent_frame.find("(beam -4 1 0)"), std::string::npos) << beamed.agent_frame;
  for (int i = 0; i < 100; ++i) {
    const CycleOutput held = cycle("BeforeKickOff", std::pair{3.0, 0.0});
    EXPECT_EQ(player_->state(), PlayerState::waiting);
    EXPECT_NE(held.agent_frame.find("(he1 0)(he2 0)"), std::string::npos) << held.agent_frame;
    EXPECT_EQ(held.agent_frame.find("(beam"), std::string::npos);
  }
}

TEST_F(AgentPlayerStates, ItSearchesTurnsTowardTheBallWalksAndFalls) {
  cycle("BeforeKickOff");
  first_gs_ = true;
  cycle("BeforeKickOff");
  cycle("PlayOn");
  EXPECT_EQ(player_->state(), PlayerState::searching);
  // Not seen for the search time: the body turns as well.
  for (int i = 0; i < 160; ++i) cycle("PlayOn");
  EXPECT_EQ(player_->state(), PlayerState::turning_right);
  // Seen 100 deg to the left: stand (the turn fades out), then turn left.
  cycle("PlayOn", std::pair{4.0, 100.0});
  for (int i = 0; i < 80 && player_->state() != PlayerState::turning_left; ++i) cycle("PlayOn", std::pair{4.0, 100.0});
  EXPECT_EQ(player_->state(), PlayerState::turning_left);
  // Ahead: stand, then walk.
  for (int i = 0; i < 100 && player_->state() != PlayerState::walking; ++i) cycle("PlayOn", std::pair{4.0, 2.0});
  EXPECT_EQ(player_->state(), PlayerState::walking);
  // Close: at the ball.
  cycle("PlayOn", std::pair{0.15, 2.0});
  EXPECT_EQ(player_->state(), PlayerState::at_ball);
  // Lying on the back (the accelerometer's y reads +g): fallen, then, having lain 0.5 s, the
  // file's back get-up.
  for (int i = 0; i < 20; ++i) cycle("PlayOn", std::nullopt, {0.0, 9.81, 0.0});
  EXPECT_EQ(player_->state(), PlayerState::fallen);
  for (int i = 0; i < 10; ++i) cycle("PlayOn", std::nullopt, {0.0, 9.81, 0.0});
  EXPECT_EQ(player_->state(), PlayerState::getting_up);
  // A goal: hold still.
  cycle("Goal_Left");
  EXPECT_EQ(player_->state(), PlayerState::waiting);
  cycle("GameOver");
  EXPECT_TRUE(player_->done());
}

}  // namespace
}  // namespace gaitforge::agent
