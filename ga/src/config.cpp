#include "gaitforge/ga/config.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <span>
#include <sstream>

#include <fmt/format.h>

#include "gaitforge/ga/algorithm_factory.hpp"
#include "gaitforge/ga/command_template.hpp"
#include "gaitforge/ga/validation.hpp"

namespace gaitforge::ga {
namespace {

// Reads one file's tables and turns every problem into "file:line:col: key 'x.y': what".
class ConfigReader {
 public:
  explicit ConfigReader(std::string_view source) : source_(source) {}

  Error at(const toml::source_region& where, std::string_view key, std::string_view what) const {
    return Error{fmt::format("{}:{}:{}: key '{}': {}", source_, where.begin.line, where.begin.column, key, what)};
  }

  // A missing optional key leaves `out` as it is.
  template <class Number>
  Status number(const toml::table& table, std::string_view section, std::string_view key, Number& out,
                double min, double max) const {
    const toml::node* node = table.get(key);
    if (!node) return success();
    const std::string name = fmt::format("{}.{}", section, key);
    std::optional<double> value;
    if constexpr (std::is_integral_v<Number>) {
      if (const auto integer = node->value_exact<std::int64_t>()) value = static_cast<double>(*integer);
      if (!value) return at(node->source(), name, "must be an integer");
    } else {
      value = node->value<double>();
      if (!value || !node->is_number()) return at(node->source(), name, "must be a number");
    }
    if (!(*value >= min && *value <= max)) {
      return at(node->source(), name, fmt::format("must be within [{}, {}], is {}", min, max, *value));
    }
    out = static_cast<Number>(*value);
    return success();
  }

  Status string(const toml::table& table, std::string_view section, std::string_view key, std::string& out) const {
    const toml::node* node = table.get(key);
    if (!node) return success();
    const auto value = node->value_exact<std::string>();
    if (!value) return at(node->source(), fmt::format("{}.{}", section, key), "must be a string");
    out = *value;
    return success();
  }

  Status choice(const toml::table& table, std::string_view section, std::string_view key,
                std::initializer_list<std::string_view> allowed, std::string& out) const {
    return choice(table, section, key, std::span<const std::string_view>(allowed.begin(), allowed.size()), out);
  }

  Status choice(const toml::table& table, std::string_view section, std::string_view key,
                std::span<const std::string_view> allowed, std::string& out) const {
    if (!table.contains(key)) return success();
    if (Status read = string(table, section, key, out); !read) return read;
    if (std::find(allowed.begin(), allowed.end(), out) != allowed.end()) return success();
    std::string list;
    for (std::string_view option : allowed) list += (list.empty() ? "" : ", ") + std::string(option);
    return at(table.get(key)->source(), fmt::format("{}.{}", section, key), fmt::format("must be one of: {}", list));
  }

  Status only_known(const toml::table& table, std::string_view section, std::initializer_list<std::string_view> known) const {
    for (const auto& [key, node] : table) {
      if (std::find(known.begin(), known.end(), key.str()) == known.end()) {
        return at(key.source(), section.empty() ? std::string(key.str()) : fmt::format("{}.{}", section, key.str()), "unknown key");
      }
    }
    return success();
  }

  Expected<const toml::table*> section(const toml::table& root, std::string_view key, bool required) const {
    const toml::node* node = root.get(key);
    if (!node) {
      if (required) return Error{fmt::format("{}: table [{}] missing", source_, key)};
      return static_cast<const toml::table*>(nullptr);
    }
    if (!node->is_table()) return at(node->source(), key, "must be a table");
    return node->as_table();
  }

  Expected<std::vector<std::string>> strings(const toml::node& node, std::string_view name) const {
    const toml::array* array = node.as_array();
    if (!array) return at(node.source(), name, "must be an array of strings");
    std::vector<std::string> out;
    for (const toml::node& item : *array) {
      const auto text = item.value_exact<std::string>();
      if (!text) return at(item.source(), name, "must be an array of strings");
      out.push_back(*text);
    }
    return out;
  }

  std::string_view source() const { return source_; }

