#include "gaitforge/protocol/monitor.hpp"
#include "sexp_access.hpp"

namespace gaitforge::protocol {

namespace {

using detail::NodeRef;

// A node of an earlier frame made ready for reuse: every field as a new node's, the storage of
// its strings and vectors kept.
void clear_keeping_storage(SceneNode& n) {
  n.kind = SceneNodeKind::transform;
  n.slt.reset();
  n.diffuse = n.ambient = n.specular = Rgba{};
  n.visible.reset();
  n.transparent = false;
  n.load.clear();
  n.load_params.clear();
  n.scale = {1, 1, 1};
  n.materials.clear();
  n.material.clear();
}

// The next node of `nodes`, reusing the `used`-th one if an earlier frame left it there.
SceneNode& next_node(std::vector<SceneNode>& nodes, std::size_t& used) {
  if (used == nodes.size()) {
    ++used;
    return nodes.emplace_back();
  }
  SceneNode& n = nodes[used++];
  clear_keeping_storage(n);
  return n;
}

struct MonitorReader {
  NumberMode mode;

  std::optional<Error> state_item(NodeRef item, MonitorGameState& s) const {
    const std::string_view name = item.head();
    const auto bad = [&] { return Error{item.offset(), "malformed game-state item"}; };
    const auto set_int = [&](std::optional<int>& field) -> std::optional<Error> {
      int v = 0;
      if (!detail::read_int_value(item, mode, v)) return bad();
      field = v;
      return std::nullopt;
    };
    const auto set_double = [&](std::optional<double>& field) -> std::optional<Error> {
      double v = 0.0;
      if (!detail::read_value(item, mode, v)) return bad();
      field = v;
      return std::nullopt;
    };
    if (name == "time") return set_double(s.time_s);
    if (name == "half") return set_int(s.half);
    if (name == "score_left") return set_int(s.score_left);
    if (name == "score_right") return set_int(s.score_right);
    if (name == "play_mode") return set_int(s.play_mode);
    if (name == "pass_mode_score_wait_left") return set_double(s.pass_mode_score_wait_left_s);
    if (name == "pass_mode_score_wait_right") return set_double(s.pass_mode_score_wait_right_s);
    if (name == "team_left" || name == "team_right") {
      std::optional<std::string>& team = name == "team_left" ? s.team_left : s.team_right;
      if (!detail::read_atom_value(item, team.emplace())) return bad();
      return std::nullopt;
    }
    if (name == "play_modes") {
      s.play_modes.clear();
      for (NodeRef mode_name = item.child(1); mode_name.valid(); mode_name = mode_name.next()) {
        if (!mode_name.is_atom()) return bad();
        detail::assign_atom(mode_name, s.play_modes.emplace_back());
      }
      return std::nullopt;
    }
    if (name == "foul") {
      std::array<double, 4> v{};
      if (!detail::read_values<4>(item, mode, v)) return bad();
      s.fouls.push_back({static_cast<int>(v[0]), static_cast<int>(v[1]), static_cast<int>(v[2]), static_cast<int>(v[3])});
      return std::nullopt;
    }
    // The initial block: (Name number).
    if (item.size() == 2 && item.child(1).is_atom()) {
      if (const auto value = to_double_strict(item.child(1).text()); value && !name.empty()) {
        s.parameters.push_back({std::string(name), *value});
        return std::nullopt;
      }
    }
    s.unknown.emplace_back(item.text());
    return std::nullopt;
  }

