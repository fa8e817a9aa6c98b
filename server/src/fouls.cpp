#include "gaitforge/server/fouls.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "gaitforge/server/safe_reposition.hpp"

namespace gaitforge::server {
namespace {

constexpr double kGroundHeightM = 0.15;    // torso below: on the ground
constexpr double kStandingHeightM = 0.25;  // torso at or above: standing (or trying to)
constexpr double kStandingResetS = 0.5;    // standing this long clears the not-standing count
constexpr double kStandingAfterResetS = 5.0;
constexpr double kMovedGraceS = 1.0;       // charging ignores players moved this recently
constexpr double kSideLineMarginM = 0.1;   // lying beyond the side line by more is not counted
constexpr double kLiftStartM = 1.0;
constexpr double kLiftPerCycleM = 0.01;
constexpr int kGoalie = 1;

// |angle of v - angle of `towards`| in degrees, in [0, 180].
double angle_between_deg(const Eigen::Vector2d& v, const Eigen::Vector2d& towards) {
  double a = std::atan2(v.y(), v.x()) - std::atan2(towards.y(), towards.x());
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return std::abs(a) * 180.0 / std::numbers::pi;
}

Eigen::Vector2d xy(const PlayerOnField& p) { return p.torso_m.head<2>(); }

// Rank 1 = nearest, the way the reference orders distances: each pair adds one to the farther
// one (the lower-numbered one on a tie). Players with nullopt take no part.
std::vector<int> rank_by(const std::vector<std::optional<double>>& distance) {
  std::vector<int> rank(distance.size(), 1);
  for (std::size_t i = 0; i < distance.size(); ++i) {
    if (!distance[i]) continue;
    for (std::size_t j = i + 1; j < distance.size(); ++j) {
      if (!distance[j]) continue;
      ++rank[*distance[i] >= *distance[j] ? i : j];
    }
  }
  return rank;
}

}  // namespace

Eigen::Vector2d beside_field_position(TeamSide side, int unum, double ball_y_m, const FieldSettings& field) {
  constexpr double kSpacingM = 0.6;
  constexpr int kNumberBase = 7;
  constexpr double kOffFieldM = 0.5;
  return {(side == TeamSide::left ? -kSpacingM : kSpacingM) * (kNumberBase - unum),
          (field.width_m / 2.0 + kOffFieldM) * (ball_y_m < 0.0 ? 1.0 : -1.0)};
}

FoulJudge::FoulJudge(const RuleSettings& rules, const FieldSettings& field, double step_s)
    : rules_(rules), field_(field), step_s_(step_s) {}

double FoulJudge::cycles(double time_s) const { return time_s / step_s_; }

FoulJudge::Player& FoulJudge::player(const Key& key) {
  auto [it, inserted] = players_.try_emplace(key);
  if (inserted) {
    reset_player(it->second);
    it->second.cycles_since_moved = static_cast<int>(cycles(kMovedGraceS));
  }
  return it->second;
}

void FoulJudge::reset_player(Player& p) const {
  p.ground_cycles = 0;
  p.not_standing_cycles = 0;
  p.standing_cycles = static_cast<int>(cycles(kStandingAfterResetS));
  p.was_inside_own_area = false;
  p.inside_own_area = false;
  p.foul_cycles = 0;
  p.foul.reset();
  p.cycles_since_ball_touch = static_cast<int>(cycles(rules_.charging_immunity_s));
  p.charging_cycles = static_cast<int>(cycles(rules_.charging_collision_min_s));
}

void FoulJudge::reset() {
  for (auto& [key, p] : players_) reset_player(p);
}

bool FoulJudge::enforceable(const Key& key) const {
  const auto it = players_.find(key);
  return it != players_.end() && it->second.foul && it->second.foul_cycles > 0;
}

void FoulJudge::note_moved(TeamSide side, int unum) { player({side, unum}).cycles_since_moved = 0; }

void FoulJudge::record_velocities(const FieldView& view) {
  for (const auto& seen : view.players) {
    auto& v = player({seen.side, seen.unum}).velocities;
    std::rotate(v.rbegin(), v.rbegin() + 1, v.rend());
    v[0] = seen.torso_velocity_m_s;
  }
  // Players that left take their counters with them.
  for (auto it = players_.begin(); it != players_.end();) {
    const bool present = std::any_of(view.players.begin(), view.players.end(), [&](const PlayerOnField& p) {
      return p.side == it->first.first && p.unum == it->first.second;
    });
    it = present ? std::next(it) : players_.erase(it);
  }
}

void FoulJudge::count_states(const FieldView& view) {
  inside_own_area_[0] = inside_own_area_[1] = 0;
  std::vector<std::optional<double>> goal_distance(view.players.size());
  for (std::size_t i = 0; i < view.players.size(); ++i) {
    const PlayerOnField& seen = view.players[i];
    const Key key{seen.side, seen.unum};
    Player& p = player(key);
    p.was_inside_own_area = p.inside_own_area;
    p.inside_own_area = own_penalty_area(seen.side, field_).contains(xy(seen)) && !enforceable(key);
    if (!enforceable(key)) goal_distance[i] = 1000.0;
    if (p.inside_own_area) {
      ++inside_own_area_[team_slot(seen.side)];
      // The goalie counts as nearest; players who just came in are not candidates for removal.
      const Eigen::Vector2d own_goal(seen.side == TeamSide::right ? field_.length_m / 2.0 : -field_.length_m / 2.0, 0.0);
      if (seen.unum == kGoalie) {
        goal_distance[i] = 0.0;
      } else if (p.was_inside_own_area) {
        goal_distance[i] = (xy(seen) - own_goal).norm();
      }
    }
    const double z = seen.torso_m.z();
    const bool on_field = std::abs(seen.torso_m.y()) < field_.width_m / 2.0 + kSideLineMarginM;
    if (z < kStandingHeightM && on_field) {
      ++p.not_standing_cycles;
      p.standing_cycles = 0;
    }
    if (z < kGroundHeightM && on_field) ++p.ground_cycles;
    if (z >= kStandingHeightM) {
      ++p.standing_cycles;
      p.ground_cycles = 0;
    }
    if (p.standing_cycles > cycles(kStandingResetS)) p.not_standing_cycles = 0;
    ++p.cycles_since_ball_touch;
    ++p.charging_cycles;
    ++p.cycles_since_moved;
  }
  for (const TeamSide side : {TeamSide::left, TeamSide::right}) {
    std::vector<std::optional<double>> team_distance(view.players.size());
    for (std::size_t i = 0; i < view.players.size(); ++i) {
      if (view.players[i].side == side) team_distance[i] = goal_distance[i];
    }
    const std::vector<int> rank = rank_by(team_distance);
    for (std::size_t i = 0; i < view.players.size(); ++i) {
      if (view.players[i].side == side) player({side, view.players[i].unum}).own_goal_rank = rank[i];
    }
  }
  for (const auto& touch : view.touches) player({touch.side, touch.unum}).cycles_since_ball_touch = 0;
}

void FoulJudge::judge_charging(const FieldView& view) {
  if (!rules_.use_charging) return;
  auto find = [&](const BallTouch& who) { return find_player(view, who.side, who.unum); };
  std::map<Key, Player> next = players_;
  const Eigen::Vector2d ball = view.ball_m.head<2>();
  for (const auto& contact : view.contacts) {
    if (contact.a.side == contact.b.side) continue;
    const bool a_left = contact.a.side == TeamSide::left;
    const PlayerOnField* seen[2] = {find(a_left ? contact.a : contact.b), find(a_left ? contact.b : contact.a)};
    if (seen[0] == nullptr || seen[1] == nullptr) continue;
    Key key[2];
    const Player* p[2];
    Eigen::Vector2d velocity[2];
    double speed[2], ball_dist[2];
    double angle_to_ball_deg[2], angle_to_opponent_deg[2];
    bool goalie_in_area[2];
    for (int i = 0; i < 2; ++i) {
      key[i] = {seen[i]->side, seen[i]->unum};
      p[i] = &player(key[i]);
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (const auto& v : p[i]->velocities) mean += v;
      velocity[i] = (mean / static_cast<double>(p[i]->velocities.size())).head<2>();
      speed[i] = velocity[i].norm();
      ball_dist[i] = (xy(*seen[i]) - ball).norm();
      angle_to_ball_deg[i] = angle_between_deg(velocity[i], ball - xy(*seen[i]));
      const PenaltyArea area = own_penalty_area(seen[i]->side, field_);
      const double x = seen[i]->torso_m.x(), y = seen[i]->torso_m.y();
      const bool before_front_edge = seen[i]->side == TeamSide::left ? x <= area.max_m.x() : x >= area.min_m.x();
      goalie_in_area[i] = seen[i]->unum == kGoalie && before_front_edge && y >= area.min_m.y() && y <= area.max_m.y();
    }
    if (p[0]->not_standing_cycles != 0 || p[1]->not_standing_cycles != 0 ||
        p[0]->cycles_since_moved < cycles(kMovedGraceS) || p[1]->cycles_since_moved < cycles(kMovedGraceS) ||
        enforceable(key[0]) || enforceable(key[1])) {
      continue;
    }
    for (int i = 0; i < 2; ++i) {
      angle_to_opponent_deg[i] = angle_between_deg(velocity[i], xy(*seen[1 - i]) - xy(*seen[i]));
    }
    bool charging[2] = {true, true};
    if (ball_dist[0] < rules_.charging_max_ball_rules_dist_m || ball_dist[1] < rules_.charging_max_ball_rules_dist_m) {
      // Near the ball, only a player heading for the opponent rather than the ball charges.
      for (int i = 0; i < 2; ++i) {
        charging[i] = angle_to_ball_deg[i] >= angle_to_opponent_deg[i] &&
                      angle_to_ball_deg[i] >= rules_.charging_min_ball_speed_angle_deg &&
                      speed[i] >= rules_.charging_min_speed_m_s;
      }
      if (!charging[0] && !charging[1]) {
        // Both go for the ball: the one farther from it charges if it differs enough.
        const double delta_dist = std::abs(ball_dist[0] - ball_dist[1]);
        const double delta_angle = std::abs(angle_to_opponent_deg[0] - angle_to_opponent_deg[1]);
        if (delta_dist > rules_.charging_min_delta_dist_m) {
          for (int i = 0; i < 2; ++i) {
            charging[i] = ball_dist[i] > ball_dist[1 - i] &&
                          (delta_angle > rules_.charging_min_delta_angle_deg ||
                           speed[1 - i] < rules_.charging_min_speed_m_s);
          }
        }
      }
    }
    const Eigen::Vector2d collision = contact.mean_point_m.head<2>();
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector2d to_collision = ((collision + xy(*seen[1 - i])) / 2.0 - xy(*seen[i])).normalized();
      const double collision_speed = velocity[i].dot(to_collision);
      charging[i] = charging[i] && speed[i] >= rules_.charging_min_speed_m_s &&
                    collision_speed >= rules_.charging_min_collision_speed_m_s;
    }
    for (int i = 0; i < 2; ++i) {
      if (!charging[i]) continue;
      Player& victim = next[key[1 - i]];
      if (goalie_in_area[i]) {
        victim.cycles_since_ball_touch = 0;
      } else if (p[i]->cycles_since_ball_touch < cycles(rules_.charging_immunity_s)) {
        victim.cycles_since_ball_touch = std::min(victim.cycles_since_ball_touch, p[i]->cycles_since_ball_touch);
      }
      victim.charging_cycles = std::min(victim.charging_cycles, p[i]->charging_cycles);
    }
    const double ball_to_collision_m = (collision - ball).norm();
    if ((charging[0] && charging[1]) || ball_to_collision_m < rules_.charging_min_coll_ball_dist_m) {
      charging[0] = charging[1] = false;
    }
    for (int i = 0; i < 2; ++i) {
      if (charging[i] && !goalie_in_area[i] && p[i]->charging_cycles >= cycles(rules_.charging_collision_min_s) &&
          p[i]->cycles_since_ball_touch >= cycles(rules_.charging_immunity_s)) {
        next[key[i]].foul_cycles = p[i]->foul_cycles + 1;
        next[key[i]].foul = FoulType::charging;
      }
    }
    if (!charging[0] && !charging[1]) next[key[0]].charging_cycles = next[key[1]].charging_cycles = 0;
  }
  players_ = std::move(next);
}

