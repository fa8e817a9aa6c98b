#include "gaitforge/server/game.hpp"

#include <algorithm>
#include <cmath>

#include "gaitforge/server/safe_reposition.hpp"

namespace gaitforge::server {
namespace {

// +1 for the left team (attacks +x), -1 for the right team.
double attack_sign(TeamSide side) { return side == TeamSide::right ? -1.0 : 1.0; }

double horizontal_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::hypot(a.x() - b.x(), a.y() - b.y());
}

bool is_set_piece(PlayMode mode) {
  switch (mode) {
    case PlayMode::kick_in_left: case PlayMode::kick_in_right:
    case PlayMode::corner_kick_left: case PlayMode::corner_kick_right:
    case PlayMode::goal_kick_left: case PlayMode::goal_kick_right:
    case PlayMode::free_kick_left: case PlayMode::free_kick_right:
    case PlayMode::direct_free_kick_left: case PlayMode::direct_free_kick_right:
      return true;
    default:
      return false;
  }
}

// A move of the set-piece and kick-off rules: height kept, safely placed away from the ball.
PlayerMove safe_move(const PlayerOnField& player, const Eigen::Vector2d& xy_m) {
  return {player.side, player.unum, xy_m, std::nullopt, true, true};
}

bool is_indirect_kick(PlayMode mode) {
  return mode == PlayMode::kick_in_left || mode == PlayMode::kick_in_right || mode == PlayMode::free_kick_left ||
         mode == PlayMode::free_kick_right;
}

}  // namespace

Game::Game(const RuleSettings& rules, const FieldSettings& field, double step_s)
    : rules_(rules), field_(field), ball_in_field_m_(centre_ball()), fouls_(rules, field, step_s),
      scoring_(rules, field) {}

Eigen::Vector3d Game::centre_ball() const { return {0.0, 0.0, field_.ball_radius_m}; }

void Game::enter(PlayMode mode) {
  mode_ = mode;
  mode_since_s_ = time_s_;
  set_piece_ball_m_.reset();
}

void Game::set_play_mode(PlayMode mode) { enter(mode); }

void Game::set_score(int left, int right) {
  score_left_ = left;
  score_right_ = right;
}

void Game::update_clock(double step_s) {
  if (!clock_stopped(mode_)) time_s_ += step_s;
}

RefereeOrders Game::update(const FieldView& view, double step_s) {
  update_clock(step_s);
  scoring_.note_touches(view, time_s_);
  if (!rules_.referee) return {};
  fouls_.record_velocities(view);
  RefereeOrders orders = play_mode_rules(view, step_s);
  if (game_paused(mode_)) {
    fouls_.reset();
  } else {
    fouls_.judge(view, orders);
  }
  return finalise(view, std::move(orders));
}

RefereeOrders Game::finalise(const FieldView& view, RefereeOrders orders) {
  SafeRepositioner repositioner(view, rules_, field_);
  for (PlayerMove& move : orders.moves) {
    if (move.safe) move.xy_m = repositioner.place(move.side, move.unum, move.xy_m, move.avoid_ball);
    fouls_.note_moved(move.side, move.unum);
  }
  return orders;
}

RefereeOrders Game::repos(const FieldView& view, TeamSide side, int unum) {
  if (find_player(view, side, unum) == nullptr) return {};
  constexpr double kReposHeightM = 1.0;  // the real trainer drops the robot from there
  RefereeOrders orders;
  orders.moves.push_back(
      {side, unum, beside_field_position(side, unum, view.ball_m.y(), field_), kReposHeightM, true, true});
  return finalise(view, std::move(orders));
}

std::optional<double> Game::pass_mode_score_wait_s(TeamSide side) const {
  if (!rules_.referee || mode_ != PlayMode::play_on) return std::nullopt;
  return scoring_.pass_score_wait_s(side, time_s_);
}

