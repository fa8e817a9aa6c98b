#include "monitor_scene.hpp"

#include <cmath>
#include <numbers>

#include "gaitforge/nao/bodies.hpp"

namespace gaitforge::server {
namespace {

using protocol::Matrix4;
using protocol::SceneNode;
using protocol::SceneNodeKind;

// A transform moved if any element changed by more than this since it was last sent.
constexpr double kDeltaThreshold = 0.005;

SceneNode transform(const Matrix4& slt, std::vector<SceneNode> children = {}) {
  SceneNode node;
  node.kind = SceneNodeKind::transform;
  node.slt = slt;
  node.children = std::move(children);
  return node;
}

Matrix4 translation(double x, double y, double z) {
  Matrix4 m = protocol::kIdentity4;
  m[12] = x;
  m[13] = y;
  m[14] = z;
  return m;
}

Matrix4 with_translation(Matrix4 m, double x, double y, double z) {
  m[12] = x;
  m[13] = y;
  m[14] = z;
  return m;
}

SceneNode light(const protocol::Rgba& ambient) {
  SceneNode node;
  node.kind = SceneNodeKind::light;
  node.diffuse = {1, 1, 1, 1};
  node.ambient = ambient;
  node.specular = {0.1, 0.1, 0.1, 1};
  return node;
}

SceneNode static_mesh(std::string load, std::array<double, 3> scale, std::vector<std::string> materials,
                      bool transparent = false) {
  SceneNode node;
  node.kind = SceneNodeKind::static_mesh;
  node.visible = true;
  node.transparent = transparent;
  node.load = std::move(load);
  node.scale = scale;
  node.materials = std::move(materials);
  return node;
}

SceneNode primitive(std::string load, std::vector<std::string> params, std::array<double, 3> scale,
                    std::string material, bool visible = true, bool transparent = false) {
  SceneNode node;
  node.kind = SceneNodeKind::primitive_mesh;
  node.visible = visible;
  node.transparent = transparent;
  node.load = std::move(load);
  node.load_params = std::move(params);
  node.scale = scale;
  node.material = std::move(material);
  return node;
}

std::vector<std::string> split_words(std::string_view text) {
  std::vector<std::string> words;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find(' ', start);
    const std::size_t stop = end == std::string_view::npos ? text.size() : end;
    if (stop > start) words.emplace_back(text.substr(start, stop - start));
    start = stop + 1;
  }
  return words;
}

// A goal (WORLD.md §3.3) at x = sign * (length/2 + depth/2), the right one turned 180 deg.
SceneNode goal(const FieldSettings& field, bool right) {
  const double half_depth = field.goal_depth_m / 2.0;
  const double x = (field.length_m / 2.0 + half_depth) * (right ? 1.0 : -1.0);
  const double half_height = field.goal_height_m / 2.0;
  const double post_y = field.goal_width_m / 2.0 + 0.02;  // posts 0.04 m thick outside the mouth
  Matrix4 placement = right ? rotation_xyz_deg(0, 0, 180) : protocol::kIdentity4;
  placement = with_translation(placement, x, 0.0, half_height);
  SceneNode mesh_holder = transform(
      with_translation(rotation_xyz_deg(90, 90, 0), half_depth, 0.0, -half_height),
      {static_mesh(right ? "models/rightsoccergoal.obj" : "models/leftsoccergoal.obj",
                   {field.goal_width_m + 0.08, field.goal_height_m + 0.08, field.goal_depth_m + 0.08},
                   {"naogoalnet", right ? "sky-blue" : "yellow"}, true)});
  return transform(placement,
                   {mesh_holder, transform(translation(0, -post_y, 0)), transform(translation(0, post_y, 0)),
                    transform(translation(-(half_depth - 0.02), 0, 0)),
                    transform(translation(0, 0, half_height + 0.02)),
                    transform(translation(half_depth, field.goal_width_m / 2.0, half_height)),
                    transform(translation(half_depth, -field.goal_width_m / 2.0, half_height))});
}

SceneNode wall(double x, double y, std::array<double, 3> size) {
  return transform(translation(x, y, 0), {primitive("StdUnitBox", {}, size, "matGrey")});
}

std::string resolve_material(std::string_view material, const AgentScene& agent) {
  if (agent.unum == 0) return std::string(material);
  if (material == "matNum") return "matNum" + std::to_string(agent.unum);
  if (material == "matTeam") return agent.right_team ? "matRight" : "matLeft";
  return std::string(material);
}

SceneNode visual_node(const nao::Visual& visual, const AgentScene& agent) {
  std::vector<std::string> materials;
  for (std::string_view m : visual.materials) {
    if (!m.empty()) materials.push_back(resolve_material(m, agent));
  }
  const std::array<double, 3> scale{visual.scale.x, visual.scale.y, visual.scale.z};
  if (visual.kind == nao::Visual::Kind::static_mesh) {
    SceneNode mesh = static_mesh(std::string(visual.model), scale, std::move(materials));
    if (visual.mesh_rotated) return transform(rotation_xyz_deg(-90, 0, 180), {std::move(mesh)});
    return mesh;
  }
  return primitive(std::string(visual.model), split_words(visual.model_args), scale,
                   materials.empty() ? std::string() : materials.front());
}

Matrix4 body_matrix(const sim::Transform& t) {
  Matrix4 m = protocol::kIdentity4;
  for (int col = 0; col < 3; ++col) {
    for (int row = 0; row < 3; ++row) m[static_cast<std::size_t>(col * 4 + row)] = t.rotation(row, col);
  }
  return with_translation(m, t.position_m.x(), t.position_m.y(), t.position_m.z());
}

bool moved(const Matrix4& a, const Matrix4& b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!(std::abs(a[i] - b[i]) <= kDeltaThreshold)) return true;
  }
  return false;
}