void FoulJudge::penalise_illegal_defence(const PlayerOnField& offender, RefereeOrders& orders) {
  Player& p = player({offender.side, offender.unum});
  ++p.foul_cycles;
  p.foul = FoulType::illegal_defence;
  --inside_own_area_[team_slot(offender.side)];
  if (rules_.illegal_defence_beam_penalty) return;
  // Just outside the nearest edge of the area, out of the goal mouth.
  const PenaltyArea area = own_penalty_area(offender.side, field_);
  const double pad = field_.agent_radius_m;
  Eigen::Vector2d at = xy(offender);
  const double x_target = std::abs(area.min_m.x() - at.x()) < std::abs(area.max_m.x() - at.x()) ? area.min_m.x() - pad
                                                                                               : area.max_m.x() + pad;
  const double y_target = std::abs(area.min_m.y() - at.y()) < std::abs(area.max_m.y() - at.y()) ? area.min_m.y() - pad
                                                                                               : area.max_m.y() + pad;
  if (std::abs(y_target - at.y()) < std::abs(x_target - at.x())) {
    at.y() = y_target;
  } else {
    at.x() = x_target;
  }
  if (inside_or_behind_goal(at, field_)) {
    constexpr double kClearanceM = 0.001;
    at.y() = std::copysign(field_.goal_width_m / 2.0 + pad + kClearanceM, at.y() < 0.0 ? -1.0 : 1.0);
  }
  orders.moves.push_back({offender.side, offender.unum, at, std::nullopt, true, true});
}

