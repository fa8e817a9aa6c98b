#include "gaitforge/protocol/monitor.hpp"

namespace gaitforge::protocol {

namespace {

using FlatNode = MonitorScene::FlatNode;

void flatten(const SceneNode& n, std::uint32_t parent, std::uint32_t top_level, std::uint32_t depth,
             std::vector<FlatNode>& out) {
  const auto index = static_cast<std::uint32_t>(out.size());
  FlatNode& f = out.emplace_back();
  f.kind = n.kind;
  f.parent = parent;
  f.top_level = parent == kNoNode ? index : top_level;
  f.depth = depth;
  f.child_count = static_cast<std::uint32_t>(n.children.size());
  if (n.slt) f.local = *n.slt;
  f.visible = n.visible.value_or(true);
  f.load = n.load;
  if (n.kind == SceneNodeKind::primitive_mesh) f.materials = {n.material}; else f.materials = n.materials;
  for (const SceneNode& child : n.children) flatten(child, index, out[index].top_level, depth + 1, out);
  out[index].subtree_end = static_cast<std::uint32_t>(out.size());
}

bool compatible(SceneNodeKind stored, SceneNodeKind delta) {
  if (delta == SceneNodeKind::unchanged) return stored == SceneNodeKind::transform || stored == SceneNodeKind::light;
  return stored == delta;
}

// Checks that the delta subtree has the stored shape; `at` walks the stored pre-order.
std::optional<Error> check_shape(const SceneNode& n, const std::vector<FlatNode>& nodes, std::uint32_t& at) {
  if (at >= nodes.size()) return Error{at, "delta has more nodes than the scene"};
  const FlatNode& stored = nodes[at];
  if (!compatible(stored.kind, n.kind)) return Error{at, "delta node kind differs from the scene"};
  if (n.slt && stored.kind != SceneNodeKind::transform) return Error{at, "delta moves a node that is no transform"};
  if (stored.child_count != n.children.size()) return Error{at, "delta child count differs from the scene"};
  ++at;
  for (const SceneNode& child : n.children) {
    if (auto e = check_shape(child, nodes, at)) return e;
  }
  return std::nullopt;
}

void apply_delta(const SceneNode& n, std::vector<FlatNode>& nodes, std::uint32_t& at) {
  FlatNode& stored = nodes[at++];
  if (n.slt) stored.local = *n.slt;
  if (n.visible) stored.visible = *n.visible;
  for (const SceneNode& child : n.children) apply_delta(child, nodes, at);
}

void update_world(std::vector<FlatNode>& nodes) {
  // Pre-order: a parent's world transform is ready before its children's.
  for (FlatNode& f : nodes) {
    const Matrix4& parent = f.parent == kNoNode ? kIdentity4 : nodes[f.parent].world;
    f.world = f.kind == SceneNodeKind::transform ? multiply(parent, f.local) : parent;
  }
}

void merge_state(const MonitorGameState& frame, MonitorGameState& state) {
  if (!frame.parameters.empty()) state.parameters = frame.parameters;
  if (!frame.play_modes.empty()) state.play_modes = frame.play_modes;
  const auto keep = [](const auto& from, auto& to) {
    if (from) to = from;
  };
  keep(frame.time_s, state.time_s);
  keep(frame.team_left, state.team_left);
  keep(frame.team_right, state.team_right);
  keep(frame.half, state.half);
  keep(frame.score_left, state.score_left);
  keep(frame.score_right, state.score_right);
  keep(frame.play_mode, state.play_mode);
  state.fouls = frame.fouls;
  state.pass_mode_score_wait_left_s = frame.pass_mode_score_wait_left_s;
  state.pass_mode_score_wait_right_s = frame.pass_mode_score_wait_right_s;
  state.unknown = frame.unknown;
}

}  // namespace

Matrix4 multiply(const Matrix4& a, const Matrix4& b) {
  Matrix4 r{};
  for (int col = 0; col < 4; ++col) {
    for (int row = 0; row < 4; ++row) {
      double sum = 0.0;
      for (int k = 0; k < 4; ++k) sum += a[static_cast<std::size_t>(k * 4 + row)] * b[static_cast<std::size_t>(col * 4 + k)];
      r[static_cast<std::size_t>(col * 4 + row)] = sum;
    }
  }
  return r;
}

Status MonitorScene::apply(const MonitorFrame& frame) {
  if (frame.kind == MonitorFrameKind::full) {
    std::vector<FlatNode> nodes;
    for (const SceneNode& n : frame.nodes) {
      if (n.kind == SceneNodeKind::unchanged) return Error{nodes.size(), "full frame node without a type"};
      flatten(n, kNoNode, 0, 0, nodes);
    }
    nodes_ = std::move(nodes);
  } else {
    if (nodes_.empty() && !frame.nodes.empty()) return Error{0, "delta before any full frame"};
    std::uint32_t at = 0;
    for (const SceneNode& n : frame.nodes) {
      if (auto e = check_shape(n, nodes_, at)) return *e;
    }
    if (at != nodes_.size()) return Error{at, "delta has fewer nodes than the scene"};
    at = 0;
    for (const SceneNode& n : frame.nodes) apply_delta(n, nodes_, at);
  }
  update_world(nodes_);
  merge_state(frame.state, state_);
  return {};
}

}  // namespace gaitforge::protocol
