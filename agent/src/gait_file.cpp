#include "gaitforge/agent/gait_file.hpp"

#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "gaitforge/agent/paper_walk.hpp"

namespace gaitforge::agent {
namespace {

// Raised inside the parser only; parse_gait_file turns it into an Error value.
struct FileError {
  std::string message;
};

class Reader {
 public:
  explicit Reader(std::string_view source) : source_(source) {}

  [[noreturn]] void fail(const toml::node* node, std::string_view key, std::string_view what) const {
    if (node != nullptr && node->source().begin.line > 0) {
      throw FileError{fmt::format("{}:{}: {}: {}", source_, node->source().begin.line, key, what)};
    }
    throw FileError{fmt::format("{}: {}: {}", source_, key, what)};
  }

  double number(const toml::node& node, std::string_view key) const {
    std::optional<double> value = node.value<double>();
    if (!node.is_number() || !value) fail(&node, key, "expected a number");
    if (!std::isfinite(*value)) fail(&node, key, "expected a finite number");
    return *value;
  }

  double number_in(const toml::table& table, std::string_view table_name, std::string_view key,
                   double fallback) const {
    const toml::node* node = table.get(key);
    return node == nullptr ? fallback : number(*node, qualified(table_name, key));
  }

  const toml::array& array_of(const toml::node& node, std::string_view key, std::size_t size) const {
    const toml::array* array = node.as_array();
    if (array == nullptr) fail(&node, key, "expected an array of numbers");
    if (size != 0 && array->size() != size) {
      fail(&node, key, fmt::format("expected {} numbers, found {}", size, array->size()));
    }
    return *array;
  }

  const toml::table& table_of(const toml::node& node, std::string_view key) const {
    const toml::table* table = node.as_table();
    if (table == nullptr) fail(&node, key, "expected a table");
    return *table;
  }

  void only_keys(const toml::table& table, std::string_view table_name,
                 std::initializer_list<std::string_view> allowed) const {
    for (const auto& [key, node] : table) {
      bool known = false;
      for (std::string_view name : allowed) known = known || key.str() == name;
      if (!known) fail(&node, qualified(table_name, key.str()), "unknown key");
    }
  }

  static std::string qualified(std::string_view table_name, std::string_view key) {
    return table_name.empty() ? std::string(key) : fmt::format("{}.{}", table_name, key);
  }

