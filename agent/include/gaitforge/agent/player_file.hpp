// The player file (configs/player/*.toml, TOML): the gaits the player behaviour walks and turns
// with, the motions it gets up with, and the thresholds of its approach to the ball, of its head's search
// and of leaving the ball to a teammate. Paths in it are
// relative to the file. agent/README.md lists the keys.
#pragma once

#include <array>
#include <filesystem>
#include <optional>

#include "gaitforge/agent/gait_file.hpp"
#include "gaitforge/agent/teammate_sight.hpp"
#include "gaitforge/error/expected.hpp"
#include "gaitforge/nao/joints.hpp"

namespace gaitforge::agent {

struct ApproachSettings {
  double stop_distance_m = 0.4;     // stand once the ball is this close
  double restart_distance_m = 0.8;  // standing at the ball: go again once it is this far
  double walk_within_deg = 20.0;    // turning: walk once the ball's bearing is this small
  double turn_beyond_deg = 45.0;    // walking: turn once the ball's bearing is this large
  double lost_after_s = 1.5;        // no sight of the ball this long: stand and search
  double switch_ramp_s = 1.0;       // ramp from the measured pose into standing (gaits: their own ramp_s); a turn's fade
  double walk_fade_s = 2.0;         // the walk's fade when it stops (a shorter one falls forward)
};

struct HeadSettings {
  double scan_pitch_deg = -25.0;      // head pitch while searching (negative looks down)
  double scan_speed_deg_s = 120.0;    // neck yaw sweep over its range while searching
  double track_speed_deg_s = 240.0;   // how fast the head's targets follow the ball
  double search_turn_after_s = 3.0;   // searching this long without the ball: turn the body too
};

// When a fallen player starts its get-up: once it lies still (the gyro below still_below_deg_s for
// still_for_s), but no sooner than lie_at_least_s after the fall, and at the latest lie_at_most_s
// after it (a robot pushed about in a crowd may never lie still). With alternate_after_failure,
// every second try after a failed one plays the other side's motion.
struct GetupTiming {
  double still_below_deg_s = 10.0;
  double still_for_s = 0.1;
  double lie_at_least_s = 0.2;
  double lie_at_most_s = 1.5;
  bool alternate_after_failure = false;
};

// Keyframe motions (configs/motions/*.toml) that get up from lying on the front and on the back;
// without one the fallen player lies still until it is upright again.
struct GetupMotions {
  std::optional<KeyframeMotion> front;
  std::optional<KeyframeMotion> back;
};

struct PlayerFile {
  GaitFile walk;
  GaitFile turn_left;
  GaitFile turn_right;
  // Per robot type: [motions] getup_front/getup_back, or [motions.typeN]'s for type N (another
  // type's limbs or toes need another motion); a side [motions.typeN] leaves out is [motions]'.
  std::array<GetupMotions, nao::kRobotTypeCount> getup;
  GetupTiming getup_timing;
  ApproachSettings approach;
  HeadSettings head;
  TeammateSettings teammates;

  const GetupMotions& getup_of_type(int robot_type) const { return getup.at(static_cast<std::size_t>(robot_type)); }
};

Expected<PlayerFile> load_player_file(const std::filesystem::path& path);

}  // namespace gaitforge::agent
