// Gait and params files (TOML): [genes] of a gait family (`family = "path"`, absent = the paper's
// 19-gene walk), a general [gait] or general [[keyframe]] tables, plus [trial], [control] and
// [fitness]. One format for configs/gaits/*.toml, configs/motions/*.toml and the GA's params
// files. The genes of a keyframe family, or [[keyframe]] tables, make a finite motion (`motion`).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>
#include <string_view>

#include "gaitforge/agent/fitness.hpp"
#include "gaitforge/agent/fourier_gait.hpp"
#include "gaitforge/agent/gyro_feedback.hpp"
#include "gaitforge/agent/keyframe_motion.hpp"
#include "gaitforge/agent/heading_control.hpp"
#include "gaitforge/agent/phase_reset.hpp"
#include "gaitforge/error/expected.hpp"

namespace gaitforge::agent {

// Where the robot starts, where the ball lies, how long the trial runs (ARCHITECTURE.md).
struct TrialSettings {
  double length_s = 10.0;  // simulated seconds of gait after the ramp
  double ramp_s = 1.0;     // start pose -> gait pose at t = 0
  // Seconds the placed robot stands before the ramp: it lands and comes to rest first, so the
  // ramp starts from the same still stand on every server, whenever its monitor shows the move.
  double settle_s = 0.0;
  double start_x_m = -13.0;
  double start_y_m = 0.0;
  double start_yaw_deg = 0.0;  // 0 faces global +x, counter-clockwise seen from above
  double ball_x_m = 2.0;
  double ball_y_m = 0.0;
  // The yaw rate the trial commands from the gait's start (heading_control.hpp; a curve), deg/s,
  // counter-clockwise positive; 0: straight on. Steers only a gait with heading control.
  double commanded_yaw_rate_deg_s = 0.0;
  double fall_penalty = 15.0;  // added on a fall: the whole start distance, so a fall never beats standing
  std::uint64_t seed = 0;
};

// The joint controller's settings (see agent/README.md for the law).
struct ControlSettings {
  double gain_per_cycle = 0.5;    // share of the predicted error removed per cycle, (0, 1]
  double limit_margin_deg = 1.0;  // targets stay this far inside each joint's stops
};

struct GaitFile {
  FourierGait gait;  // empty (no joints) in a file that holds a finite motion
  std::optional<KeyframeMotion> motion;  // a keyframe family's genes or [[keyframe]] tables
  std::vector<GyroFeedback> feedback;  // the family's closed-loop terms; none: open loop
  std::optional<PhaseReset> phase_reset;  // none: the gait's clock runs on its own
  HeadingControlSettings heading;         // no terms: no steering
  TrialSettings trial;
  ControlSettings control;
  FitnessSettings fitness;
};

// `source_name` names the text in error messages (normally its path); a relative `family` path
// is read from `base_dir`.
Expected<GaitFile> parse_gait_file(std::string_view text, std::string_view source_name,
                                 const std::filesystem::path& base_dir = ".");
Expected<GaitFile> load_gait_file(const std::filesystem::path& path);

}  // namespace gaitforge::agent
