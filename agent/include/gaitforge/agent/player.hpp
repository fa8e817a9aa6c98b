// The player behaviour (gaitforge-agent --behaviour player): a state machine that plays in a
// game without a trainer. Scene, init, optional beam (again whenever the play mode allows one);
// it holds still while the play mode forbids motion (BeforeKickOff, Goal_Left/Right, GameOver).
// Then it searches for the ball in See with its head (and its body after a while), turns on the
// spot toward it with the turn gaits, walks to it with the walk gait and stands within the stop
// distance, the walk's heading control steering toward it, or farther (the player file's
// [teammates] hold distance) while it sees a teammate nearer to the ball: players who walk into
// the crowd at the ball fall over each other. A fall is read from the accelerometer; once the robot lies still it plays the
// player file's get-up motion for the side it lies on (without one it holds still until upright).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "gaitforge/agent/agent_program.hpp"
#include "gaitforge/agent/ball_sight.hpp"
#include "gaitforge/agent/body_motion.hpp"
#include "gaitforge/agent/head_aim.hpp"
#include "gaitforge/agent/joint_controller.hpp"
#include "gaitforge/agent/motion_player.hpp"
#include "gaitforge/agent/player_file.hpp"
#include "gaitforge/agent/teammate_sight.hpp"
#include "gaitforge/protocol/percept.hpp"

namespace gaitforge::agent {

struct PlayerConfig {
  std::string team_name = "gaitforge";
  int unum = 1;  // 0: the lowest free number
  int robot_type = 0;
  std::optional<std::array<double, 3>> beam;  // x m, y m, rot deg (own team frame)
  PlayerFile file;
};

// Whether a player that has lain `lain_s` since its fall (or its last get-up) and read the gyro
// still for the last `still_s` starts its get-up ([getup] in the player file).
bool lies_still_enough(double lain_s, double still_s, const GetupTiming& timing);

// Whether a robot lying on its front (`on_front`) or back plays the front get-up after
// `failed_getups` failed ones in a row: its side's, or with alternate_after_failure every second
// retry the other side's (when the file has one).
bool plays_front_motion(bool on_front, int failed_getups, const GetupTiming& timing, const GetupMotions& getups);

enum class PlayerState { connecting, awaiting_init, waiting, searching, turning_left, turning_right, walking, at_ball, fallen, getting_up, done };
std::string_view to_string(PlayerState state);

class Player : public AgentProgram {
 public:
  explicit Player(PlayerConfig config);

  std::string opening_frame() const override;
  // Errors: a percept that does not parse, a refused init.
  Expected<CycleOutput> on_percept(std::string_view frame) override;
  Status on_monitor_frame(std::string_view) override { return success(); }  // a player has no monitor

  bool done() const override { return state_ == PlayerState::done; }
  std::string_view phase_name() const override { return to_string(state_); }
  int percepts() const override { return percepts_; }

  PlayerState state() const { return state_; }
  const BallSight& ball() const { return ball_; }
  const TeammateSight& teammates() const { return teammates_; }

 private:
  void read_percept(CycleOutput& out);
  Status advance(CycleOutput& out);
  void play();
  void recover();
  void approach(const BallEstimate& ball);
  void enter(PlayerState state);
  bool tilted_over() const;
  void compose(CycleOutput& out);

  PlayerConfig config_;
  JointController controller_;
  BallSight ball_;
  TeammateSight teammates_;
  HeadAim head_;
  BodyMotion body_;
  MotionPlayer getup_;
  protocol::Percept percept_;
  PlayerState state_ = PlayerState::connecting;
  int percepts_ = 0;
  int state_started_at_ = 0;  // percept count when the state began
  double now_s_ = 0.0;
  double state_started_at_s_ = 0.0;
  double standing_after_s_ = 0.0;  // searching, at the ball: the ramp or fade into standing takes this long
  std::optional<double> last_percept_s_;
  std::optional<int> unum_;
  std::string play_mode_;

  JointAngles measured_deg_{};
  JointVelocities velocity_rad_s_{};
  Eigen::Vector3d gyro_deg_s_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d smoothed_acc_ = Eigen::Vector3d(0, 0, 9.81);
  int teammates_nearer_ = 0;  // to the ball than the robot
  std::optional<double> upright_since_s_;  // fallen: when the accelerometer last showed upright
  int failed_getups_ = 0;                   // since the robot was last up
  double still_since_s_ = 0.0;              // the gyro has read below [getup] still_below_deg_s since
};

}  // namespace gaitforge::agent