  std::optional<Error> node(NodeRef list, SceneNode& out) const {
    const auto bad = [&](NodeRef at) { return Error{at.offset(), "malformed scene node"}; };
    if (!list.is_list() || list.head() != "nd") return bad(list);
    NodeRef at = list.child(1);
    out.kind = SceneNodeKind::unchanged;
    std::size_t children = 0;
    if (at.valid() && at.is_atom()) {
      const std::string_view type = at.text();
      if (type == "TRF") out.kind = SceneNodeKind::transform;
      else if (type == "Light") out.kind = SceneNodeKind::light;
      else if (type == "StaticMesh") out.kind = SceneNodeKind::static_mesh;
      else if (type == "SMN") out.kind = SceneNodeKind::primitive_mesh;
      else return Error{at.offset(), "unknown scene node type"};
      at = at.next();
    }
    for (; at.valid(); at = at.next()) {
      if (!at.is_list()) return bad(at);
      const std::string_view name = at.head();
      if (name == "nd") {
        if (auto e = node(at, next_node(out.children, children))) {
          out.children.resize(children);
          return e;
        }
      } else if (name == "SLT") {
        if (!detail::read_values<16>(at, mode, out.slt.emplace())) return bad(at);
      } else if (name == "setDiffuse" || name == "setAmbient" || name == "setSpecular") {
        Rgba& colour = name == "setDiffuse" ? out.diffuse : name == "setAmbient" ? out.ambient : out.specular;
        if (!detail::read_values<4>(at, mode, colour)) return bad(at);
      } else if (name == "setVisible") {
        int visible = 0;
        if (!detail::read_int_value(at, mode, visible)) return bad(at);
        out.visible = visible != 0;
      } else if (name == "setTransparent") {
        out.transparent = true;
      } else if (name == "load") {
        const NodeRef file = at.child(1);
        if (!file.valid() || !file.is_atom()) return bad(at);
        detail::assign_atom(file, out.load);
        for (NodeRef p = file.next(); p.valid(); p = p.next()) {
          if (!p.is_atom()) return bad(p);
          detail::assign_atom(p, out.load_params.emplace_back());
        }
      } else if (name == "sSc") {
        if (!detail::read_values<3>(at, mode, out.scale)) return bad(at);
      } else if (name == "resetMaterials") {
        for (NodeRef m = at.child(1); m.valid(); m = m.next()) {
          if (!m.is_atom()) return bad(m);
          detail::assign_atom(m, out.materials.emplace_back());
        }
      } else if (name == "sMat") {
        if (!detail::read_atom_value(at, out.material)) return bad(at);
      }
      // Other attributes are ignored: RoboViz does the same.
    }
    out.children.resize(children);
    return std::nullopt;
  }
};

}  // namespace

Status parse_monitor_frame(std::string_view frame, MonitorFrame& out, const MonitorOptions& options) {
  thread_local Document doc;
  if (const Status syntax = parse_sexp(frame, doc, options.limits); !syntax) return syntax.error();
  const MonitorReader read{options.numbers};
  out.state = MonitorGameState{};
  out.kind = MonitorFrameKind::full;
  out.version_major = 0;
  out.version_minor = 1;
  if (doc.root_count() != 3) {
    out.nodes.clear();
    return Error{0, "monitor frame needs state, header and scene"};
  }
  std::size_t nodes = 0;
  const auto failed = [&](const Error& error) {
    out.nodes.resize(nodes);
    return error;
  };
  const NodeRef state = *doc.roots().begin();
  if (!state.is_list()) return failed(Error{state.offset(), "game state must be a list"});
  for (NodeRef item : state.children()) {
    if (!item.is_list()) return failed(Error{item.offset(), "game-state item must be a list"});
    if (auto e = read.state_item(item, out.state)) return failed(*e);
  }
  const NodeRef header = state.next();
  const std::string_view type = header.head();
  if (type != "RSG" && type != "RDS") return failed(Error{header.offset(), "header must be RSG or RDS"});
  out.kind = type == "RSG" ? MonitorFrameKind::full : MonitorFrameKind::delta;
  if (header.size() != 3 || !detail::read_int(header.child(1), NumberMode::strict, out.version_major) ||
      !detail::read_int(header.child(2), NumberMode::strict, out.version_minor)) {
    return failed(Error{header.offset(), "header needs major and minor version"});
  }
  const NodeRef scene = header.next();
  if (!scene.is_list()) return failed(Error{scene.offset(), "scene must be a list"});
  for (NodeRef node : scene.children()) {
    if (auto e = read.node(node, next_node(out.nodes, nodes))) return failed(*e);
  }
  out.nodes.resize(nodes);
  return {};
}

Expected<MonitorFrame> parse_monitor_frame(std::string_view frame, const MonitorOptions& options) {
  MonitorFrame out;
  if (const Status status = parse_monitor_frame(frame, out, options); !status) return status.error();
  return out;
}

}  // namespace gaitforge::protocol
