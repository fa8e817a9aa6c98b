// Who may score, and what a goal against the rules becomes (WORLD.md §5.4, §5.5, §5.9): the
// indirect kick-off, goals straight from indirect kicks and own goals straight from any kick, the
// kick taker's second touch, and the pass-mode score wait. Plain state fed by the game.
#pragma once

#include <optional>

#include <Eigen/Core>

#include "gaitforge/server/field_view.hpp"
#include "gaitforge/server/settings.hpp"

namespace gaitforge::server {

struct GoalVerdict {
  enum class Kind { counted, goal_kick, corner_kick };
  Kind kind = Kind::counted;
  TeamSide team = TeamSide::none;  // who gets the goal kick or corner kick
};

class ScoringRules {
 public:
  ScoringRules(const RuleSettings& rules, const FieldSettings& field);

  // First in every cycle (referee or not): the last ball toucher, and whether the kick-off team
  // may score again (the ball touched an opponent, or a teammate outside the centre circle).
  void note_touches(const FieldView& view, double time_s);

  // Every cycle of a kick-off, and of a set piece after its pause, and at a drop ball: no kick is
  // being watched, and neither team's pass-mode restriction (nor retry wait) stands.
  void reset_kick_checks();
  // Every cycle of a kick-off: its team may score until the kick is taken.
  void kick_off_running() { kick_off_team_may_score_ = true; }
  // The ball's first touch ends a kick-off (`kick_off`) or set piece: the taker is watched for a
  // second touch; `indirect` kicks cannot score directly.
  void kick_taken(const BallTouch& taker, bool indirect, bool kick_off);

  // In PlayOn and pass modes, before the goal check: the taker touched the ball again, before
  // anyone else did and later than the kick itself: the team that gets an indirect free kick.
  std::optional<TeamSide> taker_touched_again();

  // Every cycle of a pass mode of `passing`: its restriction starts afresh (the opponents' is
  // cancelled); `ball_m` is the ball while the pass mode lasts.
  void pass_mode_cycle(TeamSide passing, double time_s);
  void pass_mode_ball(TeamSide passing, const Eigen::Vector3d& ball_m);
  // In PlayOn and pass modes: two different players of the restricted team touched the ball, at
  // least one after it left the 1 m circle, clears it to score.
  void update_pass_clearance(const FieldView& view);
  // When the last pass mode of `side` ended (for the retry wait); far in the past if none.
  double last_pass_mode_s(TeamSide side) const;
  // The remaining wait of a team barred from scoring after its pass mode; nullopt when free.
  std::optional<double> pass_score_wait_s(TeamSide side, double time_s) const;

  // The player who touched the ball last; side none before the first touch.
  BallTouch last_touch() const { return last_touch_.value_or(BallTouch{}); }

  // The ball went into the goal of `goal_side`: counted, or the kick that replaces it.
  GoalVerdict judge_goal(TeamSide goal_side, double time_s, int connected_agents);

 private:
  bool last_touch_is_the_kick() const;
  GoalVerdict punish(const BallTouch& kicker, TeamSide goal_side);

  RuleSettings rules_;
  FieldSettings field_;
  std::optional<BallTouch> last_touch_;
  double last_touch_time_s_ = 0.0;
  double time_s_ = 0.0;
  // The kick being watched.
  std::optional<BallTouch> taker_;
  double kick_time_s_ = 0.0;
  bool check_second_touch_ = false;
  bool indirect_ = false;
  std::optional<BallTouch> kick_off_taker_;
  bool kick_off_team_may_score_ = true;
  static constexpr double kNoPassModeS = -1000.0;  // far enough back that no wait stands
  // Pass mode, per side (left, right).
  struct PassRestriction {
    double last_time_s = kNoPassModeS;
    std::optional<int> first_toucher;
    bool several_touched = false;
    bool ball_left_circle = false;
    bool cleared = false;
    Eigen::Vector3d ball_m = Eigen::Vector3d::Zero();
  };
  PassRestriction pass_[2];
};

}  // namespace gaitforge::server