 private:
  std::string_view source_;
};

PaperGenes read_genes(const Reader& reader, const toml::table& genes) {
  PaperGenes result;
  auto gene = [&](std::string_view name) {
    const toml::node* node = genes.get(name);
    if (node == nullptr) reader.fail(&genes, fmt::format("genes.{}", name), "missing gene");
    return reader.number(*node, fmt::format("genes.{}", name));
  };
  for (const auto& [key, node] : genes) {
    const std::string_view name = key.str();
    bool known = name == "T";
    for (int i = 1; i <= nao::kPaperJointCount; ++i) {
      known = known || name == fmt::format("A{}", i) || name == fmt::format("phi{}", i) ||
              name == fmt::format("C{}", i);
    }
    if (!known) reader.fail(&node, fmt::format("genes.{}", name), "unknown gene (A1..A6, phi1..phi6, C1..C6, T)");
  }
  for (int i = 0; i < nao::kPaperJointCount; ++i) {
    result.amplitude_deg[i] = gene(fmt::format("A{}", i + 1));
    result.phase_rad[i] = gene(fmt::format("phi{}", i + 1));
    result.offset_deg[i] = gene(fmt::format("C{}", i + 1));
  }
  result.period_s = gene("T");
  if (result.period_s <= 0.0) reader.fail(genes.get("T"), "genes.T", "the period must be > 0 s");
  return result;
}

FourierGait read_general_gait(const Reader& reader, const toml::table& table) {
  reader.only_keys(table, "gait", {"period_s", "joints"});
  FourierGait gait;
  const toml::node* period = table.get("period_s");
  if (period == nullptr) reader.fail(&table, "gait.period_s", "missing");
  gait.period_s = reader.number(*period, "gait.period_s");
  if (gait.period_s <= 0.0) reader.fail(period, "gait.period_s", "the period must be > 0 s");
  const toml::node* joints = table.get("joints");
  if (joints == nullptr) return gait;
  for (const auto& [key, node] : reader.table_of(*joints, "gait.joints")) {
    const std::string name = fmt::format("gait.joints.{}", key.str());
    std::optional<nao::JointId> id = nao::joint_by_effector(key.str());
    if (!id) id = nao::joint_by_perceptor(key.str());
    if (!id) reader.fail(&node, name, "unknown joint (use an effector name such as lle3 or a perceptor name such as llj3)");
    if (find_oscillator(gait, *id) != nullptr) reader.fail(&node, name, "joint given twice");
    const toml::table& joint = reader.table_of(node, name);
    reader.only_keys(joint, name, {"offset_deg", "amplitude_deg", "phase_rad"});
    JointOscillator oscillator{*id, reader.number_in(joint, name, "offset_deg", 0.0), {}};
    const toml::node* amplitudes = joint.get("amplitude_deg");
    const toml::node* phases = joint.get("phase_rad");
    if ((amplitudes == nullptr) != (phases == nullptr)) {
      reader.fail(&joint, name, "amplitude_deg and phase_rad go together");
    }
    if (amplitudes != nullptr) {
      const toml::array& a = reader.array_of(*amplitudes, name + ".amplitude_deg", 0);
      const toml::array& p = reader.array_of(*phases, name + ".phase_rad", a.size());
      for (std::size_t n = 0; n < a.size(); ++n) {
        oscillator.harmonics.push_back({reader.number(a[n], name + ".amplitude_deg"),
                                        reader.number(p[n], name + ".phase_rad")});
      }
    }
    gait.joints.push_back(std::move(oscillator));
  }
  return gait;
}

TrialSettings read_trial(const Reader& reader, const toml::table& table) {
  reader.only_keys(table, "trial", {"length_s", "ramp_s", "start", "ball", "fall_penalty", "seed"});
  TrialSettings trial;
  trial.length_s = reader.number_in(table, "trial", "length_s", trial.length_s);
  if (trial.length_s <= 0.0) reader.fail(table.get("length_s"), "trial.length_s", "must be > 0 s");
  trial.ramp_s = reader.number_in(table, "trial", "ramp_s", trial.ramp_s);
  if (trial.ramp_s < 0.0) reader.fail(table.get("ramp_s"), "trial.ramp_s", "must be >= 0 s");
  trial.fall_penalty = reader.number_in(table, "trial", "fall_penalty", trial.fall_penalty);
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

GaitFile read_file(const Reader& reader, const toml::table& root) {
  reader.only_keys(root, "", {"genes", "gait", "trial", "control"});
  const toml::node* genes = root.get("genes");
  const toml::node* gait = root.get("gait");
  if ((genes == nullptr) == (gait == nullptr)) {
    reader.fail(genes != nullptr ? genes : gait, "genes/gait",
                "give exactly one of [genes] (the paper's 19-parameter walk) or [gait] (general)");
  }
  GaitFile file;
  file.gait = genes != nullptr ? paper_walk(read_genes(reader, reader.table_of(*genes, "genes")))
                               : read_general_gait(reader, reader.table_of(*gait, "gait"));
  if (const toml::node* trial = root.get("trial")) file.trial = read_trial(reader, reader.table_of(*trial, "trial"));
  if (const toml::node* control = root.get("control")) {
    file.control = read_control(reader, reader.table_of(*control, "control"));
  }
  return file;
}

}  // namespace

Result<GaitFile> parse_gait_file(std::string_view text, std::string_view source_name) {
  try {
    const toml::table root = toml::parse(text, source_name);
    return read_file(Reader(source_name), root);
  } catch (const toml::parse_error& error) {
    return Error{fmt::format("{}:{}: {}", source_name, error.source().begin.line, error.description())};
  } catch (const FileError& error) {
    return Error{error.message};
  }
}

Result<GaitFile> load_gait_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{fmt::format("{}: cannot open the gait file", path.string())};
  std::ostringstream text;
  text << in.rdbuf();
  return parse_gait_file(text.str(), path.string());
}

}  // namespace gaitforge::agent
