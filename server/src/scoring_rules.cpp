#include "gaitforge/server/scoring_rules.hpp"

#include <cmath>

namespace gaitforge::server {
namespace {

constexpr double kKickDurationS = 0.1;   // touches this soon after the kick are the kick itself
}  // namespace

ScoringRules::ScoringRules(const RuleSettings& rules, const FieldSettings& field) : rules_(rules), field_(field) {}

void ScoringRules::note_touches(const FieldView& view, double time_s) {
  time_s_ = time_s;
  if (!view.touches.empty()) {
    last_touch_ = view.touches.back();
    last_touch_time_s_ = time_s;
  }
  if (!kick_off_team_may_score_ && kick_off_taker_) {
    bool by_own_team = false, by_opponents = false;
    for (const auto& touch : view.touches) (touch.side == kick_off_taker_->side ? by_own_team : by_opponents) = true;
    const bool outside_circle = view.ball_m.head<2>().norm() > field_.free_kick_distance_m;
    kick_off_team_may_score_ = by_opponents || (by_own_team && outside_circle);
  }
}

void ScoringRules::reset_kick_checks() {
  check_second_touch_ = false;
  indirect_ = false;
  pass_[0].last_time_s = pass_[1].last_time_s = kNoPassModeS;
}

void ScoringRules::kick_taken(const BallTouch& taker, bool indirect, bool kick_off) {
  check_second_touch_ = true;
  kick_time_s_ = last_touch_time_s_;
  taker_ = taker;
  indirect_ = indirect;
  if (kick_off) {
    kick_off_taker_ = taker;
    kick_off_team_may_score_ = false;
  }
}

bool ScoringRules::last_touch_is_the_kick() const {
  return taker_ && last_touch_ && last_touch_time_s_ - kick_time_s_ < kKickDurationS &&
         *last_touch_ == *taker_;
}

std::optional<TeamSide> ScoringRules::taker_touched_again() {
  if (!check_second_touch_ || !taker_ || last_touch_is_the_kick()) return std::nullopt;
  check_second_touch_ = false;
  indirect_ = false;
  if (last_touch_ && *last_touch_ == *taker_) return opponent(taker_->side);
  return std::nullopt;
}

void ScoringRules::pass_mode_cycle(TeamSide passing, double time_s) {
  PassRestriction& own = pass_[team_slot(passing)];
  const Eigen::Vector3d ball = own.ball_m;
  own = PassRestriction{};
  own.last_time_s = time_s;
  own.ball_m = ball;
  // Cleared, not forgotten: the opponents' last pass mode still times their retry wait.
  pass_[team_slot(opponent(passing))].cleared = true;
}

void ScoringRules::pass_mode_ball(TeamSide passing, const Eigen::Vector3d& ball_m) { pass_[team_slot(passing)].ball_m = ball_m; }

double ScoringRules::last_pass_mode_s(TeamSide side) const { return pass_[team_slot(side)].last_time_s; }

std::optional<double> ScoringRules::pass_score_wait_s(TeamSide side, double time_s) const {
  const PassRestriction& p = pass_[team_slot(side)];
  const double since_s = time_s - p.last_time_s;
  if (since_s >= rules_.pass_mode_score_wait_s || p.cleared) return std::nullopt;
  return rules_.pass_mode_score_wait_s - since_s;
}

void ScoringRules::update_pass_clearance(const FieldView& view) {
  // Only one team is watched at a time, the left one first (as the reference does).
  TeamSide watched = TeamSide::none;
  for (const TeamSide side : {TeamSide::left, TeamSide::right}) {
    if (pass_score_wait_s(side, time_s_)) {
      watched = side;
      break;
    }
  }
  if (watched == TeamSide::none) return;
  PassRestriction& p = pass_[team_slot(watched)];
  if (!p.ball_left_circle && (view.ball_m - p.ball_m).head<2>().norm() >= rules_.pass_mode_min_opp_ball_dist_m) {
    p.ball_left_circle = true;
  }
  for (const auto& touch : view.touches) {
    if (touch.side != watched) continue;
    if (p.first_toucher && (*p.first_toucher != touch.unum || p.several_touched)) {
      p.several_touched = true;
      if (p.ball_left_circle) p.cleared = true;
      break;
    }
    p.first_toucher = touch.unum;
  }
}

GoalVerdict ScoringRules::punish(const BallTouch& kicker, TeamSide goal_side) {
  indirect_ = false;
  if (kicker.side == goal_side) return {GoalVerdict::Kind::corner_kick, opponent(kicker.side)};
  return {GoalVerdict::Kind::goal_kick, goal_side};
}

GoalVerdict ScoringRules::judge_goal(TeamSide goal_side, double time_s, int connected_agents) {
  if (!kick_off_team_may_score_ && kick_off_taker_ && kick_off_taker_->side != goal_side) {
    return punish(*kick_off_taker_, goal_side);
  }
  if (last_touch_is_the_kick() && (indirect_ || last_touch_->side == goal_side) && connected_agents > 2) {
    return punish(*last_touch_, goal_side);
  }
  if (pass_score_wait_s(opponent(goal_side), time_s)) return {GoalVerdict::Kind::goal_kick, goal_side};
  return {};
}

}  // namespace gaitforge::server
