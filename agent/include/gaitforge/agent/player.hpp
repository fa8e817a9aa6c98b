// The player behaviour (gaitforge-agent --behaviour player): a state machine that plays in a
// game without a trainer. Scene, init, optional beam (again whenever the play mode allows one);
// it holds still while the play mode forbids motion (BeforeKickOff, Goal_Left/Right, GameOver).
// Then it searches for the ball in See with its head (and its body after a while), turns on the
// spot toward it with the turn gaits, walks to it with the walk gait and stands within the stop
// distance, the walk's heading control steering toward it. A fall is read from the accelerometer; once the robot lies still it plays the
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
#include "gaitforge/protocol/percept.hpp"

namespace gaitforge::agent {

struct PlayerConfig {
  std::string team_name = "gaitforge";
  int unum = 1;  // 0: the lowest free number
  int robot_type = 0;
  std::optional<std::array<double, 3>> beam;  // x m, y m, rot deg (own team frame)
  PlayerFile file;
};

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
  std::optional<double> upright_since_s_;  // fallen: when the accelerometer last showed upright
};

}  // namespace gaitforge::agent
