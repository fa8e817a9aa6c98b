#include "gaitforge/view/page_messages.hpp"

#include <charconv>
#include <cmath>
#include <set>

#include "gaitforge/nao/bodies.hpp"

namespace gaitforge::view {

namespace {

constexpr int kPositionDecimals = 4;    // 0.1 mm
constexpr int kQuaternionDecimals = 5;

// Rotation part of a column-major matrix as a unit quaternion (x, y, z, w).
std::array<double, 4> quaternion(const protocol::Matrix4& m) {
  const double r00 = m[0], r10 = m[1], r20 = m[2];
  const double r01 = m[4], r11 = m[5], r21 = m[6];
  const double r02 = m[8], r12 = m[9], r22 = m[10];
  std::array<double, 4> q{};
  const double trace = r00 + r11 + r22;
  if (trace > 0) {
    const double s = std::sqrt(trace + 1.0) * 2;
    q = {(r21 - r12) / s, (r02 - r20) / s, (r10 - r01) / s, 0.25 * s};
  } else if (r00 > r11 && r00 > r22) {
    const double s = std::sqrt(1.0 + r00 - r11 - r22) * 2;
    q = {0.25 * s, (r01 + r10) / s, (r02 + r20) / s, (r21 - r12) / s};
  } else if (r11 > r22) {
    const double s = std::sqrt(1.0 + r11 - r00 - r22) * 2;
    q = {(r01 + r10) / s, 0.25 * s, (r12 + r21) / s, (r02 - r20) / s};
  } else {
    const double s = std::sqrt(1.0 + r22 - r00 - r11) * 2;
    q = {(r02 + r20) / s, (r12 + r21) / s, 0.25 * s, (r10 - r01) / s};
  }
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (norm > 0) {
    for (double& c : q) c /= norm;
  }
  return q;
}

std::vector<BodyShape> build_body_shapes() {
  std::vector<BodyShape> shapes;
  std::set<std::string> seen;
  for (int type = 0; type <= 4; ++type) {
    for (const nao::BodySpec& body : nao::bodies_of_type(type)) {
      if (body.visual.kind != nao::Visual::Kind::static_mesh) continue;
      std::string name = protocol::body_name_from_mesh(body.visual.model);
      if (!seen.insert(name).second) continue;
      const bool sphere = body.shape == nao::Shape::sphere;
      shapes.push_back({std::move(name), sphere ? "sphere" : "box",
                        {body.size_m.x, sphere ? 0.0 : body.size_m.y, sphere ? 0.0 : body.size_m.z}});
    }
  }
  return shapes;
}

// The index of a part's name in robot_body_shapes(), or its size for a mesh the datasheet does
// not know (the page draws those as small cubes).
std::size_t body_index(const std::string& name) {
  const auto& shapes = robot_body_shapes();
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    if (shapes[i].name == name) return i;
  }
  return shapes.size();
}

void append_key(std::string& out, std::string_view key) {
  if (out.back() != '{') out.push_back(',');
  append_json_string(out, key);
  out.push_back(':');
}

template <class Values>
void append_numbers(std::string& out, const Values& values, int decimals) {
  out.push_back('[');
  bool first = true;
  for (double v : values) {
    if (!first) out.push_back(',');
    first = false;
    append_json_number(out, v, decimals);
  }
  out.push_back(']');
}

void append_optional_int(std::string& out, std::string_view key, const std::optional<int>& value) {
  append_key(out, key);
  if (value) out.append(std::to_string(*value)); else out.append("null");
}

}  // namespace

const std::vector<BodyShape>& robot_body_shapes() {
  static const std::vector<BodyShape> shapes = build_body_shapes();
  return shapes;
}

void append_json_string(std::string& out, std::string_view text) {
  out.push_back('"');
  for (const char c : text) {
    switch (c) {
      case '"': out.append("\\\""); break;
      case '\\': out.append("\\\\"); break;
      case '\n': out.append("\\n"); break;
      case '\r': out.append("\\r"); break;
      case '\t': out.append("\\t"); break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          constexpr char kHex[] = "0123456789abcdef";
          out.append("\\u00").push_back(kHex[(c >> 4) & 0xf]);
          out.push_back(kHex[c & 0xf]);
        } else {
          out.push_back(c);
        }
    }
  }
  out.push_back('"');
}

