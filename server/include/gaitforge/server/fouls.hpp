// The automatic referee's fouls while the game runs (WORLD.md §5.7): charging, touching (touch
// groups too large), illegal defence (too many in the own penalty area) and incapable (not
// standing or on the ground too long). Plain logic over the field view; the per-player counters
// live here. Thresholds are counted in cycles of `step_s`, as rcssserver3d counts them.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "gaitforge/server/field_view.hpp"
#include "gaitforge/server/settings.hpp"

namespace gaitforge::server {

// Where a sent-off player (and the trainer's repos) puts a player: beside the field on the side
// away from the ball, x = -+0.6 (7 - unum) (WORLD.md §5.7).
Eigen::Vector2d beside_field_position(TeamSide side, int unum, double ball_y_m, const FieldSettings& field);

class FoulJudge {
 public:
  FoulJudge(const RuleSettings& rules, const FieldSettings& field, double step_s);

  // Every cycle, paused or not: the torso velocities the charging rule averages (3 steps).
  void record_velocities(const FieldView& view);
  // The game is paused (BeforeKickOff, goal, game over): every counter starts again.
  void reset();
  // One cycle of a running game, after the play-mode rules: the fouls found, the pushes of
  // touching and illegal-defence offenders, and the lift and send-off of the others, appended to
  // `orders` (its fouls hold one record per offender and cycle, as the real server reports them).
  void judge(const FieldView& view, RefereeOrders& orders);
  // A referee move just put this player somewhere (charging ignores it for 1 s).
  void note_moved(TeamSide side, int unum);

 private:
  using Key = std::pair<TeamSide, int>;
  struct Player {
    int ground_cycles = 0;
    int not_standing_cycles = 0;
    int standing_cycles = 0;
    bool inside_own_area = false;
    bool was_inside_own_area = false;
    int own_goal_rank = 1;  // among the team, by distance to the own goal (illegal defence)
    int foul_cycles = 0;
    std::optional<FoulType> foul;
    int cycles_since_ball_touch = 0;
    int charging_cycles = 0;
    int cycles_since_moved = 0;
    std::array<Eigen::Vector3d, 3> velocities{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                              Eigen::Vector3d::Zero()};
    int last_touch_group_size = 1;
  };

  Player& player(const Key& key);
  void reset_player(Player& p) const;
  bool enforceable(const Key& key) const;
  double cycles(double time_s) const;
  void count_states(const FieldView& view);
  void judge_charging(const FieldView& view);
  void judge_positions(const FieldView& view, RefereeOrders& orders);
  void judge_touch_groups(const FieldView& view, RefereeOrders& orders);
  void penalise_illegal_defence(const PlayerOnField& offender, RefereeOrders& orders);
  void punish(const FieldView& view, RefereeOrders& orders);

  RuleSettings rules_;
  FieldSettings field_;
  double step_s_;
  std::map<Key, Player> players_;
  int inside_own_area_[2] = {0, 0};
};

}  // namespace gaitforge::server
