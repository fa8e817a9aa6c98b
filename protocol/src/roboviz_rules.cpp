// How RoboViz finds agents and the ball in the scene (PROTOCOL.md §8.3).
#include "gaitforge/protocol/monitor.hpp"

#include <algorithm>

namespace gaitforge::protocol {

namespace {

bool is_mesh(SceneNodeKind kind) {
  return kind == SceneNodeKind::static_mesh || kind == SceneNodeKind::primitive_mesh;
}

// matNum<digits> -> the number.
std::optional<int> uniform_number(std::string_view material) {
  constexpr std::string_view kPrefix = "matNum";
  if (!material.starts_with(kPrefix) || material.size() == kPrefix.size() || material.size() > kPrefix.size() + 3) {
    return std::nullopt;
  }
  int unum = 0;
  for (char c : material.substr(kPrefix.size())) {
    if (c < '0' || c > '9') return std::nullopt;
    unum = unum * 10 + (c - '0');
  }
  return unum;
}

}  // namespace

std::vector<SceneAgent> find_agents(const MonitorScene& scene) {
  std::vector<SceneAgent> agents;
  const auto& nodes = scene.nodes();
  for (std::uint32_t i = 0; i < nodes.size(); ++i) {
    const auto& n = nodes[i];
    if (!is_mesh(n.kind)) continue;
    if (!agents.empty() && agents.back().root == n.top_level) continue;
    std::optional<int> unum;
    std::optional<FieldSide> side;
    for (const std::string& m : n.materials) {
      if (auto u = uniform_number(m)) unum = u;
      if (m == "matLeft") side = FieldSide::left;
      if (m == "matRight") side = FieldSide::right;
    }
    if (unum && side) agents.push_back({*unum, *side, n.top_level});
  }
  return agents;
}

std::optional<SceneAgent> find_agent(const MonitorScene& scene, FieldSide side, int unum) {
  for (const SceneAgent& a : find_agents(scene)) {
    if (a.side == side && a.unum == unum) return a;
  }
  return std::nullopt;
}

std::optional<std::uint32_t> find_ball(const MonitorScene& scene) {
  const auto& nodes = scene.nodes();
  for (std::uint32_t i = 0; i < nodes.size(); ++i) {
    if (is_mesh(nodes[i].kind) && nodes[i].load.ends_with("soccerball.obj")) return i;
  }
  return std::nullopt;
}

std::vector<RobotMesh> robot_meshes(const MonitorScene& scene, const SceneAgent& agent) {
  std::vector<RobotMesh> meshes;
  const auto& nodes = scene.nodes();
  if (agent.root >= nodes.size()) return meshes;
  const std::uint32_t body_depth = nodes[agent.root].depth + 1;
  for (std::uint32_t i = agent.root + 1; i < nodes[agent.root].subtree_end; ++i) {
    if (nodes[i].kind != SceneNodeKind::static_mesh) continue;
    std::uint32_t body = i;
    while (nodes[body].depth > body_depth) body = nodes[body].parent;
    meshes.push_back({body_name_from_mesh(nodes[i].load), nodes[i].load, i, nodes[body].world, nodes[i].world});
  }
  return meshes;
}

std::string body_name_from_mesh(std::string_view load) {
  if (const auto slash = load.rfind('/'); slash != std::string_view::npos) load.remove_prefix(slash + 1);
  if (load.ends_with(".obj")) load.remove_suffix(4);
  while (!load.empty() && (load.back() == 'G' || (load.back() >= '0' && load.back() <= '9'))) load.remove_suffix(1);
  return std::string(load);
}

}  // namespace gaitforge::protocol
