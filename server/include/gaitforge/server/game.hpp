// Game state and the referee (WORLD.md §5), as plain logic over plain data: the server hands in
// what the world looks like after a physics step and applies the orders that come back. The
// play-mode rules are here; fouls, scoring restrictions and safe repositioning have their own
// files. No sockets, no physics.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "gaitforge/server/field_view.hpp"
#include "gaitforge/server/fouls.hpp"
#include "gaitforge/server/play_mode.hpp"
#include "gaitforge/server/scoring_rules.hpp"
#include "gaitforge/server/settings.hpp"

namespace gaitforge::server {

class Game {
 public:
  Game(const RuleSettings& rules, const FieldSettings& field, double step_s = 0.02);

  PlayMode play_mode() const { return mode_; }
  double game_time_s() const { return time_s_; }
  int half() const { return half_; }
  int score_left() const { return score_left_; }
  int score_right() const { return score_right_; }

  // One cycle after the physics step: the clock runs (except in BeforeKickOff and GameOver),
  // then, with the referee on, the rules of the current play mode and the fouls. Every move
  // that comes back is already safely repositioned.
  RefereeOrders update(const FieldView& view, double step_s);

  // Trainer commands (PROTOCOL.md §8.4).
  void set_play_mode(PlayMode mode);
  // `team` none: the first kick-off of a half by the rule (left first, the other team in the
  // second half), later ones by `coin_toss_left`.
  RefereeOrders kick_off(TeamSide team, bool coin_toss_left);
  // Every move safely repositioned, as update's.
  RefereeOrders drop_ball(const FieldView& view);
  void set_game_time(double time_s) { time_s_ = time_s; }
  void set_score(int left, int right);

  // The (pass) effector: true (and the play mode becomes pass_<side>) if every condition of
  // PROTOCOL.md §5.7 holds.
  bool request_pass(TeamSide side, const Eigen::Vector3d& torso_m, const FieldView& view);

  // The trainer's (repos): the player goes beside the field as after a send-off (PROTOCOL.md
  // §8.4), safely placed; nothing if the player is not in the view.
  RefereeOrders repos(const FieldView& view, TeamSide side, int unum);

  // What monitors see as pass_mode_score_wait_left/right (PROTOCOL.md §8.2).
  std::optional<double> pass_mode_score_wait_s(TeamSide side) const;

 private:
  void enter(PlayMode mode);
  double time_in_mode_s() const { return time_s_ - mode_since_s_; }
  void update_clock(double step_s);
  RefereeOrders before_kick_off(const FieldView& view) const;
  RefereeOrders during_kick_off(const FieldView& view);
  RefereeOrders during_set_piece(const FieldView& view);
  RefereeOrders during_goal_pause(const FieldView& view);
  RefereeOrders during_play(const FieldView& view);
  RefereeOrders during_pass_mode(const FieldView& view);
  RefereeOrders play_mode_rules(const FieldView& view, double step_s);
  // PlayOn and pass modes: the kick taker's second touch, goals and the ball leaving the field.
  std::optional<RefereeOrders> judge_play(const FieldView& view);
  // Goal or ball out: the new play mode and the ball placement; nullopt while the ball is in.
  std::optional<RefereeOrders> judge_ball(const FieldView& view);
  RefereeOrders award_goal_kick(TeamSide team);
  RefereeOrders award_corner_kick(TeamSide team, double ball_y_m);
  RefereeOrders award_free_kick(TeamSide team, const Eigen::Vector3d& ball_m);
  // Safe repositioning of every move, in order; the foul judge learns who was moved.
  RefereeOrders finalise(const FieldView& view, RefereeOrders orders);
  RefereeOrders drop_ball_orders(const FieldView& view);  // not yet finalised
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
  Eigen::Vector3d ball_in_field_m_ = Eigen::Vector3d::Zero();  // last position inside the field
  std::optional<Eigen::Vector3d> set_piece_ball_m_;  // where a set piece holds the ball
  double waited_before_kick_off_s_ = 0.0;
  FoulJudge fouls_;
  ScoringRules scoring_;
};

}  // namespace gaitforge::server
