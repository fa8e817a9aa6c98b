#include "gaitforge/protocol/monitor.hpp"
#include "gaitforge/protocol/number_format.hpp"

namespace gaitforge::protocol {

namespace {

void append_numbers(std::string& out, const double* values, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    out.push_back(' ');
    append_stream_default(out, values[i]);
  }
}

void item(std::string& out, std::string_view name, double value) {
  out.append("(").append(name);
  append_numbers(out, &value, 1);
  out.push_back(')');
}

void item(std::string& out, std::string_view name, int value) {
  out.append("(").append(name).push_back(' ');
  append_int(out, value);
  out.push_back(')');
}

void item(std::string& out, std::string_view name, std::string_view text) {
  out.append("(").append(name).push_back(' ');
  out.append(text).push_back(')');
}

template <class T>
void optional_item(std::string& out, std::string_view name, const std::optional<T>& value) {
  if (value) item(out, name, *value);
}

void write_colour(std::string& out, std::string_view name, const Rgba& c) {
  out.append(" (").append(name);
  append_numbers(out, c.data(), c.size());
  out.push_back(')');
}

// " (SLT m0 ... m15)" when the node carries a transform.
void write_slt(const SceneNode& n, std::string& out) {
  if (!n.slt) return;
  out.append(" (SLT");
  append_numbers(out, n.slt->data(), 16);
  out.push_back(')');
}

void write_full_attributes(const SceneNode& n, std::string& out) {
  switch (n.kind) {
    case SceneNodeKind::transform:
      out.append(" TRF (SLT");
      append_numbers(out, n.slt ? n.slt->data() : kIdentity4.data(), 16);
      out.push_back(')');
      break;
    case SceneNodeKind::light:
      out.append(" Light");
      write_colour(out, "setDiffuse", n.diffuse);
      write_colour(out, "setAmbient", n.ambient);
      write_colour(out, "setSpecular", n.specular);
      break;
    case SceneNodeKind::static_mesh:
    case SceneNodeKind::primitive_mesh: {
      const bool mesh_file = n.kind == SceneNodeKind::static_mesh;
      out.append(mesh_file ? " StaticMesh (setVisible " : " SMN (setVisible ");
      out.append(n.visible.value_or(true) ? "1)" : "0)");
      if (n.transparent) out.append(" (setTransparent)");
      if (!n.load.empty()) {
        out.append(" (load ").append(n.load);
        for (const std::string& p : n.load_params) out.append(" ").append(p);
        out.push_back(')');
      }
      out.append(" (sSc");
      append_numbers(out, n.scale.data(), 3);
      out.push_back(')');
      if (mesh_file) {
        // Upstream writes no space before resetMaterials (§8.2), and omits it without materials.
        if (!n.materials.empty()) {
          out.append("(resetMaterials");
          for (const std::string& m : n.materials) out.append(" ").append(m);
          out.push_back(')');
        }
      } else if (!n.material.empty()) {
        out.append(" (sMat ").append(n.material).push_back(')');
      }
      break;
    }
    case SceneNodeKind::unchanged:
      write_slt(n, out);
      break;
  }
}

void write_delta_attributes(const SceneNode& n, std::string& out) {
  switch (n.kind) {
    case SceneNodeKind::static_mesh:
    case SceneNodeKind::primitive_mesh:
      out.append(n.kind == SceneNodeKind::static_mesh ? " StaticMesh" : " SMN");
      if (n.visible) out.append(*n.visible ? " (setVisible 1)" : " (setVisible 0)");
      break;
    case SceneNodeKind::transform:
    case SceneNodeKind::light:
    case SceneNodeKind::unchanged:
      write_slt(n, out);
      break;
  }
}

}  // namespace

void write_monitor_game_state(const MonitorGameState& s, std::string& out) {
  out.push_back('(');
  for (const MonitorParameter& p : s.parameters) item(out, p.name, p.value);
  if (!s.play_modes.empty()) {
    out.append("(play_modes");
    for (const std::string& m : s.play_modes) out.append(" ").append(m);
    out.push_back(')');
  }
  optional_item(out, "time", s.time_s);
  optional_item(out, "team_left", s.team_left);
  optional_item(out, "team_right", s.team_right);
  optional_item(out, "half", s.half);
  optional_item(out, "score_left", s.score_left);
  optional_item(out, "score_right", s.score_right);
  optional_item(out, "play_mode", s.play_mode);
  for (const Foul& f : s.fouls) {
    out.append("(foul");
    for (int value : {f.index, f.type, f.team, f.unum}) {
      out.push_back(' ');
      append_int(out, value);
    }
    out.push_back(')');
  }
  optional_item(out, "pass_mode_score_wait_left", s.pass_mode_score_wait_left_s);
  optional_item(out, "pass_mode_score_wait_right", s.pass_mode_score_wait_right_s);
  for (const std::string& u : s.unknown) out.append(u);
  out.push_back(')');
}

void write_scene_node(const SceneNode& node, MonitorFrameKind kind, std::string& out) {
  out.append("(nd");
  if (kind == MonitorFrameKind::full) write_full_attributes(node, out); else write_delta_attributes(node, out);
  for (const SceneNode& child : node.children) write_scene_node(child, kind, out);
  out.push_back(')');
}

void write_monitor_frame(const MonitorFrame& frame, std::string& out) {
  write_monitor_game_state(frame.state, out);
  out.append(frame.kind == MonitorFrameKind::full ? "(RSG " : "(RDS ");
  append_int(out, frame.version_major);
  out.push_back(' ');
  append_int(out, frame.version_minor);
  out.append(")(");
  for (const SceneNode& node : frame.nodes) write_scene_node(node, frame.kind, out);
  out.push_back(')');
}

}  // namespace gaitforge::protocol
