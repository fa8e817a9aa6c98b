#include "gaitforge/server/safe_reposition.hpp"

#include <algorithm>
#include <cmath>

#include <spdlog/spdlog.h>

namespace gaitforge::server {
namespace {

// Does the circle of `radius_m` around `centre_m` reach into the player's box?
bool circle_meets_box(const Eigen::Vector2d& centre_m, double radius_m, const PlayerOnField& player) {
  const Eigen::Vector2d torso = player.torso_m.head<2>();
  const Eigen::Vector2d lo = torso + player.box_min_offset_m;
  const Eigen::Vector2d hi = torso + player.box_max_offset_m;
  const Eigen::Vector2d nearest = centre_m.cwiseMax(lo).cwiseMin(hi);
  return (nearest - centre_m).squaredNorm() <= radius_m * radius_m;
}

}  // namespace

bool PenaltyArea::contains(const Eigen::Vector2d& xy_m) const {
  return xy_m.x() >= min_m.x() && xy_m.x() <= max_m.x() && xy_m.y() >= min_m.y() && xy_m.y() <= max_m.y();
}

PenaltyArea own_penalty_area(TeamSide side, const FieldSettings& field) {
  const double goal_line_x = field.length_m / 2.0;
  const double half_width = (field.penalty_width_m + field.goal_width_m) / 2.0;
  if (side == TeamSide::right) {
    return {{goal_line_x - field.penalty_length_m, -half_width}, {goal_line_x, half_width}};
  }
  return {{-goal_line_x, -half_width}, {-goal_line_x + field.penalty_length_m, half_width}};
}

bool inside_or_behind_goal(const Eigen::Vector2d& xy_m, const FieldSettings& field) {
  return std::abs(xy_m.x()) > field.length_m / 2.0 &&
         std::abs(xy_m.y()) < field.goal_width_m / 2.0 + field.agent_radius_m;
}

SafeRepositioner::SafeRepositioner(const FieldView& view, const RuleSettings& rules, const FieldSettings& field)
    : view_(view), rules_(rules), field_(field) {
  for (const auto& player : view_.players) {
    const bool inside = player.side != TeamSide::none &&
                        own_penalty_area(player.side, field_).contains(player.torso_m.head<2>());
    started_inside_own_area_.push_back(inside);
    if (inside) ++inside_own_area_[team_slot(player.side)];
  }
}

bool SafeRepositioner::keep_out_of_area(std::size_t mover, const Eigen::Vector2d& from_m,
                                        Eigen::Vector2d& xy_m) const {
  const PlayerOnField& player = view_.players[mover];
  const int team = team_slot(player.side);
  if (started_inside_own_area_[mover] ||
      inside_own_area_[team] + moved_into_own_area_[team] < rules_.max_players_inside_own_area) {
    return false;
  }
  const PenaltyArea area = own_penalty_area(player.side, field_);
  const double pad = field_.agent_radius_m;
  const bool near_area = xy_m.x() > area.min_m.x() - pad && xy_m.x() < area.max_m.x() + pad &&
                         xy_m.y() > area.min_m.y() - pad && xy_m.y() < area.max_m.y() + pad;
  if (!near_area) return false;
  // Towards the field: beyond the front edge; otherwise past the nearer side edge.
  const bool left = player.side == TeamSide::left;
  const bool towards_field = left ? xy_m.x() > from_m.x() : xy_m.x() < from_m.x();
  if (towards_field) {
    xy_m.x() = left ? area.max_m.x() + pad : area.min_m.x() - pad;
  } else if (xy_m.y() > from_m.y() || (xy_m.y() == from_m.y() && xy_m.y() < 0.0)) {
    xy_m.y() = area.max_m.y() + pad;
  } else {
    xy_m.y() = area.min_m.y() - pad;
  }
  return true;
}

void SafeRepositioner::add_candidates(std::size_t mover, const Eigen::Vector2d& from_m,
                                      const Eigen::Vector2d& around_m,
                                      std::vector<Eigen::Vector2d>& candidates) const {
  const double step = field_.agent_radius_m;
  const double half_length = field_.length_m / 2.0;
  const bool left = view_.players[mover].side == TeamSide::left;
  std::vector<Eigen::Vector2d> fresh;
  auto add = [&](Eigen::Vector2d xy) {
    keep_out_of_area(mover, from_m, xy);
    fresh.push_back(xy);
  };
  // One step further along x, away from where the player stands (own goal side first when level).
  Eigen::Vector2d along_x = around_m;
  along_x.x() += left ? step * (from_m.x() < around_m.x() ? 1.0 : -1.0)
                      : step * (from_m.x() > around_m.x() ? -1.0 : 1.0);
  if (std::abs(along_x.x()) <= half_length) add(along_x);
  if (around_m.x() == from_m.x()) {
    Eigen::Vector2d other_x = around_m;
    other_x.x() += left ? step : -step;
    if (std::abs(other_x.x()) <= half_length) add(other_x);
  }
  if (around_m.y() == from_m.y()) {
    const double to_centre = from_m.y() < 0.0 ? 1.0 : -1.0;
    add({around_m.x(), around_m.y() + step * to_centre});
    add({around_m.x(), around_m.y() - step * to_centre});
  } else {
    add({around_m.x(), around_m.y() + step * (from_m.y() < around_m.y() ? 1.0 : -1.0)});
  }
  // Keep the list ordered by distance from the player; drop near-duplicates of closer entries.
  for (const Eigen::Vector2d& xy : fresh) {
    const double distance = (xy - from_m).norm();
    std::size_t insert_at = 0;
    bool keep = true;
    for (std::size_t i = candidates.size(); i-- > 0;) {
      if ((candidates[i] - xy).norm() < step / 2.0) {
        keep = false;
        break;
      }
      if (distance >= (candidates[i] - from_m).norm()) {
        insert_at = i + 1;
        break;
      }
    }
    if (keep) candidates.insert(candidates.begin() + static_cast<std::ptrdiff_t>(insert_at), xy);
  }
}

bool SafeRepositioner::unsafe(std::size_t mover, const Eigen::Vector2d& xy_m, bool avoid_ball) const {
  if (inside_or_behind_goal(xy_m, field_)) return true;
  if (avoid_ball) {
    const double keep_off_m = std::max(2.0 * field_.agent_radius_m, rules_.pass_mode_min_opp_ball_dist_m);
    if ((view_.ball_m.head<2>() - xy_m).norm() < keep_off_m) return true;
  }
  for (std::size_t i = 0; i < view_.players.size(); ++i) {
    if (i != mover && circle_meets_box(xy_m, field_.agent_radius_m, view_.players[i])) return true;
  }
  return false;
}

Eigen::Vector2d SafeRepositioner::place(TeamSide side, int unum, const Eigen::Vector2d& target_xy_m,
                                        bool avoid_ball) {
  last_failed_ = false;
  const auto found = std::find_if(view_.players.begin(), view_.players.end(), [&](const PlayerOnField& p) {
    return p.side == side && p.unum == unum;
  });
  if (found == view_.players.end() || side == TeamSide::none || rules_.max_num_safe_reposition_attempts <= 0 ||
      field_.agent_radius_m <= 0.0 || !target_xy_m.allFinite()) {
    return target_xy_m;
  }
  const auto mover = static_cast<std::size_t>(found - view_.players.begin());
  const Eigen::Vector2d from = found->torso_m.head<2>();

  std::vector<Eigen::Vector2d> candidates;
  Eigen::Vector2d xy = target_xy_m;
  Eigen::Vector2d adjusted = target_xy_m;
  if (keep_out_of_area(mover, from, adjusted)) {
    add_candidates(mover, from, target_xy_m, candidates);
    xy = candidates.front();  // never empty: a y step is always added
    candidates.erase(candidates.begin());
  }
  bool is_unsafe = false;
  for (int attempt = 0; attempt < rules_.max_num_safe_reposition_attempts; ++attempt) {
    is_unsafe = unsafe(mover, xy, avoid_ball);
    if (is_unsafe) add_candidates(mover, from, xy, candidates);
    if (!is_unsafe || candidates.empty()) break;
    xy = candidates.front();
    candidates.erase(candidates.begin());
  }
  if (is_unsafe) {
    spdlog::warn("referee: no safe place found for player {} ({}); moved as asked", unum,
                 side == TeamSide::left ? "left" : "right");
    last_failed_ = true;
    xy = target_xy_m;
  }
  const PenaltyArea area = own_penalty_area(side, field_);
  const int team = team_slot(side);
  if (!started_inside_own_area_[mover] && area.contains(xy)) {
    ++moved_into_own_area_[team];
  } else if (started_inside_own_area_[mover] && !area.contains(xy)) {
    --moved_into_own_area_[team];
  }
  found->torso_m.x() = xy.x();
  found->torso_m.y() = xy.y();
  return xy;
}

}  // namespace gaitforge::server
