#include "gaitforge/agent/gait_family.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "gaitforge/nao/paper_walk.hpp"
#include "keyframe_template.hpp"
#include "motion_template.hpp"
#include "toml_reader.hpp"

namespace gaitforge::agent {
namespace {

std::vector<std::string> read_gene_names(const Reader& reader, const toml::table& genes) {
  // toml++ keeps keys sorted; the genome follows the order of the file.
  std::vector<std::pair<toml::source_position, std::string>> entries;
  for (const auto& [key, node] : genes) {
    if (!node.is_array()) reader.fail(&node, fmt::format("genes.{}", key.str()), "expected [low, high]");
    entries.emplace_back(key.source().begin, std::string(key.str()));
  }
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
    return a.first.line != b.first.line ? a.first.line < b.first.line : a.first.column < b.first.column;
  });
  std::vector<std::string> names;
  for (auto& entry : entries) names.push_back(std::move(entry.second));
  if (names.empty()) reader.fail(&genes, "genes", "the family has no gene");
  return names;
}

std::vector<MirrorRule> read_mirrors(const Reader& reader, const toml::node& node, const std::vector<FamilyJoint>& joints) {
  const toml::array* rules = node.as_array();
  if (rules == nullptr) reader.fail(&node, "mirror", "expected [[mirror]] tables");
  std::vector<MirrorRule> out;
  for (const toml::node& item : *rules) {
    const toml::table& rule = reader.table_of(item, "mirror");
    reader.only_keys(rule, "mirror", {"joint", "from", "shift_periods", "negate_offset", "negate_amplitude"});
    MirrorRule mirror;
    mirror.joint = read_joint_name(reader, rule, "mirror.joint", "joint");
    mirror.from = read_joint_name(reader, rule, "mirror.from", "from");
    const bool in_template = std::any_of(joints.begin(), joints.end(), [&](const FamilyJoint& j) { return j.joint == mirror.from; });
    if (!in_template) reader.fail(&rule, "mirror.from", "names no joint of [motion.joints]");
    const bool taken = std::any_of(joints.begin(), joints.end(), [&](const FamilyJoint& j) { return j.joint == mirror.joint; }) ||
                       std::any_of(out.begin(), out.end(), [&](const MirrorRule& m) { return m.joint == mirror.joint; });
    if (taken) reader.fail(&rule, "mirror.joint", "this joint already has a motion");
    mirror.shift_periods = reader.number_in(rule, "mirror", "shift_periods", 0.0);
    mirror.negate_offset = reader.boolean_in(rule, "mirror", "negate_offset", false);
    mirror.negate_amplitude = reader.boolean_in(rule, "mirror", "negate_amplitude", false);
    out.push_back(mirror);
  }
  return out;
}

// A closed-loop term's `joints = [...]`; `name` is the key's qualified name in errors.
std::vector<nao::JointId> read_joint_list(const Reader& reader, const toml::table& term, const std::string& name) {
  const toml::node* joints = term.get("joints");
  if (joints == nullptr) reader.fail(&term, name, "missing");
  std::vector<nao::JointId> out;
  for (const toml::node& joint : reader.array_of(*joints, name, 0)) out.push_back(read_joint_node(reader, joint, name));
  return out;
}

std::vector<FamilyGyroFeedback> read_gyro_feedback(const Reader& reader, const toml::node& node,
                                                   const std::vector<std::string>& genes) {
  const toml::array* terms = node.as_array();
  if (terms == nullptr) reader.fail(&node, "gyro_feedback", "expected [[gyro_feedback]] tables");
  std::vector<FamilyGyroFeedback> out;
  for (const toml::node& item : *terms) {
    const toml::table& term = reader.table_of(item, "gyro_feedback");
    reader.only_keys(term, "gyro_feedback", {"joints", "axis", "gain_deg_per_deg_s"});
    FamilyGyroFeedback feedback;
    feedback.joints = read_joint_list(reader, term, "gyro_feedback.joints");
    const std::string axis = reader.string_in(term, "gyro_feedback", "axis");
    if (axis != "pitch" && axis != "roll") {
      reader.fail(term.get("axis"), "gyro_feedback.axis", "expected \"pitch\" (the gyro's x rate) or \"roll\" (its y rate)");
    }
    feedback.axis = axis == "pitch" ? GyroAxis::pitch : GyroAxis::roll;
    const toml::node* gain = term.get("gain_deg_per_deg_s");
    if (gain == nullptr) reader.fail(&term, "gyro_feedback.gain_deg_per_deg_s", "missing");
    feedback.gain_deg_per_deg_s = read_family_value(reader, *gain, "gyro_feedback.gain_deg_per_deg_s", genes);
    out.push_back(std::move(feedback));
  }
  return out;
}

