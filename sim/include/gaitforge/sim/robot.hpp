// Robots in a world: adding, removing, placing, and the hinge effector commands
// (NAO_MODEL.md §4, PROTOCOL.md §5.3, §5.5).
#pragma once

#include <compare>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "gaitforge/nao/joints.hpp"
#include "gaitforge/sim/world.hpp"

namespace gaitforge::sim {

// A robot's handle: a slot number that stays valid until remove_robot. Slots of removed robots
// are reused by later add_robot calls (lowest free slot first).
struct RobotId {
  int slot = -1;
  auto operator<=>(const RobotId&) const = default;
};

// Where a robot is put: torso centre (global frame, m) and the torso's rotation about global z.
// yaw_deg = 0 is the build orientation: the robot's forward (its body +y) along global +y.
// Beam's global yaw is rot - 90 deg for the left team (PROTOCOL.md §5.5).
struct Placement {
  Eigen::Vector3d torso_position_m{0.0, -1.0, 1.5};  // the spawn pose after `scene`
  double yaw_deg = 0.0;
};

// Builds a robot of `robot_type` (0-4) in the zero pose at `where` (default: the spawn pose
// (0, -1, 1.5), identity orientation), in its own collision sub-space (no self-collision). Draws its
// vision calibration offset from the world's seeded generator. Returns nullopt for an invalid type
// or when kMaxRobots robots exist, or for a non-finite placement.
std::optional<RobotId> add_robot(World& world, int robot_type, const Placement& where = {});

// Destroys the robot's bodies, joints and colliders. Unknown ids are ignored.
void remove_robot(World& world, RobotId robot);

bool has_robot(const World& world, RobotId robot);
// The existing robots in ascending slot order.
std::vector<RobotId> robots(const World& world);
// The robot's type (0-4). Precondition for this and every function below: has_robot(world, robot).
int robot_type(const World& world, RobotId robot);

// Moves the robot as beam, the init line-up and the trainer's agent move do: the torso centre to
// `where.torso_position_m` with a pure rotation of `where.yaw_deg` about z (any tilt is dropped);
// every other body keeps its pose relative to the torso (joint angles kept); all linear and
// angular velocities become zero. Acts at once. As on the real server the bodies are not woken:
// a robot that had fallen asleep stays where it is put (even in the air) until a non-zero joint
// command or a contact wakes it. A non-finite position or yaw changes nothing and returns false.
bool place_robot(World& world, RobotId robot, const Placement& where);

// The beam effector's placement: place_robot, but taking the accelerometer's sample of the next
// step first, as the real server's beam effector runs after the accelerometer in the pre-physics
// update. So the next step's ACC still shows the velocity change before the beam, and the step
// after it compares with the velocity before the beam. (Init, the trainer and the referee move a
// robot before the sample: place_robot, move_robot.)
bool beam_robot(World& world, RobotId robot, const Placement& where);

// Moves the robot as the referee's repositioning and the trainer's agent pos do: every body is
// translated by one vector that takes the torso centre to `torso_position_m`; every body keeps its
// rotation (tilt and heading) bit for bit, so the joint angles stay; all linear and angular
// velocities become zero. Acts at once. Like place_robot it does not wake sleeping bodies. A
// non-finite position changes nothing and returns false.
bool move_robot(World& world, RobotId robot, const Eigen::Vector3d& torso_position_m);

// The hinge effector (PROTOCOL.md §5.3): `velocity_rad_s` is the joint motor's target velocity.
// - clamped to +-nao::max_speed_rad_s(joint, type), written as SimSpark writes it, so +inf gives
//   +max and NaN gives -max;
// - if the joint is frozen (set_joint_frozen) the value is replaced by 0;
// - written to the motor only while the joint angle lies strictly between its stops (spark 0.3.2);
//   otherwise the previous motor velocity stays;
// - a value != 0 (as sent, before the rules above) wakes the joint's child body;
// - persists until the next call. Acts at once; the last call before step() counts.
// A joint the robot's type lacks (the toes below type 4) is ignored.
void set_joint_velocity(World& world, RobotId robot, nao::JointId joint, double velocity_rad_s);

// The referee's freeze flag (WORLD.md §5.10): while set, set_joint_velocity writes 0. Setting or
// clearing the flag does not touch the motor by itself.
void set_joint_frozen(World& world, RobotId robot, nao::JointId joint, bool frozen);
bool joint_frozen(const World& world, RobotId robot, nao::JointId joint);

// The velocity the joint's motor currently drives towards (rad/s).
double motor_velocity_rad_s(const World& world, RobotId robot, nao::JointId joint);

}  // namespace gaitforge::sim
