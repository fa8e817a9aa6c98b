// The monitor stream of port 3200 (PROTOCOL.md §8.2): game-state items and the scene graph, as
// full (RSG) and delta (RDS) frames.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gaitforge/error/expected.hpp"
#include "gaitforge/protocol/sexp.hpp"

namespace gaitforge::protocol {

// (name value) of the initial block: FieldLength ... PassModeDuration.
struct MonitorParameter {
  std::string name;
  double value = 0.0;
  friend bool operator==(const MonitorParameter&, const MonitorParameter&) = default;
};

// (foul <index> <type> <team> <unum>): type 0-7, team 1 left / 2 right.
struct Foul {
  int index = 0;
  int type = 0;
  int team = 0;
  int unum = 0;
  friend bool operator==(const Foul&, const Foul&) = default;
};

// The first expression of a monitor frame. The writer emits, in this order: parameters,
// play_modes (if non-empty), time, team_left, team_right, half, score_left, score_right,
// play_mode, fouls, pass_mode_score_wait_left/right, unknown — the order of the real server.
struct MonitorGameState {
  std::vector<MonitorParameter> parameters;  // full frames only
  std::vector<std::string> play_modes;       // full frames only; index = play_mode number
  std::optional<double> time_s;              // game time
  std::optional<std::string> team_left;
  std::optional<std::string> team_right;
  std::optional<int> half;
  std::optional<int> score_left;
  std::optional<int> score_right;
  std::optional<int> play_mode;              // index into play_modes (§6.4 table)
  std::vector<Foul> fouls;
  std::optional<double> pass_mode_score_wait_left_s;
  std::optional<double> pass_mode_score_wait_right_s;
  std::vector<std::string> unknown;          // raw text of items not recognised
  friend bool operator==(const MonitorGameState&, const MonitorGameState&) = default;
};

// Column-major 4x4 (SLT order): m[0..3] local x axis, m[4..7] y, m[8..11] z, m[12..14] origin.
using Matrix4 = std::array<double, 16>;
inline constexpr Matrix4 kIdentity4 = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
Matrix4 multiply(const Matrix4& a, const Matrix4& b);

enum class SceneNodeKind : std::uint8_t {
  transform,       // TRF
  light,           // Light
  static_mesh,     // StaticMesh (mesh file)
  primitive_mesh,  // SMN (StdUnitBox, StdUnitSphere, StdUnitCylinder, StdCapsule)
  unchanged,       // delta only: "(nd <children>)" or "(nd (SLT ...) <children>)" — a transform or
                   // a light; which one is known from the last full frame
};

using Rgba = std::array<double, 4>;

// One written node. A full frame fills what its kind writes; a delta node carries only what the
// delta format sends (slt when the transform changed, visible when it toggled).
struct SceneNode {
  SceneNodeKind kind = SceneNodeKind::transform;
  std::optional<Matrix4> slt;             // transform (full: required) / unchanged (delta: if moved)
  Rgba diffuse{}, ambient{}, specular{};  // light (full)
  std::optional<bool> visible;            // meshes; full frames write 1 when absent
  bool transparent = false;               // meshes (full)
  std::string load;                       // meshes (full): models/naobody0.obj, StdUnitBox, ...
  std::vector<std::string> load_params;   // e.g. "1" "1" of StdUnitCylinder, written verbatim
  std::array<double, 3> scale{1, 1, 1};   // sSc (full)
  std::vector<std::string> materials;     // static_mesh: resetMaterials (may be empty)
  std::string material;                   // primitive_mesh: sMat
  std::vector<SceneNode> children;
  friend bool operator==(const SceneNode&, const SceneNode&) = default;
};

enum class MonitorFrameKind : std::uint8_t { full, delta };  // RSG, RDS

struct MonitorFrame {
  MonitorGameState state;
  MonitorFrameKind kind = MonitorFrameKind::full;
  int version_major = 0;  // (RSG 0 1)
  int version_minor = 1;
  std::vector<SceneNode> nodes;  // children of the scene root
  friend bool operator==(const MonitorFrame&, const MonitorFrame&) = default;
};

struct MonitorOptions {
  NumberMode numbers = NumberMode::strict;
  SexpLimits limits;
};

// Parses a monitor frame: "(<state>)(RSG|RDS major minor)(<nodes>)". Unknown node attributes
// are ignored; unknown game-state items kept as text.
Expected<MonitorFrame> parse_monitor_frame(std::string_view frame, const MonitorOptions& options = {});
// The same into `out`, reusing its nodes, strings and vectors from an earlier frame (a monitor
// client parses every frame into one). After an error `out` holds no usable frame.
Status parse_monitor_frame(std::string_view frame, MonitorFrame& out, const MonitorOptions& options = {});

// Writers append the real server's bytes, numbers as a default C++ ostream prints them (§8.2).
void write_monitor_game_state(const MonitorGameState& state, std::string& out);  // "(...)"
// One node and its subtree, in the full or delta format of §8.2.
void write_scene_node(const SceneNode& node, MonitorFrameKind kind, std::string& out);
void write_monitor_frame(const MonitorFrame& frame, std::string& out);

// A monitor's copy of the scene: apply a full frame, then deltas; world transforms of every node.
class MonitorScene {
 public:
  // A written node in pre-order, with the transform accumulated from the root.
  struct FlatNode {
    SceneNodeKind kind;         // never `unchanged`: the kind of the last full frame
    std::uint32_t parent;       // kNoNode for top-level nodes
    std::uint32_t top_level;    // index of the top-level ancestor (itself if top-level)
    std::uint32_t depth;        // 0 = top-level
    std::uint32_t subtree_end;  // one past the last node of this node's subtree
    std::uint32_t child_count;
    Matrix4 local = kIdentity4; // SLT for transforms, identity otherwise
    Matrix4 world = kIdentity4;
    bool visible = true;
    std::string load;           // meshes
    std::vector<std::string> materials;  // static_mesh: resetMaterials; primitive: {sMat}
  };