void append_json_number(std::string& out, double value, int decimals) {
  if (!std::isfinite(value)) {
    out.append("null");
    return;
  }
  char buffer[64];
  auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
  if (error != std::errc{}) {
    out.append("null");
    return;
  }
  std::string_view text(buffer, static_cast<std::size_t>(end - buffer));
  if (text.find('.') != std::string_view::npos) {
    while (text.back() == '0') text.remove_suffix(1);
    if (text.back() == '.') text.remove_suffix(1);
  }
  if (text == "-0") text = "0";
  out.append(text);
}

std::string hello_message(bool live) {
  std::string out = "{";
  append_key(out, "type");
  append_json_string(out, "hello");
  append_key(out, "source");
  append_json_string(out, live ? "live" : "log");
  append_key(out, "bodies");
  out.push_back('[');
  for (const BodyShape& shape : robot_body_shapes()) {
    if (out.back() != '[') out.push_back(',');
    out.push_back('{');
    append_key(out, "name");
    append_json_string(out, shape.name);
    append_key(out, "shape");
    append_json_string(out, shape.shape);
    append_key(out, "size");
    append_numbers(out, shape.size_m, kPositionDecimals);
    out.push_back('}');
  }
  out.append("]}");
  return out;
}

std::string status_message(const SourceStatus& status) {
  std::string out = "{";
  append_key(out, "type");
  append_json_string(out, "status");
  append_key(out, "live");
  out.append(status.live ? "true" : "false");
  append_key(out, "connected");
  out.append(status.connected ? "true" : "false");
  append_key(out, "source");
  append_json_string(out, status.source);
  append_key(out, "message");
  append_json_string(out, status.message);
  if (!status.live) {
    append_key(out, "lines");
    out.append(std::to_string(status.lines));
    append_key(out, "playing");
    out.append(status.playing ? "true" : "false");
    append_key(out, "speed");
    append_json_number(out, status.speed, 3);
    append_key(out, "step");
    append_json_number(out, status.step_s, 4);
    append_key(out, "firstTime");
    append_json_number(out, status.first_time_s, 3);
    append_key(out, "lastTime");
    append_json_number(out, status.last_time_s, 3);
  }
  out.push_back('}');
  return out;
}

std::string scene_message(const protocol::MonitorScene& scene, std::int64_t frame, std::optional<std::size_t> log_line) {
  const protocol::MonitorGameState& state = scene.state();
  std::string out;
  out.reserve(1024 + scene.nodes().size() * 24);
  out.push_back('{');
  append_key(out, "type");
  append_json_string(out, "scene");
  append_key(out, "frame");
  out.append(std::to_string(frame));
  if (log_line) {
    append_key(out, "line");
    out.append(std::to_string(*log_line));
  }
  append_key(out, "time");
  append_json_number(out, state.time_s.value_or(0.0), 3);
  append_optional_int(out, "half", state.half);
  append_optional_int(out, "scoreLeft", state.score_left);
  append_optional_int(out, "scoreRight", state.score_right);
  append_key(out, "playMode");
  if (state.play_mode && *state.play_mode >= 0 && static_cast<std::size_t>(*state.play_mode) < state.play_modes.size()) {
    append_json_string(out, state.play_modes[static_cast<std::size_t>(*state.play_mode)]);
  } else {
    out.append("null");
  }
  append_key(out, "teamLeft");
  append_json_string(out, state.team_left.value_or(""));
  append_key(out, "teamRight");
  append_json_string(out, state.team_right.value_or(""));
  append_key(out, "field");
  out.push_back('{');
  for (const protocol::MonitorParameter& p : state.parameters) {
    if (p.name == "FieldLength" || p.name == "FieldWidth" || p.name == "GoalWidth" || p.name == "GoalDepth" ||
        p.name == "GoalHeight" || p.name == "BallRadius") {
      append_key(out, p.name);
      append_json_number(out, p.value, kPositionDecimals);
    }
  }
  out.push_back('}');
  append_key(out, "fouls");
  out.append(std::to_string(state.fouls.size()));
  append_key(out, "ball");
  if (const auto ball = protocol::find_ball(scene)) {
    append_numbers(out, protocol::translation(scene.nodes()[*ball].world), kPositionDecimals);
  } else {
    out.append("null");
  }
  append_key(out, "robots");
  out.push_back('[');
  for (const protocol::SceneAgent& agent : protocol::find_agents(scene)) {
    if (out.back() != '[') out.push_back(',');
    out.push_back('{');
    append_key(out, "side");
    append_json_string(out, agent.side == protocol::FieldSide::left ? "left" : "right");
    append_key(out, "unum");
    out.append(std::to_string(agent.unum));
    append_key(out, "parts");
    out.push_back('[');
    for (const protocol::RobotMesh& mesh : protocol::robot_meshes(scene, agent)) {
      if (out.back() != '[') out.push_back(',');
      out.push_back('[');
      out.append(std::to_string(body_index(mesh.body)));
      for (double v : protocol::translation(mesh.body_world)) {
        out.push_back(',');
        append_json_number(out, v, kPositionDecimals);
      }
      for (double v : quaternion(mesh.body_world)) {
        out.push_back(',');
        append_json_number(out, v, kQuaternionDecimals);
      }
      out.push_back(']');
    }
    out.append("]}");
  }
  out.append("]}");
  return out;
}