FamilyPhaseReset read_phase_reset(const Reader& reader, const toml::node& node, const std::vector<std::string>& genes) {
  const toml::table& table = reader.table_of(node, "phase_reset");
  reader.only_keys(table, "phase_reset", {"gain", "left_touchdown_periods", "right_shift_periods"});
  FamilyPhaseReset reset;
  auto value = [&](std::string_view key, FamilyValue& out, bool required) {
    const toml::node* given = table.get(key);
    if (given == nullptr && required) reader.fail(&table, Reader::qualified("phase_reset", key), "missing");
    if (given != nullptr) out = read_family_value(reader, *given, Reader::qualified("phase_reset", key), genes);
  };
  value("gain", reset.gain, true);
  value("left_touchdown_periods", reset.left_touchdown_periods, true);
  value("right_shift_periods", reset.right_shift_periods, false);
  if (reset.gain.gene == FamilyValue::kConstant && (reset.gain.constant < 0.0 || reset.gain.constant > 1.0)) {
    reader.fail(table.get("gain"), "phase_reset.gain", "must lie in [0, 1]");
  }
  return reset;
}

FamilyHeadingControl read_heading_control(const Reader& reader, const toml::node& node, const std::vector<std::string>& genes) {
  const toml::table& table = reader.table_of(node, "heading_control");
  reader.only_keys(table, "heading_control", {"error_limit_deg", "average_periods", "steer"});
  FamilyHeadingControl control;
  if (const toml::node* limit = table.get("error_limit_deg")) {
    control.error_limit_deg = read_family_value(reader, *limit, "heading_control.error_limit_deg", genes);
    if (control.error_limit_deg.gene == FamilyValue::kConstant && !(control.error_limit_deg.constant > 0.0)) {
      reader.fail(limit, "heading_control.error_limit_deg", "must be > 0 deg");
    }
  }
  if (const toml::node* average = table.get("average_periods")) {
    control.average_periods = read_family_value(reader, *average, "heading_control.average_periods", genes);
    if (control.average_periods.gene == FamilyValue::kConstant && control.average_periods.constant < 0.0) {
      reader.fail(average, "heading_control.average_periods", "must be >= 0 periods");
    }
  }
  const toml::node* steer = table.get("steer");
  if (steer == nullptr || !steer->is_array_of_tables()) {
    reader.fail(steer != nullptr ? steer : &table, "heading_control.steer", "expected [[heading_control.steer]] tables");
  }
  for (const toml::node& item : *steer->as_array()) {
    const toml::table& term = reader.table_of(item, "heading_control.steer");
    reader.only_keys(term, "heading_control.steer", {"joints", "gain_deg_per_deg", "rate_gain_deg_per_deg_s", "feedforward_deg_per_deg_s"});
    FamilyHeadingSteer out;
    out.joints = read_joint_list(reader, term, "heading_control.steer.joints");
    const toml::node* gain = term.get("gain_deg_per_deg");
    if (gain == nullptr) reader.fail(&term, "heading_control.steer.gain_deg_per_deg", "missing");
    out.gain_deg_per_deg = read_family_value(reader, *gain, "heading_control.steer.gain_deg_per_deg", genes);
    if (const toml::node* rate_gain = term.get("rate_gain_deg_per_deg_s")) {
      out.rate_gain_deg_per_deg_s = read_family_value(reader, *rate_gain, "heading_control.steer.rate_gain_deg_per_deg_s", genes);
    }
    if (const toml::node* feedforward = term.get("feedforward_deg_per_deg_s")) {
      out.feedforward_deg_per_deg_s = read_family_value(reader, *feedforward, "heading_control.steer.feedforward_deg_per_deg_s", genes);
    }
    control.steer.push_back(std::move(out));
  }
  return control;
}

