// The inside of a World: ODE handles and per-robot bookkeeping. Private to sim/src.
#pragma once

#include <array>
#include <deque>
#include <memory>
#include <random>
#include <vector>

#include <ode/ode.h>

#include "gaitforge/nao/bodies.hpp"
#include "gaitforge/sim/ground_truth.hpp"
#include "gaitforge/sim/sensors.hpp"
#include "gaitforge/sim/world.hpp"

namespace gaitforge::sim {

// A contact handler's surface parameters (WORLD.md §2); a mode that is off ignores its value.
struct Surface {
  bool bounce = false;
  float bounce_value = 0;
  float bounce_min_velocity = 0;
  bool soft_erp = false;
  float erp = 0;
  bool soft_cfm = false;
  float cfm = 0;
  bool slip = false;
  float slip_value = 0;
};

enum class GeomKind { ground, wall, ball, robot_part };

// What a geom is; stored as the geom's user data.
struct GeomTag {
  GeomKind kind;
  const Surface* surface;
  int robot_slot = -1;  // robot parts
  int part = -1;        // index into Robot::parts
  int frp = -1;         // FrpSensor index for feet and toes
};

struct Part {
  nao::BodyId id;
  dBodyID body = nullptr;
  dGeomID geom = nullptr;  // null for the mass-only spheres
  Eigen::Vector3d half_extents_m = Eigen::Vector3d::Zero();  // boxes: for the self-collision test
  std::unique_ptr<GeomTag> tag;
};

struct Hinge {
  dJointID joint = nullptr;  // null: the type has no such joint
  int child_part = -1;
  bool frozen = false;
  float max_speed_rad_s = 0;
  float low_stop_rad = 0;   // as stored by the hinge (float degrees converted to float radians)
  float high_stop_rad = 0;
};

struct Robot {
  int type = 0;
  dSpaceID space = nullptr;
  std::vector<Part> parts;  // nao::bodies_of_type(type) order; parts[0] is the torso
  std::array<Hinge, nao::kJointCount> hinges{};
  Eigen::Vector3d calibration_m = Eigen::Vector3d::Zero();
  // Accelerometer: the torso velocity of the previous sample and the latest reading.
  Eigen::Vector3d last_torso_velocity_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d acc_m_s2 = Eigen::Vector3d::Zero();
  // The next step takes no sample: a new robot's sensor joins after its first step's pre-physics
  // update, and beam_robot has already taken that step's sample.
  bool acc_sample_taken = true;
  std::array<ForceResistance, kFrpSensorCount> frp{};
  std::array<int, kFrpSensorCount> frp_part{-1, -1, -1, -1};  // index into parts, -1: absent
};

// One foot/toe contact joint whose force ODE reports back after the step.
struct FrpContact {
  int robot_slot;
  int frp;
  Eigen::Vector3d position_m;
  dJointFeedback feedback;
};

struct World::State {
  WorldConfig config;
  std::mt19937_64 rng;
  dWorldID world = nullptr;
  dThreadingImplementationID threading = nullptr;  // this world's own, see World::World
  dSpaceID space = nullptr;
  dJointGroupID contacts = nullptr;
  std::vector<dGeomID> static_geoms;  // ground, walls, goal boxes
  std::vector<dSpaceID> goal_spaces;
  std::vector<std::unique_ptr<GeomTag>> static_tags;
  dBodyID ball_body = nullptr;
  dGeomID ball_geom = nullptr;
  std::unique_ptr<GeomTag> ball_tag;
  std::array<std::unique_ptr<Robot>, kMaxRobots> robots{};
  std::int64_t cycles = 0;
  // Filled during one step's collision pass; deque keeps feedback addresses stable for ODE.
  std::deque<FrpContact> frp_contacts;
  std::vector<ContactRecord> contact_records;

  State() = default;
  State(const State&) = delete;
  State& operator=(const State&) = delete;
  ~State();
};

// Surface parameters of the scene's contact handlers (WORLD.md §2).
inline constexpr Surface kGroundSurface{false, 0, 0, true, 0.2f, false, 0.01f, true, 0.005f};
inline constexpr Surface kRobotSurface{false, 0.001f, 10, true, 0.6f, true, 1e-4f, true, 5e-3f};
inline constexpr Surface kBallSurface{true, 0.8f, 0.8f, true, 0.5f, true, 0.05f, true, 0.6f};
inline constexpr Surface kDefaultSurface{true, 0.8f, 2.0f, false, 0, false, 0, false, 0.005f};

// Robot bodies: F = -0.01 v, tau = -0.01 w. Ball: 0.01 and 0.00005 (WORLD.md §1).
inline constexpr double kRobotLinearDrag = 0.01;
inline constexpr double kRobotAngularDrag = 0.01;
inline constexpr double kBallLinearDrag = 0.01;
inline constexpr double kBallAngularDrag = 0.00005;

Robot& robot_ref(World::State& s, RobotId id);
const Robot& robot_ref(const World::State& s, RobotId id);

// ODE <-> Eigen.
Eigen::Vector3d to_eigen(const dReal* v);
Eigen::Matrix3d rotation_of(dBodyID body);
void set_rotation(dBodyID body, const Eigen::Matrix3d& r);

// Collision detection of one step: fills the contact joint group, s.frp_contacts and
// s.contact_records.
void collide(World::State& s);

// The one place the solver is chosen (WORLD.md §1: SimSpark's exact dWorldStep).
void advance_solver(World::State& s);

// The accelerometer's sample of one step (Accelerometer::PrePhysicsUpdate).
void sample_accelerometer(Robot& r);

// Destroys the robot's ODE objects (the slot is emptied by the caller).
void destroy_robot(Robot& robot);

}  // namespace gaitforge::sim
