// The simulated NAO's rigid bodies as rcssserver3d 0.7.3 builds them (NAO_MODEL.md §2-§7): shape,
// size, mass and zero-pose position of every body, the hinge that joins it to its parent, and
// what the monitor stream shows for it. The one table of these facts; sim builds the physics
// from it and the server builds the monitor scene from it.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string_view>

#include "gaitforge/nao/joints.hpp"

namespace gaitforge::nao {

// Every body a robot can have. The toes exist on robot type 4 only.
enum class BodyId {
  torso, neck, head,
  r_shoulder, r_upper_arm, r_elbow, r_lower_arm,
  l_shoulder, l_upper_arm, l_elbow, l_lower_arm,
  r_hip1, r_hip2, r_thigh, r_shank, r_ankle, r_foot, r_toe,
  l_hip1, l_hip2, l_thigh, l_shank, l_ankle, l_foot, l_toe,
};
inline constexpr int kBodyCount = 25;
inline constexpr int kBodyCountWithoutToes = 23;
inline constexpr int body_index(BodyId id) { return static_cast<int>(id); }

enum class Shape { box, sphere, capsule };

// A point or direction in the robot body frame (x right, y forward, z up), metres where a length.
struct Vec3 {
  double x = 0, y = 0, z = 0;
};

// How the monitor stream draws a body (PROTOCOL.md §8, as recorded in
// fixtures/rcssserver3d-0.7.3/monitor.txt). Each body is one `(nd TRF (SLT <body world
// transform>) ...)` child of the robot's top node, in the order of bodies_of_type(). Inside it:
// - Kind::static_mesh: `(nd StaticMesh (setVisible 1) (load <model>) (sSc <scale>)
//   (resetMaterials <materials>))`; when `mesh_rotated`, wrapped in one more
//   `(nd TRF (SLT <rotation (-90, 0, 180) deg>) ...)` (the torso and the head).
// - Kind::primitive: `(nd SMN (setVisible 1) (load <model> [<model_args>]) (sSc <scale>)
//   (sMat <materials>))` with a single material.
// The torso additionally has, after its mesh node, a hidden selection marker:
// `(nd TRF (SLT identity) (nd SMN (setVisible 0) (setTransparent) (load StdUnitCylinder 1 1)
//   (sSc 0.2 0.2 0.02) (sMat matSelect)))` — kTorsoSelectionMarker below.
// Material placeholders: "matNum" becomes "matNum<unum>" and "matTeam" becomes "matLeft" or
// "matRight" once the robot's init has taken effect (before init they are sent as written).
struct Visual {
  enum class Kind { static_mesh, primitive };
  Kind kind = Kind::primitive;
  std::string_view model;       // "models/naobody0.obj", "StdUnitSphere", "StdCapsule"
  std::string_view model_args;  // extra load arguments ("0.015 0.08" for the neck capsule), or ""
  Vec3 scale{1, 1, 1};
  bool mesh_rotated = false;
  std::array<std::string_view, 4> materials{};  // in order; unused slots are empty
};

// The hinge joining a body (ODE body1, the child) to its parent (body2). NAO_MODEL.md §4.2.
struct HingeSpec {
  JointId joint;
  BodyId parent;
  Vec3 anchor_m;  // in the torso frame, zero pose
  Vec3 axis;      // unit vector in the torso frame, this body's side already applied
};

struct BodySpec {
  BodyId id;
  std::string_view name;  // scene-graph name: "torso" (the rsg calls it "body"), "rupperarm", ...
  Side side;
  Shape shape;
  // box: full edge lengths x, y, z; sphere: radius in x; capsule: radius in x, length in y (axis z)
  Vec3 size_m;
  double mass_kg;
  Vec3 position_m;  // body centre relative to the torso centre, zero pose, torso frame
  bool collider;    // touches the world (contacts); false for the mass-only spheres
  std::optional<HingeSpec> hinge;  // none for the torso
  std::string_view frp_name;       // "rf", "lf", "rf1", "lf1" on feet and toes, else ""
  std::string_view vision_part;    // "head", "rlowerarm", ... when other robots see it, else ""
  Visual visual;
};

// The bodies of a robot of `robot_type` (0-4) in scene-graph order, which is also the order of
// the monitor stream's body nodes: torso, neck, head, right arm (shoulder, upper arm, elbow,
// lower arm), left arm, right leg (hip1, hip2, thigh, shank, ankle, foot[, toe]), left leg.
// 23 bodies, 25 on type 4. An invalid type yields an empty span.
std::span<const BodySpec> bodies_of_type(int robot_type);

// The body `id` of `robot_type`, or nullptr if that type has no such body (toes below type 4).
const BodySpec* body_of_type(int robot_type, BodyId id);

// The body a joint moves (its child body).
BodyId child_body(JointId joint);

// Total mass of a robot (4.6071 kg for every type).
double total_mass_kg(int robot_type);

// The torso's hidden selection marker of the monitor scene (see Visual above).
inline constexpr Visual kTorsoSelectionMarker{Visual::Kind::primitive, "StdUnitCylinder", "1 1",
                                              {0.2, 0.2, 0.02}, false, {"matSelect"}};

// --- Self-collision rule of 0.7.3 (NAO_MODEL.md §4.5, WORLD.md §5.10) ---

// True for the box colliders the referee's self-collision test looks at: torso, upper and
// lower arms, thighs, shanks, feet, toes. (Neck and head are not tested.)
bool is_self_collision_box(BodyId id);

// True if the referee tests the pair (both boxes, not the same body, and not one of the excluded
// pairs torso-thigh, thigh-shank, shank-foot, foot-toe of the same leg).
bool self_collision_pair_tested(BodyId a, BodyId b);

// The joints frozen when box `id` of a `robot_type` robot is in a self-collision: the 4 joints of
// its arm, the 6 (type 4: 7) joints of its leg, none for the torso or a non-box body.
std::span<const JointId> joints_frozen_by(BodyId id, int robot_type);

inline constexpr double kSelfCollisionToleranceM = 0.04;

}  // namespace gaitforge::nao
