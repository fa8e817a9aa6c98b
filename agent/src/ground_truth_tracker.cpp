#include "gaitforge/agent/ground_truth_tracker.hpp"

#include <vector>

#include <fmt/format.h>

#include "gaitforge/nao/bodies.hpp"

namespace gaitforge::agent {
namespace {

Eigen::Vector3d position_of(const protocol::Matrix4& m) { return {m[12], m[13], m[14]}; }

Eigen::Matrix3d rotation_of(const protocol::Matrix4& m) {
  Eigen::Matrix3d r;
  for (int column = 0; column < 3; ++column) {
    for (int row = 0; row < 3; ++row) r(row, column) = m[4 * column + row];
  }
  return r;
}

}  // namespace

Result<bool> GroundTruthTracker::apply(std::string_view frame) {
  protocol::Result<protocol::MonitorFrame> parsed = protocol::parse_monitor_frame(frame, {protocol::NumberMode::lenient, {}});
  if (!parsed.ok()) {
    return Error{fmt::format("monitor frame {}: {} at byte {}", frames_ + 1, parsed.error().reason, parsed.error().offset)};
  }
  const protocol::Status status = scene_.apply(*parsed);
  ++frames_;
  if (!status.ok()) {
    return Error{fmt::format("monitor frame {}: {} at node {}", frames_, status.error().reason, status.error().offset)};
  }
  return true;
}

GroundTruth GroundTruthTracker::read(protocol::FieldSide side, int unum) const {
  GroundTruth truth;
  truth.game_time_s = scene_.state().time_s.value_or(0.0);
  const auto& nodes = scene_.nodes();
  if (const std::optional<std::uint32_t> ball = protocol::find_ball(scene_)) {
    truth.ball_m = position_of(nodes[*ball].world);
  }
  const std::optional<protocol::SceneAgent> agent = protocol::find_agent(scene_, side, unum);
  if (!agent) return truth;

  // The robot node's direct children are its bodies, in datasheet order.
  std::vector<std::uint32_t> body_nodes;
  for (std::uint32_t i = agent->root + 1; i < nodes[agent->root].subtree_end; i = nodes[i].subtree_end) {
    if (nodes[i].kind == protocol::SceneNodeKind::transform) body_nodes.push_back(i);
  }
  const std::span<const nao::BodySpec> bodies = nao::bodies_of_type(robot_type_);
  if (body_nodes.empty()) return truth;

  RobotPose pose;
  // The torso is the body carrying the naobody mesh; normally the first child.
  std::uint32_t torso = body_nodes.front();
  for (const protocol::RobotMesh& mesh : protocol::robot_meshes(scene_, *agent)) {
    if (mesh.body == "lfoot") pose.l_foot_m = position_of(mesh.body_world);
    if (mesh.body == "rfoot") pose.r_foot_m = position_of(mesh.body_world);
    if (mesh.body == "naobody") {
      for (std::uint32_t b : body_nodes) {
        if (mesh.node > b && mesh.node < nodes[b].subtree_end) torso = b;
      }
    }
  }
  pose.torso_m = position_of(nodes[torso].world);
  pose.torso_rotation = rotation_of(nodes[torso].world);

  if (body_nodes.size() == bodies.size() && torso == body_nodes.front()) {
    Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
    double mass = 0.0;
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      const Eigen::Vector3d centre = position_of(nodes[body_nodes[i]].world);
      weighted += bodies[i].mass_kg * centre;
      mass += bodies[i].mass_kg;
    }
    if (mass > 0.0) pose.centre_of_mass_m = weighted / mass;
  }
  truth.robot = pose;
  return truth;
}

}  // namespace gaitforge::agent