 private:
  std::string source_;
};

Status read_ga(const ConfigReader& reader, const toml::table& ga, RunConfig& config) {
  if (Status s = reader.only_known(ga, "ga", {"algorithm", "seed", "population", "elite_count", "crossover_fraction",
                                              "mutation_rate", "scaling", "selection", "crossover", "mutation",
                                              "restart_stall_generations", "sigma0"});
      !s) {
    return s;
  }
  std::string ignored;
  std::string scaling = "rank";
  Status steps[] = {
      reader.choice(ga, "ga", "algorithm", algorithm_names(), config.algorithm),
      reader.number(ga, "ga", "seed", config.seed, 0, 9.0e15),
      reader.number(ga, "ga", "population", config.ga.population, 2, 1e7),
      reader.number(ga, "ga", "elite_count", config.ga.elite_count, 0, 1e7),
      reader.number(ga, "ga", "crossover_fraction", config.ga.crossover_fraction, 0, 1),
      reader.number(ga, "ga", "mutation_rate", config.ga.mutation_rate, 0, 1),
      reader.number(ga, "ga", "restart_stall_generations", config.restart_stall_generations, 0, 1e9),
      reader.number(ga, "ga", "sigma0", config.sigma0, 1e-6, 1),
      reader.choice(ga, "ga", "scaling", {"rank", "linear"}, scaling),
      // The paper's operators, named so the file reads as the paper's settings.
      reader.choice(ga, "ga", "selection", {"roulette"}, ignored),
      reader.choice(ga, "ga", "crossover", {"scattered"}, ignored),
      reader.choice(ga, "ga", "mutation", {"uniform"}, ignored),
  };
  for (Status& step : steps) {
    if (!step) return step;
  }
  config.ga.scaling = scaling == "rank" ? Scaling::rank : Scaling::linear;
  return success();
}

Status read_stop(const ConfigReader& reader, const toml::table& stop, RunConfig& config) {
  if (Status s = reader.only_known(stop, "stop", {"generations", "fitness_goal", "stall_generations", "stall_tolerance", "max_wall_s"}); !s) {
    return s;
  }
  double goal = 0;
  Status steps[] = {
      reader.number(stop, "stop", "generations", config.stop.generations, 1, 1e9),
      reader.number(stop, "stop", "fitness_goal", goal, -1e300, 1e300),
      reader.number(stop, "stop", "stall_generations", config.stop.stall_generations, 0, 1e9),
      reader.number(stop, "stop", "stall_tolerance", config.stop.stall_tolerance, 0, 1e300),
      reader.number(stop, "stop", "max_wall_s", config.stop.max_wall_s, 0, 1e12),
  };
  for (Status& step : steps) {
    if (!step) return step;
  }
  if (stop.contains("fitness_goal")) config.stop.fitness_goal = goal;
  return success();
}

Status read_genes(const ConfigReader& reader, const toml::table& genes, RunConfig& config) {
  auto bounds = parse_gene_bounds(genes, reader.source());
  if (!bounds) return bounds.error();
  config.genes = std::move(*bounds);
  return success();
}

Status read_trial(const ConfigReader& reader, const toml::table& trial, RunConfig& config) {
  if (const toml::node* seed = trial.get("seed")) {
    return reader.at(seed->source(), "trial.seed", "set the seed as ga.seed: it is the trial seed of every evaluation");
  }
  const toml::node* length = trial.get("length_s");
  if (!length) return Error{fmt::format("{}: key 'trial.length_s' missing", reader.source())};
  double length_s = 0;
  if (Status s = reader.number(trial, "trial", "length_s", length_s, 1e-9, 1e9); !s) return s;
  config.trial = trial;
  return success();
}

Status read_fitness(const ConfigReader& reader, const toml::table& fitness, RunConfig& config) {
  // The agent defines these (agent/README.md); the run checks them before its first trial.
  if (Status s = reader.only_known(fitness, "fitness",
                                   {"kind", "heading_drift_weight_per_rad", "lateral_deviation_weight_per_m",
                                    "support_margin_weight_per_m", "turn_direction", "position_drift_weight_per_m",
                                    "lay_down", "lay_down_perturb_deg"});
      !s) {
    return s;
  }
  std::string kind;
  std::string direction;
  double weight = 0;
  Status steps[] = {
      reader.choice(fitness, "fitness", "kind", {"walk", "turn", "getup"}, kind),
      reader.number(fitness, "fitness", "lay_down_perturb_deg", weight, 0, 45),
      reader.number(fitness, "fitness", "heading_drift_weight_per_rad", weight, 0, 1e9),
      reader.number(fitness, "fitness", "lateral_deviation_weight_per_m", weight, 0, 1e9),
      reader.number(fitness, "fitness", "support_margin_weight_per_m", weight, 0, 1e9),
      reader.choice(fitness, "fitness", "turn_direction", {"left", "right"}, direction),
      reader.number(fitness, "fitness", "position_drift_weight_per_m", weight, 0, 1e9),
  };
  for (Status& step : steps) {
    if (!step) return step;
  }
  if (kind == "turn" && direction.empty()) {
    return reader.at(fitness.source(), "fitness.turn_direction", "kind = \"turn\" needs \"left\" or \"right\"");
  }
  const toml::node* lay_down = fitness.get("lay_down");
  if (kind == "getup" && !(lay_down && lay_down->is_string())) {
    return reader.at(fitness.source(), "fitness.lay_down", "kind = \"getup\" needs the lay-down motion's file (a string)");
  }
  config.fitness = fitness;
  return success();
}

// `node` is the config's `family` key; absent when `family_file` replaces the config's genes.
Status read_family(const ConfigReader& reader, const toml::node* node, const std::filesystem::path& base_dir,
                   const std::optional<std::filesystem::path>& family_file, RunConfig& config) {
  const auto path = node ? node->value_exact<std::string>() : std::nullopt;
  if (node && !path) return reader.at(node->source(), "family", "must be a path (string)");
  std::filesystem::path file = family_file.value_or(std::filesystem::path(path.value_or("")));
  if (file.is_relative()) file = base_dir / file;
  auto family = load_family(file);
  if (!family) return node ? reader.at(node->source(), "family", family.error().message()) : family.error();
  config.genes = family->genes;
  config.family = std::move(*family);
  config.family_file = std::filesystem::absolute(file).lexically_normal();
  return success();
}

Status read_evaluation(const ConfigReader& reader, const toml::table& evaluation, RunConfig& config) {
  if (Status s = reader.only_known(evaluation, "evaluation", {"command", "timeout_s", "retries", "penalty", "workers"}); !s) {
    return s;
  }
  Status steps[] = {
      reader.number(evaluation, "evaluation", "timeout_s", config.evaluation.timeout_s, 0.001, 1e9),
      reader.number(evaluation, "evaluation", "retries", config.evaluation.retries, 0, 100),
      reader.number(evaluation, "evaluation", "penalty", config.evaluation.penalty, -1e300, 1e300),
      reader.number(evaluation, "evaluation", "workers", config.evaluation.workers, 0, 4096),
  };
  for (Status& step : steps) {
    if (!step) return step;
  }
  if (const toml::node* command = evaluation.get("command")) {
    auto argv = reader.strings(*command, "evaluation.command");
    if (!argv) return argv.error();
    if (argv->empty()) return reader.at(command->source(), "evaluation.command", "must name a program");
    for (const std::string& argument : *argv) {
      if (Status s = check_template_argument(argument); !s) return reader.at(command->source(), "evaluation.command", s.error().message());
    }
    config.evaluation.command = std::move(*argv);
  }
  return success();
}

Status read_results(const ConfigReader& reader, const toml::table& results, RunConfig& config) {
  if (Status s = reader.only_known(results, "results", {"row_labels", "keep_best_logs"}); !s) return s;
  if (const toml::node* keep = results.get("keep_best_logs")) {
    const auto value = keep->value_exact<bool>();
    if (!value) return reader.at(keep->source(), "results.keep_best_logs", "must be true or false");
    config.keep_best_logs = *value;
  }
  if (const toml::node* labels = results.get("row_labels")) {
    auto list = reader.strings(*labels, "results.row_labels");
    if (!list) return list.error();
    config.row_labels = std::move(*list);
  }
  return success();
}

Status read_slurm(const ConfigReader& reader, const toml::table& slurm, RunConfig& config) {
  if (Status s = reader.only_known(slurm, "slurm", {"partition", "time_limit_min", "cpus_per_task", "evaluations_per_task",
                                                    "sbatch_options", "poll_s"});
      !s) {
    return s;
  }
  SlurmSettings& settings = config.slurm;
  Status steps[] = {
      reader.string(slurm, "slurm", "partition", settings.partition),
      reader.number(slurm, "slurm", "time_limit_min", settings.time_limit_min, 0, 1e7),
      reader.number(slurm, "slurm", "cpus_per_task", settings.cpus_per_task, 1, 4096),
      reader.number(slurm, "slurm", "evaluations_per_task", settings.evaluations_per_task, 1, 1e7),
      reader.number(slurm, "slurm", "poll_s", settings.poll_s, 0.01, 3600),
  };
  for (Status& step : steps) {
    if (!step) return step;
  }
  if (const toml::node* options = slurm.get("sbatch_options")) {
    auto list = reader.strings(*options, "slurm.sbatch_options");
    if (!list) return list.error();
    settings.sbatch_options = std::move(*list);
  }
  return success();
}

Status read_validation(const ConfigReader& reader, const toml::table& validation, RunConfig& config) {
  if (Status s = reader.only_known(validation, "validation", {"gaits", "lengths_s", "starts", "position_m", "yaw_deg", "max_drift_deg"});
      !s) {
    return s;
  }
  ValidationSettings& settings = config.validation;
  Status steps[] = {
      reader.number(validation, "validation", "gaits", settings.gaits, 0, 1e6),
      reader.number(validation, "validation", "starts", settings.starts, 1, 1e6),
      reader.number(validation, "validation", "position_m", settings.position_m, 0, 1e3),
      reader.number(validation, "validation", "yaw_deg", settings.yaw_deg, 0, 180),
      reader.number(validation, "validation", "max_drift_deg", settings.max_drift_deg, 0, 1e6),
  };
  for (Status& step : steps) {
    if (!step) return step;
  }
  if (const toml::node* lengths = validation.get("lengths_s")) {
    const toml::array* array = lengths->as_array();
    if (!array || array->empty()) return reader.at(lengths->source(), "validation.lengths_s", "must be a non-empty array of seconds");
    settings.lengths_s.clear();
    for (const toml::node& item : *array) {
      const auto seconds = item.value<double>();
      if (!seconds || !item.is_number() || !(*seconds > 0)) {
        return reader.at(item.source(), "validation.lengths_s", "must hold positive numbers of seconds");
      }
      settings.lengths_s.push_back(*seconds);
    }
  }
  return success();
}

}  // namespace

Expected<RunConfig> parse_run_config(std::string_view text, std::string_view source_name,
                                     const std::filesystem::path& base_dir,
                                     const std::optional<std::filesystem::path>& family_file) {
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& error) {
    const auto& where = error.source().begin;
    return Error{fmt::format("{}:{}:{}: {}", source_name, where.line, where.column, error.description())};
  }
  const ConfigReader reader(source_name);
  if (Status s = reader.only_known(root, "", {"family", "ga", "stop", "genes", "trial", "fitness", "evaluation", "results",
                                          "slurm", "validation"});
      !s) {
    return s.error();
  }

