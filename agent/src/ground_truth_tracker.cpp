#include "gaitforge/agent/ground_truth_tracker.hpp"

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

Status GroundTruthTracker::apply(std::string_view frame) {
  const Status parsed = protocol::parse_monitor_frame(frame, frame_, {protocol::NumberMode::lenient, {}});
  if (!parsed.ok()) {
    return Error{fmt::format("monitor frame {}: {} at byte {}", frames_ + 1, parsed.error().message(), *parsed.error().offset())};
  }
  const Status status = scene_.apply(frame_);
  ++frames_;
  if (!status.ok()) {
    return Error{fmt::format("monitor frame {}: {} at node {}", frames_, status.error().message(), *status.error().offset())};
  }
  if (frame_.kind == protocol::MonitorFrameKind::full) places_.reset();
  return success();
}

const GroundTruthTracker::Places& GroundTruthTracker::places(protocol::FieldSide side, int unum) {
  if (places_ && places_->side == side && places_->unum == unum) return *places_;
  Places& found = places_.emplace(Places{.side = side, .unum = unum});
  found.ball = protocol::find_ball(scene_);
  const std::optional<protocol::SceneAgent> agent = protocol::find_agent(scene_, side, unum);
  if (!agent) return found;
  found.has_agent = true;
  const auto& nodes = scene_.nodes();
  // The robot node's direct children are its bodies, in datasheet order.
  for (std::uint32_t i = agent->root + 1; i < nodes[agent->root].subtree_end; i = nodes[i].subtree_end) {
    if (nodes[i].kind == protocol::SceneNodeKind::transform) found.bodies.push_back(i);
  }
  if (found.bodies.empty()) return found;
  // The torso is the body carrying the naobody mesh; normally the first child.
  found.torso = found.bodies.front();
  const std::uint32_t body_depth = nodes[agent->root].depth + 1;
  for (const protocol::RobotMesh& mesh : protocol::robot_meshes(scene_, *agent)) {
    std::uint32_t body = mesh.node;
    while (nodes[body].depth > body_depth) body = nodes[body].parent;
    if (mesh.body == "lfoot") found.l_foot = body;
    if (mesh.body == "rfoot") found.r_foot = body;
    if (mesh.body == "naobody") {
      for (std::uint32_t b : found.bodies) {
        if (mesh.node > b && mesh.node < nodes[b].subtree_end) found.torso = b;
      }
    }
  }
  return found;
}

GroundTruth GroundTruthTracker::read(protocol::FieldSide side, int unum) {
  GroundTruth truth;
  truth.game_time_s = scene_.state().time_s.value_or(0.0);
  const Places& at = places(side, unum);
  const auto& nodes = scene_.nodes();
  if (at.ball) truth.ball_m = position_of(nodes[*at.ball].world);
  if (!at.has_agent || at.bodies.empty()) return truth;

  RobotPose pose;
  if (at.l_foot) pose.l_foot_m = position_of(nodes[*at.l_foot].world);
  if (at.r_foot) pose.r_foot_m = position_of(nodes[*at.r_foot].world);
  pose.torso_m = position_of(nodes[at.torso].world);
  pose.torso_rotation = rotation_of(nodes[at.torso].world);

  const std::span<const nao::BodySpec> bodies = nao::bodies_of_type(robot_type_);
  if (at.bodies.size() == bodies.size() && at.torso == at.bodies.front()) {
    Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
    double mass = 0.0;
    pose.bodies.reserve(bodies.size());
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      const protocol::Matrix4& world = nodes[at.bodies[i]].world;
      pose.bodies.push_back({position_of(world), rotation_of(world)});
      weighted += bodies[i].mass_kg * pose.bodies.back().centre_m;
      mass += bodies[i].mass_kg;
    }
    if (mass > 0.0) pose.centre_of_mass_m = weighted / mass;
  }
  truth.robot = pose;
  return truth;
}

}  // namespace gaitforge::agent
