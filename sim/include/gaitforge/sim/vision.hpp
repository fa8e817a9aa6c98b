// The RestrictedVisionPerceptor of the NAO's head (PROTOCOL.md §6.9, NAO_MODEL.md §5): polar
// coordinates of flags, goal posts, the ball, other robots' visible parts and clipped field lines,
// seen from the head body centre in the head frame, inside the +-60 deg x +-60 deg view pyramid,
// with the robot's calibration offset and Gaussian noise. The server calls see() on its vision
// cycles (every third cycle).
#pragma once

#include <array>
#include <optional>
#include <random>
#include <span>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "gaitforge/sim/robot.hpp"

namespace gaitforge::sim {

// (pol d theta phi): d in metres; theta horizontal, 0 = head forward (+y), positive to the left;
// phi vertical, positive up.
struct Polar {
  double distance_m = 0;
  double theta_deg = 0;
  double phi_deg = 0;
};

// Vision landmarks (WORLD.md §3.3-§3.4). Names are absolute: "L" is the global -x half.
enum class Landmark { F1L, F2L, F1R, F2R, G1L, G2L, G1R, G2R };
inline constexpr int kLandmarkCount = 8;
struct LandmarkSpec {
  Landmark id;
  std::string_view name;  // "F1L", ...
};
inline constexpr std::array<LandmarkSpec, kLandmarkCount> kLandmarks{{
    {Landmark::F1L, "F1L"}, {Landmark::F2L, "F2L"}, {Landmark::F1R, "F1R"}, {Landmark::F2R, "F2R"},
    {Landmark::G1L, "G1L"}, {Landmark::G2L, "G2L"}, {Landmark::G1R, "G1R"}, {Landmark::G2R, "G2R"},
}};
// The landmark's position in the global frame for this world's field and goal size.
Eigen::Vector3d landmark_position_m(const World& world, Landmark landmark);

// The 21 field line segments (WORLD.md §3.5) at z = 0, in the order of that table.
inline constexpr int kFieldLineCount = 21;
struct FieldLine {
  Eigen::Vector3d from_m;
  Eigen::Vector3d to_m;
};
std::array<FieldLine, kFieldLineCount> field_lines(const World& world);

// A robot's visible points (ObjectState IDs), in the order the real server lists them.
enum class PlayerPart { head, r_lower_arm, l_lower_arm, r_foot, l_foot };
inline constexpr int kPlayerPartCount = 5;
inline constexpr std::array<std::string_view, kPlayerPartCount> kPlayerPartNames{
    "head", "rlowerarm", "llowerarm", "rfoot", "lfoot"};

struct LandmarkSeen {
  Landmark landmark;
  Polar polar;
};
struct PlayerSeen {
  RobotId robot;  // the server maps it to (team, unum); may be the observer itself (own limbs)
  std::array<std::optional<Polar>, kPlayerPartCount> parts;  // indexed by PlayerPart; >= 1 set
};
struct LineSeen {
  int line;  // index into field_lines()
  Polar from;
  Polar to;
};

struct VisionRequest {
  // The robots that may be listed as players, in the order to list them: the server passes the
  // robots whose init has taken effect (the observer itself included, so its own arms and feet
  // appear when in view, as on the real server; its own head never does, being < 0.1 m away).
  std::span<const RobotId> players;
  // The observer plays on the right: the true values below are given in its team frame
  // (x and y negated).
  bool right_team = false;
  // The upstream NAO adds noise (the calibration offset and the Gaussian noise); false gives the
  // exact angles, as the perceptor's addNoise false does.
  bool add_noise = true;
};

struct VisionFrame {
  std::vector<LandmarkSeen> landmarks;  // in kLandmarks order, visible ones only
  std::optional<Polar> ball;
  std::vector<PlayerSeen> players;  // in request order, robots with no visible part omitted
  std::vector<LineSeen> lines;      // in field_lines() order, visible (clipped) ones only
  // Exact values for the optional senses mypos / myorien / ballpos (off upstream), team frame:
  Eigen::Vector3d my_position_m = Eigen::Vector3d::Zero();    // camera (head centre)
  double my_orientation_deg = 0;  // heading of the head's forward axis about z, 0 = team +x
  Eigen::Vector3d ball_position_m = Eigen::Vector3d::Zero();  // ball centre
};

// One vision percept of `observer`. Noise (when requested) is drawn from `noise`, in a fixed order
// (landmarks, ball, players' parts, line end points; d, theta, phi per point).
VisionFrame see(const World& world, RobotId observer, const VisionRequest& request,
                std::mt19937_64& noise);

// The robot's fixed calibration offset (head frame, m), drawn once at add_robot from U(+-0.005).
Eigen::Vector3d vision_calibration_offset_m(const World& world, RobotId robot);

}  // namespace gaitforge::sim