  RunConfig config;
  config.evaluation.command = default_evaluation_command();
  struct Section {
    std::string_view name;
    bool required;
    Status (*read)(const ConfigReader&, const toml::table&, RunConfig&);
  };
  const toml::node* family = root.get("family");
  if (family && root.contains("genes")) {
    return reader.at(root.get("genes")->source(), "genes", "the family names the genes and their bounds; give one of family and [genes]");
  }
  const bool has_family = family || family_file;
  if (has_family) {
    if (Status s = read_family(reader, family, base_dir, family_file, config); !s) return s.error();
  }
  const Section sections[] = {{"ga", false, read_ga},       {"stop", false, read_stop},
                              {"genes", !has_family, read_genes}, {"trial", true, read_trial},
                              {"fitness", false, read_fitness},
                              {"evaluation", false, read_evaluation}, {"results", false, read_results},
                              {"slurm", false, read_slurm}, {"validation", false, read_validation}};
  for (const Section& section : sections) {
    // The family's genes replace the config's [genes] (--family).
    if (section.name == "genes" && has_family) continue;
    auto table = reader.section(root, section.name, section.required);
    if (!table) return table.error();
    if (*table) {
      if (Status s = section.read(reader, **table, config); !s) return s.error();
    }
  }
  // Every params file lies in the run folder: the lay-down motion is named from the config's folder.
  if (const toml::node* lay_down = config.fitness.get("lay_down")) {
    const std::filesystem::path file(lay_down->value_or(std::string{}));
    if (file.is_relative()) config.fitness.insert_or_assign("lay_down", std::filesystem::absolute(base_dir / file).lexically_normal().string());
  }
  if (config.validation.gaits > 0) {
    if (auto trials = validation_trials(config.validation, config.trial, config.seed); !trials) {
      return Error{fmt::format("{}: [validation]: {}", source_name, trials.error().message())};
    }
  }
  return config;
}