GaitFamily read_family(const Reader& reader, const toml::table& root) {
  // [speed], [range] and [family].repair are the optimiser's; they are checked by ga/.
  GaitFamily family;
  const toml::node* header = root.get("family");
  if (header == nullptr) reader.fail(&root, "family", "missing table [family] (name, kind)");
  const toml::table& about = reader.table_of(*header, "family");
  family.name = reader.string_in(about, "family", "name");
  const std::string kind = reader.string_in(about, "family", "kind");
  if (kind != "periodic" && kind != "keyframes") {
    reader.fail(about.get("kind"), "family.kind", "expected \"periodic\" (a gait) or \"keyframes\" (a finite motion)");
  }
  family.kind = kind == "periodic" ? FamilyKind::periodic : FamilyKind::keyframes;
  if (family.kind == FamilyKind::keyframes) {
    reader.only_keys(root, "", {"family", "genes", "keyframe"});
  } else {
    reader.only_keys(root, "", {"family", "genes", "motion", "mirror", "gyro_feedback", "phase_reset", "heading_control",
                                "speed", "range"});
  }
  const toml::node* genes = root.get("genes");
  if (genes == nullptr) reader.fail(&root, "genes", "missing table [genes]");
  family.genes = read_gene_names(reader, reader.table_of(*genes, "genes"));
  if (family.kind == FamilyKind::keyframes) {
    const toml::node* keyframes = root.get("keyframe");
    if (keyframes == nullptr) reader.fail(&root, "keyframe", "a keyframe family needs [[keyframe]] tables");
    family.keyframes = read_keyframes(reader, *keyframes, family.genes);
    return family;
  }
  const toml::node* motion = root.get("motion");
  if (motion == nullptr) reader.fail(&root, "motion", "missing table [motion]");
  MotionTemplate periodic = read_motion_template(reader, reader.table_of(*motion, "motion"), "motion", family.genes);
  family.period_s = periodic.period_s;
  family.joints = std::move(periodic.joints);
  if (const toml::node* mirror = root.get("mirror")) family.mirrors = read_mirrors(reader, *mirror, family.joints);
  if (const toml::node* feedback = root.get("gyro_feedback")) {
    family.gyro_feedback = read_gyro_feedback(reader, *feedback, family.genes);
  }
  if (const toml::node* reset = root.get("phase_reset")) family.phase_reset = read_phase_reset(reader, *reset, family.genes);
  if (const toml::node* heading = root.get("heading_control")) {
    family.heading_control = read_heading_control(reader, *heading, family.genes);
  }
  return family;
}

double value_of(const FamilyValue& value, std::span<const double> genes) {
  if (value.gene == FamilyValue::kConstant) return value.constant;
  return value.negated ? -genes[value.gene] : genes[value.gene];
}

JointOscillator realise(const FamilyJoint& joint, std::span<const double> genes) {
  JointOscillator oscillator{joint.joint, value_of(joint.offset_deg, genes), {}};
  for (const FamilyHarmonic& h : joint.harmonics) {
    oscillator.harmonics.push_back({value_of(h.amplitude_deg, genes), value_of(h.phase_rad, genes)});
  }
  return oscillator;
}

JointOscillator mirrored(const JointOscillator& from, const MirrorRule& rule) {
  JointOscillator out{rule.joint, rule.negate_offset ? -from.offset_deg : from.offset_deg, {}};
  for (std::size_t i = 0; i < from.harmonics.size(); ++i) {
    const double n = static_cast<double>(i + 1);
    const Harmonic& h = from.harmonics[i];
    out.harmonics.push_back({rule.negate_amplitude ? -h.amplitude_deg : h.amplitude_deg,
                             h.phase_rad + n * 2.0 * std::numbers::pi * rule.shift_periods});
  }
  return out;
}

GaitFamily build_paper_family() {
  GaitFamily family;
  family.name = "paper-19";
  for (const char* prefix : {"A", "phi", "C"}) {
    for (int i = 1; i <= nao::kPaperJointCount; ++i) family.genes.push_back(fmt::format("{}{}", prefix, i));
  }
  family.genes.push_back("T");
  auto gene = [&](std::size_t index) { return FamilyValue{0.0, index}; };
  const std::size_t n = nao::kPaperJointCount;
  family.period_s = gene(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const nao::PaperJoint& paper = nao::kPaperJoints[i];
    family.joints.push_back({paper.left, gene(2 * n + i), {{gene(i), gene(n + i)}}});
    // Right pitch joints run half a period behind (phase + pi); right roll joints copy the left.
    family.mirrors.push_back({paper.right, paper.left, paper.right_adds_pi ? 0.5 : 0.0, false, false});
  }
  return family;
}

}  // namespace

const GaitFamily& paper_family() {
  static const GaitFamily family = build_paper_family();
  return family;
}