RefereeOrders Game::play_mode_rules(const FieldView& view, double step_s) {
  const double game_end_s = rules_.single_half ? rules_.half_time_s : 2.0 * rules_.half_time_s;
  if (mode_ != PlayMode::game_over && time_s_ >= game_end_s && (half_ == 2 || rules_.single_half)) {
    enter(PlayMode::game_over);
    return {};
  }
  if (half_ == 1 && !rules_.single_half && time_s_ >= rules_.half_time_s) {
    half_ = 2;
    time_s_ = rules_.half_time_s;
    kick_offs_this_half_ = 0;
    enter(PlayMode::before_kick_off);
    RefereeOrders orders;
    orders.ball_m = centre_ball();
    return orders;
  }

  switch (mode_) {
    case PlayMode::before_kick_off:
      if (rules_.automatic_kick_off && !view.players.empty()) {
        waited_before_kick_off_s_ += step_s;
        if (waited_before_kick_off_s_ >= rules_.wait_before_kick_off_s) {
          waited_before_kick_off_s_ = 0.0;
          return kick_off(TeamSide::none, true);
        }
      }
      return before_kick_off(view);
    case PlayMode::kick_off_left:
    case PlayMode::kick_off_right:
      return during_kick_off(view);
    case PlayMode::play_on:
      return during_play(view);
    case PlayMode::goal_left:
    case PlayMode::goal_right:
      return during_goal_pause(view);
    case PlayMode::pass_left:
    case PlayMode::pass_right:
      return during_pass_mode(view);
    default:
      if (is_set_piece(mode_)) return during_set_piece(view);
      return {};
  }
}

RefereeOrders Game::before_kick_off(const FieldView& view) const {
  RefereeOrders orders;
  const Eigen::Vector3d centre = centre_ball();
  // Hold the ball at the centre spot; a ball resting there is left alone so that it can settle.
  if (horizontal_distance(view.ball_m, centre) > 1e-3 || std::abs(view.ball_m.z() - centre.z()) > 0.01) {
    orders.ball_m = centre;
  }
  if (!rules_.start_any_field_position) keep_on_own_half(view, TeamSide::none, orders);
  return orders;
}

void Game::keep_on_own_half(const FieldView& view, TeamSide kicking, RefereeOrders& orders) const {
  const Eigen::Vector3d centre = centre_ball();
  for (const auto& player : view.players) {
    const double sign = attack_sign(player.side);
    const bool on_opponent_half = sign * player.torso_m.x() > 0.0;
    const bool in_centre_circle = horizontal_distance(player.torso_m, centre) < field_.free_kick_distance_m;
    bool move = false;
    if (kicking == TeamSide::none) {
      move = on_opponent_half;
    } else if (player.side == kicking) {
      move = on_opponent_half && !in_centre_circle;
    } else {
      move = on_opponent_half || in_centre_circle;
    }
    if (move) {
      orders.moves.push_back(safe_move(player, {-sign * field_.free_kick_move_dist_m, player.torso_m.y()}));
    }
  }
}

RefereeOrders Game::kick_off(TeamSide team, bool coin_toss_left) {
  if (team == TeamSide::none) {
    if (kick_offs_this_half_ == 0) {
      team = half_ == 1 ? TeamSide::left : opponent(first_kick_off_);
    } else {
      team = coin_toss_left ? TeamSide::left : TeamSide::right;
    }
  }
  if (half_ == 1 && kick_offs_this_half_ == 0) first_kick_off_ = team;
  ++kick_offs_this_half_;
  enter(team == TeamSide::left ? PlayMode::kick_off_left : PlayMode::kick_off_right);
  RefereeOrders orders;
  orders.ball_m = centre_ball();
  return orders;
}

RefereeOrders Game::during_kick_off(const FieldView& view) {
  scoring_.reset_kick_checks();
  scoring_.kick_off_running();
  if (!view.touches.empty()) {
    if (view.connected_agents > 2) scoring_.kick_taken(scoring_.last_touch(), true, true);
    enter(PlayMode::play_on);
    return {};
  }
  if (time_in_mode_s() >= rules_.drop_ball_time_s) return drop_ball_orders(view);
  RefereeOrders orders;
  if (!rules_.start_any_field_position) keep_on_own_half(view, team_of(mode_), orders);
  return orders;
}