Expected<RunConfig> load_run_config(const std::filesystem::path& file, const std::optional<std::filesystem::path>& family_file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return Error{fmt::format("{}: cannot read the file", file.string())};
  std::ostringstream text;
  text << in.rdbuf();
  return parse_run_config(text.str(), file.string(), file.parent_path(), family_file);
}

Status apply_overrides(RunConfig& config, const RunOverrides& overrides) {
  if (overrides.population) {
    if (*overrides.population < 2) return Error{"--population must be at least 2"};
    config.ga.population = *overrides.population;
  }
  if (overrides.generations) {
    if (*overrides.generations < 1) return Error{"--generations must be at least 1"};
    config.stop.generations = *overrides.generations;
  }
  if (overrides.trial_length_s) {
    if (!(*overrides.trial_length_s > 0)) return Error{"--trial must be a positive number of seconds"};
    config.trial.insert_or_assign("length_s", *overrides.trial_length_s);
  }
  if (overrides.seed) config.seed = *overrides.seed;
  if (overrides.algorithm) config.algorithm = *overrides.algorithm;
  if (overrides.sigma0) {
    if (!(*overrides.sigma0 > 0 && *overrides.sigma0 <= 1)) return Error{"--sigma0 must lie in (0, 1]"};
    config.sigma0 = *overrides.sigma0;
  }
  for (const Genome& genome : overrides.initial) {
    if (const std::string outside = bounds_violation(genome, config.genes); !outside.empty()) return Error{"--initial: " + outside};
  }
  config.initial = overrides.initial;
  return success();
}

