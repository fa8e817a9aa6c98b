// What the referee sees of the world after a physics step, and what it orders back. Plain data:
// the server fills the view from the sim and realises the orders.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "gaitforge/server/play_mode.hpp"

namespace gaitforge::server {

struct PlayerOnField {
  TeamSide side = TeamSide::none;
  int unum = 0;
  Eigen::Vector3d torso_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d torso_velocity_m_s = Eigen::Vector3d::Zero();
  // Horizontal bounding box of the robot's bodies, relative to the torso centre.
  Eigen::Vector2d box_min_offset_m{-0.1, -0.1};
  Eigen::Vector2d box_max_offset_m{0.1, 0.1};
};

// A player by team and uniform number (who touched the ball, who touched whom).
struct BallTouch {
  TeamSide side = TeamSide::none;
  int unum = 0;
  bool operator==(const BallTouch&) const = default;
};

// Two players whose bodies touched in the last step (teammates or opponents), once per pair,
// with the mean of all their contact points.
struct PlayerContact {
  BallTouch a;
  BallTouch b;
  Eigen::Vector3d mean_point_m = Eigen::Vector3d::Zero();
};

// The world after a physics step, as the referee needs it. Only players with a team.
struct FieldView {
  Eigen::Vector3d ball_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d ball_velocity_m_s = Eigen::Vector3d::Zero();
  std::vector<PlayerOnField> players;
  std::vector<BallTouch> touches;  // robots in contact with the ball in the last step
  std::vector<PlayerContact> contacts;
  int connected_agents = 0;  // the indirect-kick rules apply with more than 2
};

// The player `side`/`unum` of the view, or nullptr.
inline const PlayerOnField* find_player(const FieldView& view, TeamSide side, int unum) {
  for (const auto& player : view.players) {
    if (player.side == side && player.unum == unum) return &player;
  }
  return nullptr;
}

// Move a player's torso to `xy_m` rigidly (tilt and heading kept); `z_m` absent = height kept.
// A safe move is first adjusted by the safe repositioning of WORLD.md §5.7, which keeps it off
// other players, out of the goals and of a full own penalty area, and (avoid_ball) 1 m from the
// ball.
struct PlayerMove {
  TeamSide side = TeamSide::none;
  int unum = 0;
  Eigen::Vector2d xy_m = Eigen::Vector2d::Zero();
  std::optional<double> z_m;
  bool safe = true;
  bool avoid_ball = true;
};

// (foul <index> <type> <team> <unum>) types of PROTOCOL.md §8.2.
enum class FoulType { crowding = 0, touching = 1, illegal_defence = 2, illegal_attack = 3, incapable = 4,
                      kick_off = 5, charging = 6, self_collision = 7 };

struct FoulRecord {
  FoulType type = FoulType::crowding;
  TeamSide side = TeamSide::none;
  int unum = 0;
};

// What the server must do to the world: put the ball at rest somewhere, move players; and the
// fouls to report to monitors.
struct RefereeOrders {
  std::optional<Eigen::Vector3d> ball_m;
  std::vector<PlayerMove> moves;
  std::vector<FoulRecord> fouls;
};

}  // namespace gaitforge::server
