// A gait family (configs/families/*.toml, ARCHITECTURE.md "Params file"): a template motion
// whose values are numbers or gene names, loaded once into an immutable value. A periodic family
// ([motion], mirror rules, feedback) decodes into a gait (decode()); a keyframe family
// ([[keyframe]] tables) into a finite motion (decode_keyframes()). The genes' bounds and coupled constraints in the same file
// are the optimiser's (ga/), the agent reads only the gene names and the motion.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gaitforge/agent/fourier_gait.hpp"
#include "gaitforge/agent/gyro_feedback.hpp"
#include "gaitforge/agent/keyframe_motion.hpp"
#include "gaitforge/agent/heading_control.hpp"
#include "gaitforge/agent/phase_reset.hpp"
#include "gaitforge/error/expected.hpp"
#include "gaitforge/nao/joints.hpp"

namespace gaitforge::agent {

// A template value: a constant, or the value of the family's gene `gene` (its negative when
// `negated`: written "-name", for the mirrored roll and yaw joints of a symmetric motion).
struct FamilyValue {
  static constexpr std::size_t kConstant = static_cast<std::size_t>(-1);
  double constant = 0.0;
  std::size_t gene = kConstant;
  bool negated = false;
};

struct FamilyHarmonic {
  FamilyValue amplitude_deg;
  FamilyValue phase_rad;
};

struct FamilyJoint {
  nao::JointId joint{};
  FamilyValue offset_deg;
  std::vector<FamilyHarmonic> harmonics;  // harmonics[n-1] oscillates at n / T
};

// `joint` follows `from` (a joint of the template): f(t) = ±C ± sum A_n sin(n w (t + shift T) + phi_n).
// The paper's right pitch joints are {shift 0.5}, its right roll joints a plain copy.
struct MirrorRule {
  nao::JointId joint{};
  nao::JointId from{};
  double shift_periods = 0.0;
  bool negate_offset = false;
  bool negate_amplitude = false;
};

// [[gyro_feedback]]: every joint of `joints` gets gain * the gyro's `axis` rate added to its target.
struct FamilyGyroFeedback {
  std::vector<nao::JointId> joints;
  GyroAxis axis = GyroAxis::pitch;
  FamilyValue gain_deg_per_deg_s;
};

// [phase_reset]: the values of PhaseReset, each a number or a gene.
struct FamilyPhaseReset {
  FamilyValue gain;
  FamilyValue left_touchdown_periods;
  FamilyValue right_shift_periods{0.5, FamilyValue::kConstant};
};

// One [[keyframe]] of a keyframe family: its duration and joint targets, numbers or genes.
struct FamilyKeyframe {
  FamilyValue duration_s;
  std::vector<std::pair<nao::JointId, FamilyValue>> targets_deg;
};

enum class FamilyKind { periodic, keyframes };

// [heading_control]: the error limit and the [[heading_control.steer]] terms, each over `joints`.
struct FamilyHeadingSteer {
  std::vector<nao::JointId> joints;
  FamilyValue gain_deg_per_deg;
  FamilyValue rate_gain_deg_per_deg_s;
  FamilyValue feedforward_deg_per_deg_s;
};

struct FamilyHeadingControl {
  FamilyValue error_limit_deg{30.0, FamilyValue::kConstant};
  FamilyValue average_periods{0.0, FamilyValue::kConstant};  // the estimate's averaging window, in gait periods
  std::vector<FamilyHeadingSteer> steer;
};

struct GaitFamily {
  std::string name;
  FamilyKind kind = FamilyKind::periodic;
  std::vector<std::string> genes;  // in the family file's order: the genome's order
  FamilyValue period_s;
  std::vector<FamilyJoint> joints;
  std::vector<MirrorRule> mirrors;
  std::vector<FamilyGyroFeedback> gyro_feedback;  // none: an open-loop gait
  std::optional<FamilyPhaseReset> phase_reset;    // none: the gait's clock runs on its own
  std::vector<FamilyKeyframe> keyframes;          // kind keyframes: the motion, in order
  std::optional<FamilyHeadingControl> heading_control;  // none: no steering
};

// The paper's 19-gene symmetric walk (A1..A6, phi1..phi6, C1..C6, T): the family of a params
// file without `family = "path"`.
const GaitFamily& paper_family();

// `source_name` names the text in error messages (normally its path).
Expected<GaitFamily> parse_gait_family(std::string_view text, std::string_view source_name);
Expected<GaitFamily> load_gait_family(const std::filesystem::path& path);

// The gait of `genes` (one value per family gene, in order). Errors: a count that does not match,
// a period that is not > 0.
Expected<FourierGait> decode(const GaitFamily& family, std::span<const double> genes);

// The finite motion of `genes` (kind keyframes). Errors: a count that does not match, a
// duration that is not > 0.
Expected<KeyframeMotion> decode_keyframes(const GaitFamily& family, std::span<const double> genes);

// The closed-loop terms of `genes` (as many as the family's genes); a gain of 0 gives no term,
// so all gains 0 is the open-loop gait exactly.
std::vector<GyroFeedback> decode_feedback(const GaitFamily& family, std::span<const double> genes);

// The phase resetting of `genes`; none without [phase_reset] or with a gain of 0 (the gait's
// clock then runs exactly as without it).
std::optional<PhaseReset> decode_phase_reset(const GaitFamily& family, std::span<const double> genes);

// The heading control of `genes`: a term per joint of each steer whose gains are not both 0, so
// all gains 0 is no term (the open-loop gait exactly).
HeadingControlSettings decode_heading_control(const GaitFamily& family, std::span<const double> genes);

std::size_t gene_index(const GaitFamily& family, std::string_view name);  // genes.size() if absent

}  // namespace gaitforge::agent
