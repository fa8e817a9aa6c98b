// Game state and the referee's play-mode rules (WORLD.md §5), as plain logic over plain data:
// the server hands in what the world looks like after a physics step and applies the orders
// that come back. No sockets, no physics.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "gaitforge/server/play_mode.hpp"
#include "gaitforge/server/settings.hpp"

namespace gaitforge::server {

struct PlayerOnField {
  TeamSide side = TeamSide::none;
  int unum = 0;
  Eigen::Vector3d torso_m = Eigen::Vector3d::Zero();
};

struct BallTouch {
  TeamSide side = TeamSide::none;
  int unum = 0;
};

// The world after a physics step, as the referee needs it. Only players with a team.
struct FieldView {
  Eigen::Vector3d ball_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d ball_velocity_m_s = Eigen::Vector3d::Zero();
  std::vector<PlayerOnField> players;
  std::vector<BallTouch> touches;  // robots in contact with the ball in the last step
};

// Move a player's torso horizontally to `xy_m` (height and heading kept).
struct PlayerMove {
  TeamSide side = TeamSide::none;
  int unum = 0;
  Eigen::Vector2d xy_m = Eigen::Vector2d::Zero();
};

// What the server must do to the world: put the ball at rest somewhere, move players.
struct RefereeOrders {
  std::optional<Eigen::Vector3d> ball_m;
  std::vector<PlayerMove> moves;
};

class Game {
 public:
  Game(const RuleSettings& rules, const FieldSettings& field);

  PlayMode play_mode() const { return mode_; }
  double game_time_s() const { return time_s_; }
  int half() const { return half_; }
  int score_left() const { return score_left_; }
  int score_right() const { return score_right_; }

  // One cycle after the physics step: the clock runs (except in BeforeKickOff and GameOver),
  // then, with the referee on, the rules of the current play mode.
  RefereeOrders update(const FieldView& view, double step_s);

  // Trainer commands (PROTOCOL.md §8.4).
  void set_play_mode(PlayMode mode);
  // `team` none: the first kick-off of a half by the rule (left first, the other team in the
  // second half), later ones by `coin_toss_left`.
  RefereeOrders kick_off(TeamSide team, bool coin_toss_left);
  RefereeOrders drop_ball(const FieldView& view);
  void set_game_time(double time_s) { time_s_ = time_s; }
  void set_score(int left, int right);

  // The (pass) effector: true (and the play mode becomes pass_<side>) if every condition of
  // PROTOCOL.md §5.7 holds.
  bool request_pass(TeamSide side, const Eigen::Vector3d& torso_m, const FieldView& view);

 private:
  void enter(PlayMode mode);
  double time_in_mode_s() const { return time_s_ - mode_since_s_; }
  void update_clock(double step_s);
  void note_touches(const FieldView& view);
  RefereeOrders before_kick_off(const FieldView& view) const;
  RefereeOrders during_kick_off(const FieldView& view);
  RefereeOrders during_set_piece(const FieldView& view);
  RefereeOrders during_goal_pause(const FieldView& view);
  RefereeOrders during_play(const FieldView& view);
  RefereeOrders during_pass_mode(const FieldView& view);
  // Goal or ball out: the new play mode and the ball placement; nullopt while the ball is in.
  std::optional<RefereeOrders> judge_ball(const FieldView& view);
  void keep_on_own_half(const FieldView& view, TeamSide kicking, RefereeOrders& orders) const;
  void clear_around_ball(const FieldView& view, const Eigen::Vector3d& ball, TeamSide keep_away,
                         RefereeOrders& orders) const;
  Eigen::Vector3d centre_ball() const;

  RuleSettings rules_;
  FieldSettings field_;
  PlayMode mode_ = PlayMode::before_kick_off;
  double time_s_ = 0.0;
  double mode_since_s_ = 0.0;
  int half_ = 1;
  int score_left_ = 0;
  int score_right_ = 0;
  int kick_offs_this_half_ = 0;
  TeamSide first_kick_off_ = TeamSide::left;
  BallTouch last_touch_;
  Eigen::Vector3d ball_in_field_m_ = Eigen::Vector3d::Zero();  // last position inside the field
  std::optional<Eigen::Vector3d> set_piece_ball_m_;  // where a set piece holds the ball
  double waited_before_kick_off_s_ = 0.0;
  double pass_ended_at_s_[2] = {-1e9, -1e9};  // per side, left then right
};

}  // namespace gaitforge::server
