#include "gaitforge/agent/gait_file.hpp"

#include <cmath>
#include <optional>
#include <string>

#include <fmt/ranges.h>

#include "gaitforge/agent/gait_family.hpp"
#include "keyframe_template.hpp"
#include "motion_template.hpp"
#include "toml_reader.hpp"

namespace gaitforge::agent {
namespace {

// [genes] of a params file: exactly the family's genes, in any order.
std::vector<double> read_genes(const Reader& reader, const toml::table& genes, const GaitFamily& family) {
  std::vector<double> values(family.genes.size(), 0.0);
  for (const auto& [key, node] : genes) {
    const std::size_t index = gene_index(family, key.str());
    if (index == family.genes.size()) {
      reader.fail(&node, fmt::format("genes.{}", key.str()),
                  fmt::format("unknown gene (family {} has {})", family.name, fmt::join(family.genes, ", ")));
    }
    values[index] = reader.number(node, fmt::format("genes.{}", key.str()));
  }
  for (std::size_t i = 0; i < family.genes.size(); ++i) {
    if (!genes.contains(family.genes[i])) reader.fail(&genes, fmt::format("genes.{}", family.genes[i]), "missing gene");
  }
  return values;
}

TrialSettings read_trial(const Reader& reader, const toml::table& table) {
  reader.only_keys(table, "trial", {"length_s", "ramp_s", "settle_s", "start", "ball", "commanded_yaw_rate_deg_s", "fall_penalty", "seed"});
  TrialSettings trial;
  trial.length_s = reader.number_in(table, "trial", "length_s", trial.length_s);
  if (trial.length_s <= 0.0) reader.fail(table.get("length_s"), "trial.length_s", "must be > 0 s");
  trial.ramp_s = reader.number_in(table, "trial", "ramp_s", trial.ramp_s);
  if (trial.ramp_s < 0.0) reader.fail(table.get("ramp_s"), "trial.ramp_s", "must be >= 0 s");
  trial.settle_s = reader.number_in(table, "trial", "settle_s", trial.settle_s);
  if (trial.settle_s < 0.0) reader.fail(table.get("settle_s"), "trial.settle_s", "must be >= 0 s");
  trial.fall_penalty = reader.number_in(table, "trial", "fall_penalty", trial.fall_penalty);
  trial.commanded_yaw_rate_deg_s = reader.number_in(table, "trial", "commanded_yaw_rate_deg_s", trial.commanded_yaw_rate_deg_s);
  if (const toml::node* start = table.get("start")) {
    const toml::array& xyz = reader.array_of(*start, "trial.start", 3);
    trial.start_x_m = reader.number(xyz[0], "trial.start");
    trial.start_y_m = reader.number(xyz[1], "trial.start");
    trial.start_yaw_deg = reader.number(xyz[2], "trial.start");
  }
  if (const toml::node* ball = table.get("ball")) {
    const toml::array& xy = reader.array_of(*ball, "trial.ball", 2);
    trial.ball_x_m = reader.number(xy[0], "trial.ball");
    trial.ball_y_m = reader.number(xy[1], "trial.ball");
  }
  if (const toml::node* seed = table.get("seed")) {
    std::optional<std::int64_t> value = seed->value<std::int64_t>();
    if (!seed->is_integer() || !value || *value < 0) reader.fail(seed, "trial.seed", "expected an integer >= 0");
    trial.seed = static_cast<std::uint64_t>(*value);
  }
  return trial;
}

ControlSettings read_control(const Reader& reader, const toml::table& table) {
  reader.only_keys(table, "control", {"gain_per_cycle", "limit_margin_deg"});
  ControlSettings control;
  control.gain_per_cycle = reader.number_in(table, "control", "gain_per_cycle", control.gain_per_cycle);
  if (control.gain_per_cycle <= 0.0 || control.gain_per_cycle > 1.0) {
    reader.fail(table.get("gain_per_cycle"), "control.gain_per_cycle", "must lie in (0, 1]");
  }
  control.limit_margin_deg = reader.number_in(table, "control", "limit_margin_deg", control.limit_margin_deg);
  if (control.limit_margin_deg < 0.0 || control.limit_margin_deg > 10.0) {
    reader.fail(table.get("limit_margin_deg"), "control.limit_margin_deg", "must lie in [0, 10] deg");
  }
  return control;
}

// A file named by a key is read relative to the folder of the file that names it.
std::filesystem::path read_relative_path(const Reader& reader, const toml::node& node, std::string_view key,
                                         std::string_view expected, const std::filesystem::path& base_dir) {
  const std::optional<std::string> path = node.value_exact<std::string>();
  if (!path) reader.fail(&node, key, expected);
  std::filesystem::path file(*path);
  if (file.is_relative()) file = base_dir / file;
  return file;
}

// The lay-down motion of a get-up trial: a motion file.
KeyframeMotion read_lay_down(const Reader& reader, const toml::node& node, const std::filesystem::path& base_dir) {
  const std::filesystem::path file =
      read_relative_path(reader, node, "fitness.lay_down", "expected the path of a motion file (string)", base_dir);
  Expected<GaitFile> motion = load_gait_file(file);
  if (!motion.ok()) reader.fail(&node, "fitness.lay_down", motion.error().message());
  if (!motion->motion) reader.fail(&node, "fitness.lay_down", fmt::format("{} holds a gait, not a finite motion", file.string()));
  return std::move(*motion->motion);
}

FitnessSettings read_fitness(const Reader& reader, const toml::table& table, const std::filesystem::path& base_dir) {
  reader.only_keys(table, "fitness",
                   {"kind", "heading_drift_weight_per_rad", "lateral_deviation_weight_per_m", "support_margin_weight_per_m",
                    "turn_direction", "position_drift_weight_per_m", "lay_down", "lay_down_perturb_deg"});
  FitnessSettings fitness;
  if (table.contains("kind")) {
    const std::string kind = reader.string_in(table, "fitness", "kind");
    if (!fitness_kind_by_name(kind)) {
      reader.fail(table.get("kind"), "fitness.kind", fmt::format("unknown kind (known: {})", fitness_kind_names()));
    }
    fitness.kind = *fitness_kind_by_name(kind);
  }
  // A key of another kind would be silently ignored: name it instead.
  const bool turn = fitness.kind == FitnessKind::turn;
  const bool getup = fitness.kind == FitnessKind::getup;
  for (const char* key : {"heading_drift_weight_per_rad", "lateral_deviation_weight_per_m", "support_margin_weight_per_m"}) {
    if ((turn || getup) && table.contains(key)) reader.fail(table.get(key), fmt::format("fitness.{}", key), "applies to kind = \"walk\" only");
  }
  for (const char* key : {"turn_direction", "position_drift_weight_per_m"}) {
    if (!turn && table.contains(key)) reader.fail(table.get(key), fmt::format("fitness.{}", key), "applies to kind = \"turn\" only");
  }
  for (const char* key : {"lay_down", "lay_down_perturb_deg"}) {
    if (!getup && table.contains(key)) reader.fail(table.get(key), fmt::format("fitness.{}", key), "applies to kind = \"getup\" only");
  }
  if (getup) {
    const toml::node* lay_down = table.get("lay_down");
    if (lay_down == nullptr) reader.fail(&table, "fitness.lay_down", "kind = \"getup\" needs the lay-down motion's file");
    fitness.lay_down = read_lay_down(reader, *lay_down, base_dir);
    fitness.lay_down_perturb_deg = reader.number_in(table, "fitness", "lay_down_perturb_deg", 0.0);
    if (fitness.lay_down_perturb_deg < 0.0 || fitness.lay_down_perturb_deg > 45.0) {
      reader.fail(table.get("lay_down_perturb_deg"), "fitness.lay_down_perturb_deg", "must lie in [0, 45] deg");
    }
  }
  if (turn) {
    if (!table.contains("turn_direction")) reader.fail(&table, "fitness.turn_direction", "kind = \"turn\" needs \"left\" or \"right\"");
    const std::string direction = reader.string_in(table, "fitness", "turn_direction");
    if (direction != "left" && direction != "right") reader.fail(table.get("turn_direction"), "fitness.turn_direction", "must be \"left\" or \"right\"");
    fitness.turn_direction = direction == "left" ? TurnDirection::left : TurnDirection::right;
  }
  fitness.heading_drift_weight_per_rad =
      reader.number_in(table, "fitness", "heading_drift_weight_per_rad", fitness.heading_drift_weight_per_rad);
  fitness.lateral_deviation_weight_per_m =
      reader.number_in(table, "fitness", "lateral_deviation_weight_per_m", fitness.lateral_deviation_weight_per_m);
  fitness.support_margin_weight_per_m =
      reader.number_in(table, "fitness", "support_margin_weight_per_m", fitness.support_margin_weight_per_m);
  fitness.position_drift_weight_per_m =
      reader.number_in(table, "fitness", "position_drift_weight_per_m", fitness.position_drift_weight_per_m);
  for (const char* key : {"heading_drift_weight_per_rad", "lateral_deviation_weight_per_m", "support_margin_weight_per_m",
                          "position_drift_weight_per_m"}) {
    const toml::node* weight = table.get(key);
    if (weight && !(*weight->value<double>() >= 0.0)) reader.fail(weight, fmt::format("fitness.{}", key), "must be >= 0");
  }
  return fitness;
}

// `family = "path"`.
GaitFamily read_family_key(const Reader& reader, const toml::node& node, const std::filesystem::path& base_dir) {
  const std::filesystem::path file = read_relative_path(reader, node, "family", "expected a path (string)", base_dir);
  Expected<GaitFamily> family = load_gait_family(file);
  if (!family.ok()) reader.fail(&node, "family", family.error().message());
  return std::move(*family);
}

GaitFile read_file(const Reader& reader, const toml::table& root, const std::filesystem::path& base_dir) {
  reader.only_keys(root, "", {"family", "genes", "gait", "keyframe", "trial", "control", "fitness"});
  const toml::node* genes = root.get("genes");
  const toml::node* gait = root.get("gait");
  const toml::node* keyframes = root.get("keyframe");
  const toml::node* family_key = root.get("family");
  if ((genes != nullptr) + (gait != nullptr) + (keyframes != nullptr) != 1) {
    const toml::node* first = genes != nullptr ? genes : gait != nullptr ? gait : keyframes;
    reader.fail(first, "genes/gait/keyframe",
                "give exactly one of [genes] (the paper's 19-parameter walk, or the genes of `family`), [gait] (a general "
                "gait) or [[keyframe]] tables (a general finite motion)");
  }
  if (family_key != nullptr && genes == nullptr) reader.fail(family_key, "family", "a family needs [genes]");
  GaitFile file;
  if (genes != nullptr) {
    const GaitFamily family = family_key != nullptr ? read_family_key(reader, *family_key, base_dir) : paper_family();
    const toml::table& gene_table = reader.table_of(*genes, "genes");
    const std::vector<double> values = read_genes(reader, gene_table, family);
    if (family.period_s.gene != FamilyValue::kConstant && !(values[family.period_s.gene] > 0.0)) {
      const std::string& name = family.genes[family.period_s.gene];
      reader.fail(gene_table.get(name), fmt::format("genes.{}", name), "the period must be > 0 s");
    }
    if (family.kind == FamilyKind::keyframes) {
      Expected<KeyframeMotion> motion = decode_keyframes(family, values);
      if (!motion.ok()) reader.fail(genes, "genes", motion.error().message());
      file.motion = std::move(*motion);
    } else {
      Expected<FourierGait> decoded = decode(family, values);
      if (!decoded.ok()) reader.fail(genes, "genes", decoded.error().message());
      file.gait = std::move(*decoded);
      file.feedback = decode_feedback(family, values);
      file.phase_reset = decode_phase_reset(family, values);
      file.heading = decode_heading_control(family, values);
    }
  } else if (keyframes != nullptr) {
    GaitFamily family{"keyframe", FamilyKind::keyframes, {}, {}, {}, {}, {}, {}, read_keyframes(reader, *keyframes, {}), {}};
    file.motion = *decode_keyframes(family, {});
  } else {
    const MotionTemplate motion = read_motion_template(reader, reader.table_of(*gait, "gait"), "gait", {});
    file.gait = *decode(GaitFamily{"gait", FamilyKind::periodic, {}, motion.period_s, motion.joints, {}, {}, {}, {}, {}}, {});
  }
  if (const toml::node* trial = root.get("trial")) file.trial = read_trial(reader, reader.table_of(*trial, "trial"));
  if (const toml::node* control = root.get("control")) {
    file.control = read_control(reader, reader.table_of(*control, "control"));
  }
  if (const toml::node* fitness = root.get("fitness")) {
    file.fitness = read_fitness(reader, reader.table_of(*fitness, "fitness"), base_dir);
  }
  if (file.fitness.kind == FitnessKind::getup && !file.motion) {
    reader.fail(root.get("fitness"), "fitness.kind", "kind = \"getup\" plays a finite motion: the file needs a keyframe family's [genes] or [[keyframe]] tables");
  }
  return file;
}

}  // namespace

Expected<GaitFile> parse_gait_file(std::string_view text, std::string_view source_name,
                                 const std::filesystem::path& base_dir) {
  return read_toml<GaitFile>(text, source_name, [&](const Reader& reader, const toml::table& root) {
    return read_file(reader, root, base_dir);
  });
}

Expected<GaitFile> load_gait_file(const std::filesystem::path& path) {
  const Expected<std::string> text = read_text_file(path, "the gait file");
  if (!text) return text.error();
  return parse_gait_file(*text, path.string(), path.parent_path());
}

}  // namespace gaitforge::agent