std::string overrides_to_toml(const RunOverrides& overrides) {
  toml::table table;
  if (overrides.population) table.insert("population", static_cast<std::int64_t>(*overrides.population));
  if (overrides.generations) table.insert("generations", static_cast<std::int64_t>(*overrides.generations));
  if (overrides.trial_length_s) table.insert("trial_length_s", *overrides.trial_length_s);
  if (overrides.seed) table.insert("seed", static_cast<std::int64_t>(*overrides.seed));
  if (overrides.algorithm) table.insert("algorithm", *overrides.algorithm);
  if (overrides.sigma0) table.insert("sigma0", *overrides.sigma0);
  if (!overrides.initial.empty()) {
    toml::array genomes;
    for (const Genome& genome : overrides.initial) {
      toml::array genes;
      for (double gene : genome) genes.push_back(gene);
      genomes.push_back(std::move(genes));
    }
    table.insert("initial", std::move(genomes));
  }
  std::ostringstream text;
  text << "# Command-line overrides of config.toml; --resume applies them again.\n" << table << "\n";
  return text.str();
}

Expected<RunOverrides> load_overrides(const std::filesystem::path& file) {
  RunOverrides overrides;
  if (!std::filesystem::exists(file)) return overrides;
  toml::table table;
  try {
    table = toml::parse_file(file.string());
  } catch (const toml::parse_error& error) {
    return Error{fmt::format("{}:{}: {}", file.string(), error.source().begin.line, error.description())};
  }
  if (auto v = table["population"].value<std::int64_t>()) overrides.population = static_cast<std::size_t>(*v);
  if (auto v = table["generations"].value<std::int64_t>()) overrides.generations = static_cast<std::size_t>(*v);
  if (auto v = table["trial_length_s"].value<double>()) overrides.trial_length_s = *v;
  if (auto v = table["seed"].value<std::int64_t>()) overrides.seed = static_cast<std::uint64_t>(*v);
  if (auto v = table["algorithm"].value<std::string>()) overrides.algorithm = *v;
  if (auto v = table["sigma0"].value<double>()) overrides.sigma0 = *v;
  if (const toml::array* genomes = table["initial"].as_array()) {
    for (const toml::node& genome : *genomes) {
      Genome genes;
      if (const toml::array* values = genome.as_array()) {
        for (const toml::node& value : *values) genes.push_back(value.value<double>().value_or(0.0));
      }
      overrides.initial.push_back(std::move(genes));
    }
  }
  return overrides;
}

Expected<Genome> read_genome(const std::filesystem::path& file, std::span<const GeneSpec> genes) {
  toml::table table;
  try {
    table = toml::parse_file(file.string());
  } catch (const toml::parse_error& error) {
    return Error{fmt::format("{}:{}: {}", file.string(), error.source().begin.line, error.description())};
  }
  const toml::table* values = table["genes"].as_table();
  if (!values) return Error{file.string() + ": no [genes] table"};
  Genome genome;
  for (const GeneSpec& gene : genes) {
    const auto value = (*values)[gene.name].value<double>();
    if (!value) return Error{fmt::format("{}: genes.{}: missing or not a number", file.string(), gene.name)};
    genome.push_back(*value);
  }
  if (values->size() != genes.size()) return Error{fmt::format("{}: [genes] holds genes the run does not have", file.string())};
  if (const std::string outside = bounds_violation(genome, genes); !outside.empty()) return Error{file.string() + ": " + outside};
  return genome;
}

std::vector<std::string> default_evaluation_command() {
  return {"{bindir}/gaitforge-trial", "--params", "{params}", "--fitness-out", "{fitness}", "--seed", "{seed}"};
}

}  // namespace gaitforge::ga