void FoulJudge::judge_positions(const FieldView& view, RefereeOrders& orders) {
  for (const TeamSide side : {TeamSide::left, TeamSide::right}) {
    const int team = team_slot(side);
    const Player* goalie = players_.count({side, kGoalie}) ? &players_.at({side, kGoalie}) : nullptr;
    const bool goalie_just_entered = goalie && goalie->inside_own_area && !goalie->was_inside_own_area;
    std::vector<int> unums;
    for (const auto& seen : view.players) {
      if (seen.side == side) unums.push_back(seen.unum);
    }
    std::sort(unums.begin(), unums.end());
    for (const int unum : unums) {
      const Key key{side, unum};
      if (enforceable(key)) continue;
      Player& p = player(key);
      const bool goalie_player = unum == kGoalie;
      const bool too_many_inside =
          inside_own_area_[team] > rules_.max_players_inside_own_area && !goalie_player && p.inside_own_area &&
          (!p.was_inside_own_area ||
           (goalie_just_entered && p.own_goal_rank == rules_.max_players_inside_own_area + 1));
      const double ground_max_s = goalie_player ? rules_.goalie_ground_max_s : rules_.ground_max_s;
      const double not_standing_max_s = goalie_player ? rules_.goalie_not_standing_max_s : rules_.not_standing_max_s;
      if (too_many_inside) {
        penalise_illegal_defence(*find_player(view, side, unum), orders);
      } else if (p.ground_cycles > cycles(ground_max_s) || p.not_standing_cycles > cycles(not_standing_max_s)) {
        ++p.foul_cycles;
        p.foul = FoulType::incapable;
      } else {
        p.foul_cycles = 0;
        p.foul.reset();
      }
    }
  }
}

