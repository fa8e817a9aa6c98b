// The player behaviour's parts without a server: the ball and teammates from vision, the player file,
// the get-up decisions, and the state machine fed with percepts as the server writes them.
#include "gaitforge/agent/player.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "gaitforge/agent/ball_sight.hpp"
#include "gaitforge/agent/body_motion.hpp"
#include "gaitforge/agent/player_file.hpp"
#include "gaitforge/agent/teammate_sight.hpp"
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

// A player entry with a head and a foot seen at (distance, horizontal deg) from the camera, level with it.
protocol::SeenPlayer player_at(const std::string& team, int unum, double distance_m, double horizontal_deg) {
  return {team, unum, {{"head", {distance_m, horizontal_deg, 0.0}}, {"lfoot", {distance_m, horizontal_deg, 0.0}}}};
}

TEST(AgentTeammateSight, OnlyOwnTeamsOtherPlayersCountAndTheGyroTurnsThem) {
  protocol::Vision vision;
  vision.players.push_back(player_at("gaitforge", 3, 0.3, 0.0));  // the robot's own feet
  vision.players.push_back(player_at("others", 5, 2.0, 0.0));
  vision.players.push_back(player_at("gaitforge", 7, 2.0, 10.0));
  vision.players.push_back({"gaitforge", 8, {{"head", {2.0, 0.0, 0.0}}, {"rfoot", {2.0, 40.0, 0.0}}}});
  TeammateSight sight;
  sight.see(vision, "gaitforge", 3, 90.0, 0.0, 1.0);  // head turned left
  ASSERT_EQ(sight.seen().size(), 2u);
  EXPECT_EQ(sight.seen()[0].unum, 7);
  EXPECT_NEAR(sight.seen()[0].bearing_deg, 100.0, 1e-9);
  EXPECT_NEAR(sight.seen()[0].distance_m, 2.0, 1e-9);
  EXPECT_NEAR(sight.seen()[1].bearing_deg, 110.0, 1e-9);  // the mean of its parts: 20 deg to the left of the camera
  EXPECT_NEAR(sight.seen()[1].distance_m, 2.0 * std::cos(20.0 * std::numbers::pi / 180.0), 1e-9);
  EXPECT_EQ(sight.seen()[0].seen_at_s, 1.0);
  sight.turn(50.0, 1.0);
  EXPECT_NEAR(sight.seen()[0].bearing_deg, 50.0, 1e-9);
  vision.players = {player_at("gaitforge", 7, 1.0, 0.0)};  // a new sighting replaces the old
  sight.see(vision, "gaitforge", 3, 0.0, 0.0, 2.0);
  ASSERT_EQ(sight.seen().size(), 2u);
  EXPECT_NEAR(sight.seen()[0].distance_m, 1.0, 1e-9);
  EXPECT_EQ(sight.seen()[0].seen_at_s, 2.0);
  sight.forget();
  EXPECT_TRUE(sight.seen().empty());
}

TEST(AgentTeammateSight, TeammatesNearerToTheBallByTheMarginPushTheRobotBack) {
  const TeammateSettings settings{1.5, 1.0, 0.3, 1.0};
  const BallEstimate ball{2.0, 0.0, -20.0, 5.0};  // 2 m straight ahead
  auto nearer = [&](const std::vector<SeenTeammate>& teammates, double now_s = 5.0) {
    return teammates_nearer_to_ball(ball, teammates, now_s, settings);
  };
  // Beside the ball, `left_m` to its left: 1.8 m from it is 0.2 m nearer than us (not by the margin: both go).
  auto beside = [](double left_m) {
    return SeenTeammate{4, std::hypot(2.0, left_m), std::atan2(left_m, 2.0) * 180.0 / std::numbers::pi, 5.0};
  };
  EXPECT_EQ(nearer({}), 0);
  EXPECT_EQ(nearer({{4, 2.0, 10.0, 5.0}}), 1);   // 0.35 m from the ball
  EXPECT_EQ(nearer({{4, 2.0, 90.0, 5.0}}), 0);   // 2.83 m from it, to the left of us
  EXPECT_EQ(nearer({beside(1.8)}), 0);
  EXPECT_EQ(nearer({beside(1.65)}), 1);
  EXPECT_EQ(nearer({{4, 2.3, 180.0, 5.0}}), 0);  // behind us
  EXPECT_EQ(nearer({{4, 2.0, 10.0, 3.9}}), 0);   // seen too long ago
  EXPECT_EQ(nearer({{4, 2.0, 10.0, 4.0}}), 1);   // just within remember_s
  EXPECT_EQ(nearer({beside(1.65), {9, 2.0, -2.0, 5.0}, {6, 1.0, 0.0, 5.0}, {7, 4.0, 0.0, 5.0}}), 3);  // 7: 2 m beyond the ball
  // The first nearer teammate: the hold distance; each further one: the spacing farther.
  EXPECT_DOUBLE_EQ(hold_distance_m(1, settings), 1.5);
  EXPECT_DOUBLE_EQ(hold_distance_m(3, settings), 3.5);
}