namespace {

// Appends the listed members of every sample as one flat array, e.g. x,y,z,x,y,z,...
template <class Get>
void append_samples(std::string& out, const std::vector<TraceSample>& samples, Get get, int decimals) {
  out.push_back('[');
  for (const TraceSample& sample : samples) {
    for (double v : get(sample)) {
      if (out.back() != '[') out.push_back(',');
      append_json_number(out, v, decimals);
    }
  }
  out.push_back(']');
}

void append_trace(std::string& out, const TrialTrace& trace) {
  const auto& samples = trace.samples;
  out.push_back('{');
  append_key(out, "file");
  append_json_string(out, trace.path);
  append_key(out, "time");
  append_samples(out, samples, [](const TraceSample& s) { return std::array{s.time_s}; }, 3);
  append_key(out, "com");
  append_samples(out, samples, [](const TraceSample& s) { return s.com_m; }, kPositionDecimals);
  append_key(out, "lfoot");
  append_samples(out, samples, [](const TraceSample& s) { return s.lfoot_m; }, kPositionDecimals);
  append_key(out, "rfoot");
  append_samples(out, samples, [](const TraceSample& s) { return s.rfoot_m; }, kPositionDecimals);
  append_key(out, "cop");
  if (trace.has_cop) append_samples(out, samples, [](const TraceSample& s) { return s.cop_m; }, kPositionDecimals);
  else out.append("null");
  append_key(out, "zmp");
  if (trace.has_zmp) append_samples(out, samples, [](const TraceSample& s) { return s.zmp_m; }, kPositionDecimals);
  else out.append("null");
  append_key(out, "supportMargin");
  if (trace.has_support_margin) {
    append_samples(out, samples, [](const TraceSample& s) { return std::array{s.support_margin_m}; }, kPositionDecimals);
  } else {
    out.append("null");
  }
  append_key(out, "placements");
  out.push_back('[');
  for (const FootPlacement& p : foot_placements(trace)) {
    if (out.back() != '[') out.push_back(',');
    append_numbers(out, std::array{p.left ? 1.0 : 0.0, p.start_s, p.end_s, p.x_m, p.y_m, p.yaw_deg}, kPositionDecimals);
  }
  out.append("]}");
}

}  // namespace

std::string overlay_message(const Overlay& overlay) {
  std::string out = "{";
  append_key(out, "type");
  append_json_string(out, "overlay");
  append_key(out, "trace");
  if (overlay.trace) append_trace(out, *overlay.trace); else out.append("null");
  append_key(out, "fitness");
  if (overlay.fitness) {
    out.push_back('{');
    append_key(out, "file");
    append_json_string(out, overlay.fitness_path);
    append_key(out, "terms");
    out.push_back('[');
    for (const FitnessTerm& term : *overlay.fitness) {
      if (out.back() != '[') out.push_back(',');
      out.push_back('[');
      append_json_string(out, term.name);
      out.push_back(',');
      append_json_number(out, term.value);
      out.append(term.boolean ? ",true]" : ",false]");
    }
    out.append("]}");
  } else {
    out.append("null");
  }
  append_key(out, "run");
  if (overlay.run) {
    out.push_back('{');
    append_key(out, "dir");
    append_json_string(out, overlay.run->dir.string());
    append_key(out, "open");
    if (overlay.open_generation) out.append(std::to_string(*overlay.open_generation)); else out.append("null");
    append_key(out, "generations");
    out.push_back('[');
    for (const RunGeneration& g : overlay.run->generations) {
      if (out.back() != '[') out.push_back(',');
      out.push_back('[');
      out.append(std::to_string(g.generation));
      out.push_back(',');
      if (g.best_fitness) append_json_number(out, *g.best_fitness); else out.append("null");
      out.append(g.kept_log ? ",true]" : ",false]");
    }
    out.append("]}");
  } else {
    out.append("null");
  }
  out.push_back('}');
  return out;
}

}  // namespace gaitforge::view