RefereeOrders Game::during_goal_pause(const FieldView& view) {
  if (time_in_mode_s() >= rules_.goal_pause_s) {
    const TeamSide conceding = opponent(team_of(mode_));
    return kick_off(conceding, false);
  }
  RefereeOrders orders;
  if (!rules_.start_any_field_position) keep_on_own_half(view, TeamSide::none, orders);
  return orders;
}

std::optional<RefereeOrders> Game::judge_play(const FieldView& view) {
  scoring_.update_pass_clearance(view);
  if (const auto team = scoring_.taker_touched_again()) return award_free_kick(*team, view.ball_m);
  return judge_ball(view);
}

RefereeOrders Game::during_play(const FieldView& view) {
  if (auto out = judge_play(view)) return *out;
  return {};
}

RefereeOrders Game::during_pass_mode(const FieldView& view) {
  const TeamSide passing = team_of(mode_);
  scoring_.pass_mode_cycle(passing, time_s_);
  if (!view.touches.empty() || time_in_mode_s() >= rules_.pass_mode_duration_s) enter(PlayMode::play_on);
  if (auto out = judge_play(view)) return *out;
  if (mode_ == PlayMode::play_on) return {};
  scoring_.pass_mode_ball(passing, view.ball_m);
  RefereeOrders orders;
  const double keep_out_m = rules_.pass_mode_min_opp_ball_dist_m;
  for (const auto& player : view.players) {
    if (player.side == passing) continue;
    const Eigen::Vector2d away(player.torso_m.x() - view.ball_m.x(), player.torso_m.y() - view.ball_m.y());
    const double distance = away.norm();
    if (distance >= keep_out_m) continue;
    const Eigen::Vector2d direction = distance > 1e-9 ? Eigen::Vector2d(away / distance) : Eigen::Vector2d(-attack_sign(player.side), 0.0);
    constexpr double kRepelPadM = 0.1;
    orders.moves.push_back({player.side, player.unum, view.ball_m.head<2>() + direction * (keep_out_m + kRepelPadM),
                            std::nullopt, true, false});
  }
  return orders;
}

RefereeOrders Game::during_set_piece(const FieldView& view) {
  if (!set_piece_ball_m_) set_piece_ball_m_ = view.ball_m;
  const TeamSide kicking = team_of(mode_);
  if (time_in_mode_s() < rules_.kick_in_pause_s) {
    RefereeOrders orders;
    if (horizontal_distance(view.ball_m, *set_piece_ball_m_) > 1e-3) orders.ball_m = *set_piece_ball_m_;
    clear_around_ball(view, *set_piece_ball_m_, opponent(kicking), orders);
    return orders;
  }
  scoring_.reset_kick_checks();
  if (auto out = judge_ball(view)) return *out;
  const bool goal_kick = mode_ == PlayMode::goal_kick_left || mode_ == PlayMode::goal_kick_right;
  if (goal_kick) {
    const double goal_line_x = -attack_sign(kicking) * field_.length_m / 2.0;
    const bool in_area = std::abs(view.ball_m.x() - goal_line_x) <= field_.penalty_length_m &&
                         std::abs(view.ball_m.y()) <= (field_.penalty_width_m + field_.goal_width_m) / 2.0;
    if (!in_area) {
      scoring_.kick_taken(scoring_.last_touch(), false, false);
      enter(PlayMode::play_on);
      return {};
    }
  } else if (!view.touches.empty()) {
    scoring_.kick_taken(scoring_.last_touch(), is_indirect_kick(mode_), false);
    enter(PlayMode::play_on);
    return {};
  }
  if (time_in_mode_s() >= rules_.drop_ball_time_s) return drop_ball_orders(view);
  return {};
}