std::size_t gene_index(const GaitFamily& family, std::string_view name) {
  return static_cast<std::size_t>(std::find(family.genes.begin(), family.genes.end(), name) - family.genes.begin());
}

Expected<GaitFamily> parse_gait_family(std::string_view text, std::string_view source_name) {
  return read_toml<GaitFamily>(text, source_name, read_family);
}

Expected<GaitFamily> load_gait_family(const std::filesystem::path& path) {
  const Expected<std::string> text = read_text_file(path, "the gait family file");
  if (!text) return text.error();
  return parse_gait_family(*text, path.string());
}

Expected<FourierGait> decode(const GaitFamily& family, std::span<const double> genes) {
  if (genes.size() != family.genes.size()) {
    return Error{fmt::format("family {}: {} genes given, the family has {}", family.name, genes.size(), family.genes.size())};
  }
  if (family.kind != FamilyKind::periodic) return Error{fmt::format("family {}: a keyframe family is no gait", family.name)};
  FourierGait gait;
  gait.period_s = value_of(family.period_s, genes);
  if (!(gait.period_s > 0.0)) return Error{fmt::format("family {}: the period must be > 0 s, is {}", family.name, gait.period_s)};
  for (const FamilyJoint& joint : family.joints) gait.joints.push_back(realise(joint, genes));
  for (const MirrorRule& rule : family.mirrors) {
    const JointOscillator* from = find_oscillator(gait, rule.from);
    gait.joints.push_back(mirrored(*from, rule));
  }
  return gait;
}

Expected<KeyframeMotion> decode_keyframes(const GaitFamily& family, std::span<const double> genes) {
  if (family.kind != FamilyKind::keyframes) return Error{fmt::format("family {}: a periodic family is no finite motion", family.name)};
  if (genes.size() != family.genes.size()) {
    return Error{fmt::format("family {}: {} genes given, the family has {}", family.name, genes.size(), family.genes.size())};
  }
  KeyframeMotion motion;
  for (const FamilyKeyframe& keyframe : family.keyframes) {
    Keyframe out{value_of(keyframe.duration_s, genes), {}};
    if (!(out.duration_s > 0.0)) {
      return Error{fmt::format("family {}: keyframe {} lasts {} s, must be > 0", family.name, motion.keyframes.size() + 1, out.duration_s)};
    }
    for (const auto& [joint, value] : keyframe.targets_deg) out.targets.push_back({joint, value_of(value, genes)});
    motion.keyframes.push_back(std::move(out));
  }
  return motion;
}

std::vector<GyroFeedback> decode_feedback(const GaitFamily& family, std::span<const double> genes) {
  std::vector<GyroFeedback> out;
  for (const FamilyGyroFeedback& term : family.gyro_feedback) {
    const double gain = value_of(term.gain_deg_per_deg_s, genes);
    if (gain == 0.0) continue;
    for (const nao::JointId joint : term.joints) out.push_back({joint, term.axis, gain});
  }
  return out;
}

std::optional<PhaseReset> decode_phase_reset(const GaitFamily& family, std::span<const double> genes) {
  if (!family.phase_reset) return std::nullopt;
  const PhaseReset reset{std::clamp(value_of(family.phase_reset->gain, genes), 0.0, 1.0),
                         value_of(family.phase_reset->left_touchdown_periods, genes),
                         value_of(family.phase_reset->right_shift_periods, genes)};
  if (reset.gain == 0.0) return std::nullopt;
  return reset;
}

HeadingControlSettings decode_heading_control(const GaitFamily& family, std::span<const double> genes) {
  HeadingControlSettings settings;
  if (!family.heading_control) return settings;
  settings.error_limit_deg = std::max(0.0, value_of(family.heading_control->error_limit_deg, genes));
  settings.average_window_s = std::max(0.0, value_of(family.heading_control->average_periods, genes)) * value_of(family.period_s, genes);
  for (const FamilyHeadingSteer& steer : family.heading_control->steer) {
    const double gain = value_of(steer.gain_deg_per_deg, genes);
    const double rate_gain = value_of(steer.rate_gain_deg_per_deg_s, genes);
    const double feedforward = value_of(steer.feedforward_deg_per_deg_s, genes);
    if (gain == 0.0 && rate_gain == 0.0 && feedforward == 0.0) continue;
    for (const nao::JointId joint : steer.joints) settings.terms.push_back({joint, gain, rate_gain, feedforward});
  }
  return settings;
}

}  // namespace gaitforge::agent