void FoulJudge::judge_touch_groups(const FieldView& view, RefereeOrders& orders) {
  const std::size_t n = view.players.size();
  auto index_of = [&](const BallTouch& who) -> std::optional<std::size_t> {
    for (std::size_t i = 0; i < n; ++i) {
      if (view.players[i].side == who.side && view.players[i].unum == who.unum) return i;
    }
    return std::nullopt;
  };
  // Touch groups: connected sets of players in contact.
  std::vector<std::size_t> group_of(n);
  for (std::size_t i = 0; i < n; ++i) group_of[i] = i;
  for (const auto& contact : view.contacts) {
    const auto a = index_of(contact.a), b = index_of(contact.b);
    if (!a || !b || group_of[*a] == group_of[*b]) continue;
    const std::size_t from = std::max(group_of[*a], group_of[*b]), to = std::min(group_of[*a], group_of[*b]);
    for (auto& g : group_of) {
      if (g == from) g = to;
    }
  }
  std::vector<std::vector<std::size_t>> members(n);
  for (std::size_t i = 0; i < n; ++i) members[group_of[i]].push_back(i);
  auto drop = [&](std::size_t i) {
    auto& group = members[group_of[i]];
    group.erase(std::remove(group.begin(), group.end(), i), group.end());
  };
  auto key_of = [&](std::size_t i) { return Key{view.players[i].side, view.players[i].unum}; };
  const auto max_size = static_cast<std::size_t>(std::max(rules_.max_touch_group_size, 0));

  auto analyse = [&](TeamSide side, bool only_newcomers) {
    std::vector<std::size_t> team;
    for (std::size_t i = 0; i < n; ++i) {
      if (view.players[i].side == side) team.push_back(i);
    }
    std::sort(team.begin(), team.end(), [&](std::size_t a, std::size_t b) {
      return view.players[a].unum < view.players[b].unum;
    });
    for (const std::size_t i : team) {
      auto& group = members[group_of[i]];
      if (enforceable(key_of(i))) {
        if (group.size() > 1) drop(i);
        continue;
      }
      const bool newcomer = player(key_of(i)).last_touch_group_size == 1;
      if (!(newcomer || !only_newcomers) || group.size() <= max_size) continue;
      std::size_t fouled = 0, own = 0;
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      std::optional<std::size_t> last_opponent, last_mate;
      for (const std::size_t j : group) {
        if (enforceable(key_of(j))) {
          ++fouled;
          continue;
        }
        sum += xy(view.players[j]);
        if (view.players[j].side == side) ++own;
        if (view.players[j].unum != kGoalie || max_size < 2) {
          (view.players[j].side == side ? last_mate : last_opponent) = j;
        }
      }
      if (group.size() - fouled <= max_size) continue;
      const Eigen::Vector2d centre = sum / static_cast<double>(group.size() - fouled);
      std::optional<std::size_t> offender;
      if (own >= group.size() - own) {
        offender = (view.players[i].unum == kGoalie && max_size > 1) ? last_mate : std::optional(i);
      } else {
        offender = last_opponent;
      }
      if (!offender) continue;
      Player& p = player(key_of(*offender));
      ++p.foul_cycles;
      p.foul = FoulType::touching;
      if (!rules_.touching_foul_beam_penalty) {
        const PlayerOnField& seen = view.players[*offender];
        const Eigen::Vector2d away = xy(seen) - centre;
        const Eigen::Vector2d to = away.norm() > 0.0 ? Eigen::Vector2d(xy(seen) + away.normalized() * field_.agent_radius_m)
                                                     : xy(seen);
        orders.moves.push_back({seen.side, seen.unum, to, std::nullopt, true, true});
      }
      drop(*offender);
    }
  };
  for (const TeamSide side : {TeamSide::left, TeamSide::right}) {
    analyse(side, true);
    for (std::size_t i = 0; i < n; ++i) {
      if (view.players[i].side == side && members[group_of[i]].size() > max_size) {
        analyse(side, false);
        break;
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) player(key_of(i)).last_touch_group_size = static_cast<int>(members[group_of[i]].size());
}

void FoulJudge::punish(const FieldView& view, RefereeOrders& orders) {
  for (const TeamSide side : {TeamSide::left, TeamSide::right}) {
    std::vector<const PlayerOnField*> team;
    for (const auto& seen : view.players) {
      if (seen.side == side) team.push_back(&seen);
    }
    std::sort(team.begin(), team.end(), [](auto* a, auto* b) { return a->unum < b->unum; });
    for (const PlayerOnField* seen : team) {
      const Key key{seen->side, seen->unum};
      if (!enforceable(key)) continue;
      Player& p = player(key);
      orders.fouls.push_back({*p.foul, seen->side, seen->unum});
      const bool pushed_only = (*p.foul == FoulType::illegal_defence && !rules_.illegal_defence_beam_penalty) ||
                               (*p.foul == FoulType::touching && !rules_.touching_foul_beam_penalty);
      if (pushed_only) {
        reset_player(p);
      } else if (p.foul_cycles <= cycles(rules_.foul_hold_s)) {
        // Held up, rising, for the hold time; then put beside the field, away from the ball.
        ++p.foul_cycles;
        orders.moves.push_back({seen->side, seen->unum, xy(*seen), kLiftStartM + p.foul_cycles * kLiftPerCycleM,
                                false, false});
      } else {
        const double z = rules_.foul_hold_s > 0.0 ? field_.agent_radius_m : kLiftStartM;
        orders.moves.push_back(
            {seen->side, seen->unum, beside_field_position(side, seen->unum, view.ball_m.y(), field_), z, true, true});
        reset_player(p);
      }
    }
  }
}

void FoulJudge::judge(const FieldView& view, RefereeOrders& orders) {
  count_states(view);
  judge_charging(view);
  judge_positions(view, orders);
  judge_touch_groups(view, orders);
  punish(view, orders);
}

}  // namespace gaitforge::server
