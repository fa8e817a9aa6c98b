// The scene as the monitor port shows it (PROTOCOL.md §8.2, in the node order of the recorded
// rcssserver3d 0.7.3 stream): lights, field, skybox, goals, walls, flags, lines, ball, then one
// top-level node per connected agent. Full frames write it whole; deltas carry only the
// transforms that moved by more than 0.005 since they were last sent.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gaitforge/protocol/monitor.hpp"
#include "gaitforge/server/settings.hpp"
#include "gaitforge/sim/ball.hpp"
#include "gaitforge/sim/ground_truth.hpp"

namespace gaitforge::server {

// What one agent's top-level node shows.
struct AgentScene {
  // Empty while the agent has no body (its node is then an empty transform).
  std::vector<sim::Transform> bodies;  // in nao::bodies_of_type(robot_type) order
  int robot_type = 0;
  int unum = 0;             // 0 before a successful init: materials stay matNum / matTeam
  bool right_team = false;
};

// The static part of the scene for a field (built once).
std::vector<protocol::SceneNode> static_scene_nodes(const FieldSettings& field);

// The ball's node: its transform is the ball body's pose (rotation and position), as the
// recorded stream writes every body's.
protocol::SceneNode ball_node(const sim::BallState& ball, const FieldSettings& field);

protocol::SceneNode agent_node(const AgentScene& agent);

// The same nodes with only their poses set anew (the rest stays as built).
void move_ball_node(protocol::SceneNode& node, const sim::BallState& ball);
// False, the node unchanged, when `bodies` do not fit it (a body built or removed since).
bool move_agent_node(protocol::SceneNode& node, const std::vector<sim::Transform>& bodies);

// A rotation as rcssserver3d computes it from Euler angles: Rx * Ry * Rz in single precision.
protocol::Matrix4 rotation_xyz_deg(double x_deg, double y_deg, double z_deg);

// Turns successive full scenes of the same shape into delta trees.
class DeltaEncoder {
 public:
  // Call after a full frame went out with `nodes`: they become the values last sent, and the
  // next delta repeats every mesh's visibility (as the recording shows).
  void reset(std::span<const protocol::SceneNode> nodes);
  // The delta of `nodes` against the values last sent, into `out`; updates them. `out` keeps
  // its nodes from the last delta (the scene's shape rarely changes), so a frame allocates none.
  void delta(std::span<const protocol::SceneNode> nodes, std::vector<protocol::SceneNode>& out);

 private:
  void delta_of(const protocol::SceneNode& node, protocol::SceneNode& out, std::size_t& transform_index,
                std::size_t& mesh_index);
  std::vector<protocol::Matrix4> sent_transforms_;  // pre-order over transform nodes
  std::vector<bool> sent_visible_;                 // pre-order over mesh nodes
  bool repeat_visibility_ = false;
};

}  // namespace gaitforge::server