void Game::clear_around_ball(const FieldView& view, const Eigen::Vector3d& ball, TeamSide keep_away,
                             RefereeOrders& orders) const {
  const double half_length = field_.length_m / 2.0;
  const double move = field_.free_kick_move_dist_m;
  const bool goal_kick = mode_ == PlayMode::goal_kick_left || mode_ == PlayMode::goal_kick_right;
  for (const auto& player : view.players) {
    if (keep_away != TeamSide::none && player.side != keep_away) continue;
    const double sign = attack_sign(player.side);
    if (goal_kick) {
      // The attackers are kept out of the defending team's penalty area instead.
      const double goal_line_x = sign * half_length;
      const bool in_area = std::abs(player.torso_m.x() - goal_line_x) <= field_.penalty_length_m &&
                           std::abs(player.torso_m.y()) <= (field_.penalty_width_m + field_.goal_width_m) / 2.0;
      if (in_area) {
        orders.moves.push_back(
            safe_move(player, {goal_line_x - sign * (field_.penalty_length_m + move), player.torso_m.y()}));
      }
      continue;
    }
    if (horizontal_distance(player.torso_m, ball) >= field_.free_kick_distance_m) continue;
    const double x = ball.x() - sign * move;
    if (std::abs(x) <= half_length) {
      orders.moves.push_back(safe_move(player, {x, player.torso_m.y()}));
    } else {
      const double towards_centre = ball.y() > 0.0 ? -1.0 : 1.0;
      orders.moves.push_back(safe_move(player, {player.torso_m.x(), ball.y() + towards_centre * move}));
    }
  }
}

RefereeOrders Game::drop_ball(const FieldView& view) { return finalise(view, drop_ball_orders(view)); }

RefereeOrders Game::drop_ball_orders(const FieldView& view) {
  const double r = field_.ball_radius_m;
  const double half_length = field_.length_m / 2.0;
  const double half_width = field_.width_m / 2.0;
  Eigen::Vector3d ball(std::clamp(view.ball_m.x(), -half_length + r, half_length - r),
                       std::clamp(view.ball_m.y(), -half_width + r, half_width - r), r);
  const double area_half_width = (field_.penalty_width_m + field_.goal_width_m) / 2.0;
  const double area_front_x = half_length - field_.penalty_length_m;
  if (std::abs(ball.x()) > area_front_x && std::abs(ball.y()) <= area_half_width) {
    ball.x() = std::copysign(area_front_x, ball.x());
  }
  scoring_.reset_kick_checks();
  enter(PlayMode::play_on);
  RefereeOrders orders;
  orders.ball_m = ball;
  clear_around_ball(view, ball, TeamSide::none, orders);
  return orders;
}

std::optional<RefereeOrders> Game::judge_ball(const FieldView& view) {
  const double r = field_.ball_radius_m;
  const double half_length = field_.length_m / 2.0;
  const double half_width = field_.width_m / 2.0;
  const Eigen::Vector3d& ball = view.ball_m;
  const bool beyond_goal_line = std::abs(ball.x()) >= half_length + r;
  const bool beyond_side_line = std::abs(ball.y()) >= half_width + r;
  if (!beyond_goal_line && !beyond_side_line) {
    ball_in_field_m_ = ball;
    return std::nullopt;
  }

  RefereeOrders orders;
  if (beyond_goal_line) {
    // Where the centre crossed the plane |x| = half_length + r, between the last in-field
    // position and now.
    const double line_x = std::copysign(half_length + r, ball.x());
    const Eigen::Vector3d step = ball - ball_in_field_m_;
    const double along = std::abs(step.x()) > 1e-12 ? (line_x - ball_in_field_m_.x()) / step.x() : 1.0;
    const Eigen::Vector3d crossing = ball_in_field_m_ + std::clamp(along, 0.0, 1.0) * step;
    const TeamSide defender = ball.x() > 0.0 ? TeamSide::right : TeamSide::left;
    if (std::abs(crossing.y()) < field_.goal_width_m / 2.0 && crossing.z() < field_.goal_height_m) {
      const GoalVerdict verdict = scoring_.judge_goal(defender, time_s_, view.connected_agents);
      if (verdict.kind == GoalVerdict::Kind::goal_kick) return award_goal_kick(verdict.team);
      if (verdict.kind == GoalVerdict::Kind::corner_kick) return award_corner_kick(verdict.team, ball.y());
      const TeamSide scorer = opponent(defender);
      (scorer == TeamSide::left ? score_left_ : score_right_) += 1;
      enter(scorer == TeamSide::left ? PlayMode::goal_left : PlayMode::goal_right);
      return orders;
    }
    return scoring_.last_touch().side == defender ? award_corner_kick(opponent(defender), ball.y()) : award_goal_kick(defender);
  } else {
    const double x = std::clamp(ball_in_field_m_.x(), -half_length + r, half_length - r);
    orders.ball_m = Eigen::Vector3d(x, std::copysign(half_width - r, ball.y()), r);
    enter(scoring_.last_touch().side == TeamSide::left ? PlayMode::kick_in_right : PlayMode::kick_in_left);
  }
  set_piece_ball_m_ = orders.ball_m;
  ball_in_field_m_ = *orders.ball_m;
  return orders;
}