void collect(const SceneNode& node, std::vector<Matrix4>& transforms, std::vector<bool>& visible) {
  if (node.kind == SceneNodeKind::transform) transforms.push_back(node.slt.value_or(protocol::kIdentity4));
  if (node.kind == SceneNodeKind::static_mesh || node.kind == SceneNodeKind::primitive_mesh) {
    visible.push_back(node.visible.value_or(true));
  }
  for (const auto& child : node.children) collect(child, transforms, visible);
}

}  // namespace

Matrix4 rotation_xyz_deg(double x_deg, double y_deg, double z_deg) {
  // Single precision on purpose: the monitor stream then shows the values the real server sends
  // (cos 90 deg = -4.37114e-08).
  auto axis = [](int which, double deg) {
    const float pi = std::numbers::pi_v<float>;
    const float a = static_cast<float>(deg) * pi / 180.0f;
    const float c = std::cos(a);
    const float s = std::sin(a);
    std::array<std::array<float, 3>, 3> r{};
    if (which == 0) r = {{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
    if (which == 1) r = {{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
    if (which == 2) r = {{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
    return r;
  };
  auto multiply = [](const auto& a, const auto& b) {
    std::array<std::array<float, 3>, 3> r{};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        float sum = 0.0f;
        for (int k = 0; k < 3; ++k) sum += a[i][k] * b[k][j];
        r[i][j] = sum;
      }
    }
    return r;
  };
  const auto r = multiply(multiply(axis(0, x_deg), axis(1, y_deg)), axis(2, z_deg));
  Matrix4 m = protocol::kIdentity4;
  for (int col = 0; col < 3; ++col) {
    for (int row = 0; row < 3; ++row) m[static_cast<std::size_t>(col * 4 + row)] = r[row][col];
  }
  return m;
}

std::vector<SceneNode> static_scene_nodes(const FieldSettings& field) {
  std::vector<SceneNode> nodes;
  nodes.push_back(transform(translation(-10, 10, 10), {light({0.8, 0.8, 0.8, 1})}));
  nodes.push_back(transform(translation(10, -10, 10), {light({0, 0, 0, 1})}));
  const Matrix4 upright = rotation_xyz_deg(90, 180, 0);
  nodes.push_back(transform(upright, {static_mesh("models/naosoccerfield.obj", {2.5, 1, 2.5},
                                                  {"None_rcs-naofield.png"})}));
  std::vector<std::string> sky;
  for (int i = 1; i <= 6; ++i) sky.push_back("Material_skyrender_000" + std::to_string(i) + ".tif");
  nodes.push_back(transform(upright, {static_mesh("models/skybox.obj", {10, 10, 10}, sky)}));
  nodes.push_back(goal(field, false));
  nodes.push_back(goal(field, true));
  // Border walls 1 m thick, 0.333 * length and 0.75 * width beyond the lines (WORLD.md §3.2).
  const double margin_x = 0.333 * field.length_m;
  const double margin_y = 0.75 * field.width_m;
  const double wall_x = field.length_m / 2.0 + margin_x;
  const double wall_y = field.width_m / 2.0 + margin_y;
  nodes.push_back(wall(-wall_x, 0, {1, field.width_m + 2 * margin_y + 1, 1}));
  nodes.push_back(wall(wall_x, 0, {1, field.width_m + 2 * margin_y + 1, 1}));
  nodes.push_back(wall(0, wall_y, {field.length_m + 2 * margin_x + 1, 1, 1}));
  nodes.push_back(wall(0, -wall_y, {field.length_m + 2 * margin_x + 1, 1, 1}));
  const double fx = field.length_m / 2.0;
  const double fy = field.width_m / 2.0;
  for (const auto& [x, y] : {std::pair{-fx, fy}, {-fx, -fy}, {fx, fy}, {fx, -fy}}) {
    nodes.push_back(transform(translation(x, y, 0)));
  }
  constexpr int kFieldLines = 21;
  for (int i = 0; i < kFieldLines; ++i) nodes.push_back(transform(protocol::kIdentity4));
  return nodes;
}

SceneNode ball_node(const sim::BallState& ball, const FieldSettings& field) {
  const double r = field.ball_radius_m;
  return transform(body_matrix({ball.position_m, ball.rotation}),
                   {static_mesh("models/soccerball.obj", {r, r, r}, {"soccerball_rcs-soccerball.png"})});
}

SceneNode agent_node(const AgentScene& agent) {
  SceneNode root = transform(protocol::kIdentity4);
  const auto bodies = nao::bodies_of_type(agent.robot_type);
  if (agent.bodies.size() != bodies.size()) return root;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    SceneNode body = transform(body_matrix(agent.bodies[i]), {visual_node(bodies[i].visual, agent)});
    if (bodies[i].id == nao::BodyId::torso) {
      body.children.push_back(transform(protocol::kIdentity4, {visual_node(nao::kTorsoSelectionMarker, agent)}));
      body.children.back().children.back().visible = false;
      body.children.back().children.back().transparent = true;
    }
    root.children.push_back(std::move(body));
  }
  return root;
}

void move_ball_node(SceneNode& node, const sim::BallState& ball) {
  node.slt = body_matrix({ball.position_m, ball.rotation});
}

bool move_agent_node(SceneNode& node, const std::vector<sim::Transform>& bodies) {
  // agent_node writes one child per body, and none without a body.
  if (node.children.size() != bodies.size()) return false;
  for (std::size_t i = 0; i < bodies.size(); ++i) node.children[i].slt = body_matrix(bodies[i]);
  return true;
}

void DeltaEncoder::reset(std::span<const SceneNode> nodes) {
  sent_transforms_.clear();
  sent_visible_.clear();
  for (const auto& node : nodes) collect(node, sent_transforms_, sent_visible_);
  repeat_visibility_ = true;
}

void DeltaEncoder::delta(std::span<const SceneNode> nodes, std::vector<SceneNode>& out) {
  out.resize(nodes.size());
  std::size_t transform_index = 0;
  std::size_t mesh_index = 0;
  for (std::size_t i = 0; i < nodes.size(); ++i) delta_of(nodes[i], out[i], transform_index, mesh_index);
  repeat_visibility_ = false;
}

void DeltaEncoder::delta_of(const SceneNode& node, SceneNode& out, std::size_t& transform_index,
                            std::size_t& mesh_index) {
  // Only kind, slt and visible are ever set in a delta node.
  out.kind = node.kind;
  out.slt.reset();
  out.visible.reset();
  if (node.kind == SceneNodeKind::transform || node.kind == SceneNodeKind::light) {
    out.kind = SceneNodeKind::unchanged;
  }
  if (node.kind == SceneNodeKind::transform) {
    const Matrix4 now = node.slt.value_or(protocol::kIdentity4);
    if (transform_index >= sent_transforms_.size()) sent_transforms_.resize(transform_index + 1, now);
    if (moved(now, sent_transforms_[transform_index])) {
      out.slt = now;
      sent_transforms_[transform_index] = now;
    }
    ++transform_index;
  } else if (node.kind == SceneNodeKind::static_mesh || node.kind == SceneNodeKind::primitive_mesh) {
    const bool visible = node.visible.value_or(true);
    if (mesh_index >= sent_visible_.size()) sent_visible_.resize(mesh_index + 1, visible);
    if (repeat_visibility_ || sent_visible_[mesh_index] != visible) out.visible = visible;
    sent_visible_[mesh_index] = visible;
    ++mesh_index;
  }
  out.children.resize(node.children.size());
  for (std::size_t i = 0; i < node.children.size(); ++i) {
    delta_of(node.children[i], out.children[i], transform_index, mesh_index);
  }
}

}  // namespace gaitforge::server