TEST(AgentPlayerGetup, ItStartsOnceTheRobotLiesStillWithinItsTimeLimits) {
  const GetupTiming timing{10.0, 0.1, 0.2, 1.5};
  EXPECT_FALSE(lies_still_enough(0.1, 0.1, timing));  // too soon after the fall
  EXPECT_TRUE(lies_still_enough(0.2, 0.2, timing));
  EXPECT_FALSE(lies_still_enough(0.5, 0.04, timing));  // still rolling
  EXPECT_TRUE(lies_still_enough(0.5, 0.1, timing));
  EXPECT_TRUE(lies_still_enough(1.5, 0.0, timing));    // never still: at the latest
  EXPECT_FALSE(lies_still_enough(0.05, 3.0, GetupTiming{10.0, 0.1, 0.0, 1.5}));  // still before the fall does not count
}

TEST(AgentPlayerGetup, EverySecondRetryPlaysTheOtherSidesMotionWhenAsked) {
  const Expected<PlayerFile> file = load_player_file(kPlayer);
  ASSERT_TRUE(file.ok()) << file.error().message();
  const GetupMotions& both = file->getup_of_type(0);
  GetupTiming alternate{};
  alternate.alternate_after_failure = true;
  for (const bool on_front : {true, false}) {
    EXPECT_EQ(plays_front_motion(on_front, 0, alternate, both), on_front);
    EXPECT_EQ(plays_front_motion(on_front, 1, alternate, both), !on_front);
    EXPECT_EQ(plays_front_motion(on_front, 2, alternate, both), on_front);
    EXPECT_EQ(plays_front_motion(on_front, 1, GetupTiming{}, both), on_front);  // not asked
  }
  const GetupMotions front_only{both.front, std::nullopt};
  EXPECT_TRUE(plays_front_motion(true, 1, alternate, front_only));  // no other motion to play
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
  // Each bad file and what its error says.
  const std::vector<std::pair<std::string, std::string>> bad_files{
      {gaits + "[approach]\nstop_distance_m = 0.9\n", "restart_distance_m: must be more than stop_distance_m"},
      {gaits + "[approach]\nwalk_fade_s = 0\n", "approach.walk_fade_s: must be > 0"},
      {gaits + "[getup]\nlie_at_least_s = 2\n", "getup.lie_at_most_s: must be at least lie_at_least_s"},
      {gaits + "[teammates]\nhold_distance_m = 0.3\n", "teammates.hold_distance_m: must be at least approach.stop_distance_m"},
      {gaits + "[teammates]\nhold_spacing_m = -1\n", "teammates.hold_spacing_m: must be >= 0"},
      {gaits + "[teammates]\nnearer_by_m = -0.1\n", "teammates.nearer_by_m: must be >= 0"},
      {gaits + "[approach]\nstop_m = 0.3\n", "p.toml:6: approach.stop_m: unknown key"},
      {"[gaits]\nwalk = \"nowhere.toml\"\n", "gaits.walk"},
      {gaits + "[motions]\ngetup_front = \"" + (kPlayer.parent_path() / "../gaits/walk-2h-best.toml").string() + "\"\n",
       "not a keyframe motion"},
  };
  for (const auto& [text, expected] : bad_files) {
    const Expected<PlayerFile> bad = write(text);
    ASSERT_FALSE(bad.ok()) << text;
    EXPECT_NE(bad.error().message().find(expected), std::string::npos) << bad.error().message();
  }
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
                    protocol::Vec3 acc = {0.0, 0.0, 9.81}, const std::vector<protocol::SeenPlayer>& players = {}) {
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
    p.gyro->rate_deg_s = gyro_deg_s_;
    p.joints.push_back({"hj1", 0.0});
    p.joints.push_back({"hj2", 0.0});
    if (ball) {
      p.vision = ball_at(ball->first, ball->second, -20.0);
      p.vision->players = players;
    }
    std::string frame;
    protocol::write_percept(p, frame);
    Expected<CycleOutput> out = player_->on_percept(frame);
    EXPECT_TRUE(out.ok()) << (out.ok() ? "" : out.error().message());
    return out.ok() ? *out : CycleOutput{};
  }

  std::optional<Player> player_;
  protocol::Vec3 gyro_deg_s_{0.0, 0.0, 0.0};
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
  // Lying on the back (the accelerometer's y reads +g) and still rolling: fallen; once the gyro
  // has read still for [getup] still_for_s, the file's back get-up.
  const GetupTiming timing = load_player_file(kPlayer)->getup_timing;  // a copy: the loaded file is a temporary
  gyro_deg_s_ = {0.0, 2.0 * timing.still_below_deg_s, 0.0};
  for (int i = 0; i < 10 && player_->state() != PlayerState::fallen; ++i) cycle("PlayOn", std::nullopt, {0.0, 9.81, 0.0});
  ASSERT_EQ(player_->state(), PlayerState::fallen);
  for (double t = 0.0; t < timing.lie_at_least_s + 0.1; t += 0.02) cycle("PlayOn", std::nullopt, {0.0, 9.81, 0.0});
  EXPECT_EQ(player_->state(), PlayerState::fallen);
  gyro_deg_s_ = {0.0, 0.5 * timing.still_below_deg_s, 0.0};
  const long still_cycles = std::lround(timing.still_for_s / 0.02);
  for (long i = 1; i < still_cycles; ++i) cycle("PlayOn", std::nullopt, {0.0, 9.81, 0.0});
  EXPECT_EQ(player_->state(), PlayerState::fallen);
  cycle("PlayOn", std::nullopt, {0.0, 9.81, 0.0});
  EXPECT_EQ(player_->state(), PlayerState::getting_up);
  // A goal: hold still.
  cycle("Goal_Left");
  EXPECT_EQ(player_->state(), PlayerState::waiting);
  cycle("GameOver");
  EXPECT_TRUE(player_->done());
}