RefereeOrders Game::award_goal_kick(TeamSide team) {
  const double r = field_.ball_radius_m;
  RefereeOrders orders;
  orders.ball_m = Eigen::Vector3d(-attack_sign(team) * (field_.length_m / 2.0 - field_.goal_kick_dist_m), 0.0, r);
  enter(team == TeamSide::left ? PlayMode::goal_kick_left : PlayMode::goal_kick_right);
  set_piece_ball_m_ = ball_in_field_m_ = *orders.ball_m;
  return orders;
}

RefereeOrders Game::award_corner_kick(TeamSide team, double ball_y_m) {
  const double r = field_.ball_radius_m;
  const double corner_y = (field_.width_m + field_.goal_width_m) / 4.0 - r;
  RefereeOrders orders;
  orders.ball_m = Eigen::Vector3d(attack_sign(team) * (field_.length_m / 2.0 - r),
                                  ball_y_m > 0.0 ? corner_y : -corner_y, r);
  enter(team == TeamSide::left ? PlayMode::corner_kick_left : PlayMode::corner_kick_right);
  set_piece_ball_m_ = ball_in_field_m_ = *orders.ball_m;
  return orders;
}

RefereeOrders Game::award_free_kick(TeamSide team, const Eigen::Vector3d& ball_m) {
  const double r = field_.ball_radius_m;
  const double half_length = field_.length_m / 2.0;
  const double half_width = field_.width_m / 2.0;
  Eigen::Vector3d at(std::clamp(ball_m.x(), -half_length + r, half_length - r),
                     std::clamp(ball_m.y(), -half_width + r, half_width - r), r);
  // Never inside a penalty area: to the corner of its front edge instead.
  for (const TeamSide side : {TeamSide::left, TeamSide::right}) {
    const PenaltyArea area = own_penalty_area(side, field_);
    if (!area.contains(at.head<2>())) continue;
    at.x() = side == TeamSide::left ? area.max_m.x() : area.min_m.x();
    at.y() = at.y() < 0.0 ? area.min_m.y() : area.max_m.y();
  }
  RefereeOrders orders;
  orders.ball_m = at;
  enter(team == TeamSide::left ? PlayMode::free_kick_left : PlayMode::free_kick_right);
  set_piece_ball_m_ = ball_in_field_m_ = at;
  return orders;
}

bool Game::request_pass(TeamSide side, const Eigen::Vector3d& torso_m, const FieldView& view) {
  if (mode_ != PlayMode::play_on || side == TeamSide::none) return false;
  if (time_s_ - scoring_.last_pass_mode_s(side) < rules_.pass_mode_retry_wait_s) return false;
  for (const auto& touch : view.touches) {
    if (touch.side == side) return false;
  }
  if (view.ball_velocity_m_s.norm() > rules_.pass_mode_max_ball_speed_m_s) return false;
  if (horizontal_distance(torso_m, view.ball_m) > rules_.pass_mode_max_ball_dist_m) return false;
  for (const auto& player : view.players) {
    if (player.side != side &&
        horizontal_distance(player.torso_m, view.ball_m) < rules_.pass_mode_min_opp_ball_dist_m) {
      return false;
    }
  }
  enter(side == TeamSide::left ? PlayMode::pass_left : PlayMode::pass_right);
  scoring_.pass_mode_ball(side, view.ball_m);
  return true;
}

}  // namespace gaitforge::server