  // A full frame replaces the scene; a delta must have exactly the tree shape of the last full
  // frame (matched by position, as RoboViz does) or it is rejected with the scene unchanged. The
  // game state items of either kind update state(). Error offsets are node indices in pre-order.
  Status apply(const MonitorFrame& frame);

  bool has_scene() const { return !nodes_.empty(); }
  const std::vector<FlatNode>& nodes() const { return nodes_; }
  // Game state accumulated over all frames: an item keeps its last value sent, except fouls and
  // the pass-mode waits, which are those of the last frame (the waits stop when they are over).
  const MonitorGameState& state() const { return state_; }

 private:
  std::vector<FlatNode> nodes_;
  MonitorGameState state_;
};

// --- RoboViz's rules (§8.3) ---

enum class FieldSide { left, right };

struct SceneAgent {
  int unum = 0;
  FieldSide side = FieldSide::left;
  std::uint32_t root = kNoNode;  // its top-level node
};

// Every agent that has done init: a mesh whose materials hold matNum<unum> and matLeft/matRight;
// the agent is that mesh's top-level subtree. In top-level order.
std::vector<SceneAgent> find_agents(const MonitorScene& scene);
std::optional<SceneAgent> find_agent(const MonitorScene& scene, FieldSide side, int unum);

// The first mesh whose load name ends in "soccerball.obj"; its world translation is the ball
// centre.
std::optional<std::uint32_t> find_ball(const MonitorScene& scene);

// A mesh of a robot. body_world is the pose of the body it belongs to (the agent root's child
// containing the mesh: x right, y forward, z up as the physics body); mesh_world adds the model's
// own fix-up rotation. Translations agree.
struct RobotMesh {
  std::string body;  // naobody, naohead, rupperarm, rlowerarm, rthigh, rshank, rfoot, l...
  std::string load;  // as loaded, e.g. models/rshank0.obj
  std::uint32_t node = kNoNode;
  Matrix4 body_world = kIdentity4;
  Matrix4 mesh_world = kIdentity4;
};

// Every mesh file in the agent's subtree (primitive SMN markers excluded), in scene order.
std::vector<RobotMesh> robot_meshes(const MonitorScene& scene, const SceneAgent& agent);

// "models/rshank0.obj" -> "rshank", "models/naobody1G.obj" -> "naobody": directory, ".obj", the
// goalie "G" and the robot-type digit removed.
std::string body_name_from_mesh(std::string_view load);

inline std::array<double, 3> translation(const Matrix4& m) { return {m[12], m[13], m[14]}; }

}  // namespace gaitforge::protocol