TEST_F(AgentPlayerStates, ItStandsBackWhileItSeesATeammateNearerToTheBall) {
  cycle("BeforeKickOff");
  first_gs_ = true;
  cycle("BeforeKickOff");
  cycle("PlayOn");
  for (int i = 0; i < 100 && player_->state() != PlayerState::walking; ++i) cycle("PlayOn", std::pair{3.0, 0.0});
  ASSERT_EQ(player_->state(), PlayerState::walking);
  // 1.3 m from the ball (inside the hold distance, outside the stop distance): alone, it walks on.
  const std::pair ball{1.4, 0.0};
  for (int i = 0; i < 10; ++i) cycle("PlayOn", ball);
  EXPECT_EQ(player_->state(), PlayerState::walking);
  // A teammate at the ball (and one of the other team, who does not count): it stands and stays.
  const std::vector<protocol::SeenPlayer> at_ball{player_at("gaitforge", 5, 1.4, 3.0), player_at("others", 2, 1.4, -3.0)};
  cycle("PlayOn", ball, {0.0, 0.0, 9.81}, at_ball);
  EXPECT_EQ(player_->state(), PlayerState::at_ball);
  for (int i = 0; i < 200; ++i) cycle("PlayOn", ball, {0.0, 0.0, 9.81}, at_ball);
  EXPECT_EQ(player_->state(), PlayerState::at_ball);
  // Only the other team's player there: once the teammate is forgotten, it goes for the ball.
  const std::vector<protocol::SeenPlayer> opponent{at_ball[1]};
  for (int i = 0; i < 100 && player_->state() != PlayerState::walking; ++i) cycle("PlayOn", ball, {0.0, 0.0, 9.81}, opponent);
  EXPECT_EQ(player_->state(), PlayerState::walking);
}

}  // namespace
}  // namespace gaitforge::agent
