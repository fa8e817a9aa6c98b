// Safe repositioning (WORLD.md §5.7, last row): where a referee move really puts a player so that
// it does not land on another robot, inside or behind a goal, in its own penalty area when that
// area already holds the most players allowed, or (for most moves) next to the ball. Candidates
// are tried in order of distance from the player's present position, AgentRadius apart, at most
// MaxNumSafeRepositionAttempts of them; if none is safe the requested position is used.
#pragma once

#include <Eigen/Core>

#include "gaitforge/server/field_view.hpp"
#include "gaitforge/server/settings.hpp"

namespace gaitforge::server {

// A team's own penalty area (horizontal rectangle, goal line to front edge).
struct PenaltyArea {
  Eigen::Vector2d min_m;
  Eigen::Vector2d max_m;
  bool contains(const Eigen::Vector2d& xy_m) const;
};
PenaltyArea own_penalty_area(TeamSide side, const FieldSettings& field);

// Is `xy_m` forbidden because it lies inside or behind a goal (|x| > L/2, |y| < GoalWidth/2 + R)?
bool inside_or_behind_goal(const Eigen::Vector2d& xy_m, const FieldSettings& field);

// The players' positions and boxes as moves so far left them; one per referee cycle.
class SafeRepositioner {
 public:
  SafeRepositioner(const FieldView& view, const RuleSettings& rules, const FieldSettings& field);

  // The position for moving `side`/`unum` to `target_xy_m`; the player's recorded position
  // becomes the result. Unknown players get the target unchanged.
  Eigen::Vector2d place(TeamSide side, int unum, const Eigen::Vector2d& target_xy_m, bool avoid_ball);

  // Did the last place() find no safe position (and fall back to the target)?
  bool last_failed() const { return last_failed_; }

 private:
  bool unsafe(std::size_t mover, const Eigen::Vector2d& xy_m, bool avoid_ball) const;
  bool keep_out_of_area(std::size_t mover, const Eigen::Vector2d& from_m, Eigen::Vector2d& xy_m) const;
  void add_candidates(std::size_t mover, const Eigen::Vector2d& from_m, const Eigen::Vector2d& around_m,
                      std::vector<Eigen::Vector2d>& candidates) const;

  FieldView view_;
  RuleSettings rules_;
  FieldSettings field_;
  int inside_own_area_[2] = {0, 0};    // per side (left, right), players in their own area
  int moved_into_own_area_[2] = {0, 0};
  std::vector<bool> started_inside_own_area_;
  bool last_failed_ = false;
};

}  // namespace gaitforge::server
