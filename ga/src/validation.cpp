#include "gaitforge/ga/validation.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "gaitforge/ga/command_template.hpp"
#include "gaitforge/ga/fitness_file.hpp"
#include "gaitforge/ga/params_file.hpp"
#include "gaitforge/ga/rng.hpp"

namespace gaitforge::ga {
namespace {

// FNV-1a: a stable name for a params file's text, the same in every build and run.
std::string text_key(std::string_view text) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return fmt::format("{:016x}", hash);
}

toml::table trial_table(const toml::table& run_trial, const ValidationTrial& trial) {
  toml::table table = run_trial;
  table.insert_or_assign("length_s", trial.length_s);
  table.insert_or_assign("start", toml::array{trial.start_x_m, trial.start_y_m, trial.start_yaw_deg});
  return table;
}

// The figures a verdict needs from a fitness file, or why they are not there.
TrialFigures read_figures(const ValidationTrial& trial, const std::filesystem::path& folder) {
  TrialFigures figures;
  figures.trial = trial;
  figures.folder = folder;
  if (auto fitness = read_fitness_file(folder / "fitness.toml"); !fitness) {
    figures.failure = fitness.error().message();
    return figures;
  }
  toml::table table;
  try {
    table = toml::parse_file((folder / "fitness.toml").string());
  } catch (const toml::parse_error&) {
    // A bare number is a fitness file, but carries no figures.
  }
  const auto speed = table["forward_speed_m_s"].value<double>();
  const auto drift = table["heading_drift_deg"].value<double>();
  const auto drift_max = table["heading_drift_max_deg"].value<double>();
  const auto fell = table["fell"].value<bool>();
  if (!speed || !drift || !drift_max || !fell) {
    figures.failure = "the fitness file lacks forward_speed_m_s, heading_drift_deg, heading_drift_max_deg or fell";
    return figures;
  }
  figures.forward_speed_m_s = *speed;
  figures.heading_drift_deg = *drift;
  figures.heading_drift_max_deg = *drift_max;
  figures.fell = *fell;
  return figures;
}

bool passes(const TrialFigures& figures, double max_drift_deg) {
  return figures.failure.empty() && !figures.fell && std::abs(figures.heading_drift_max_deg) <= max_drift_deg;
}

}  // namespace

Expected<std::vector<ValidationTrial>> validation_trials(const ValidationSettings& settings, const toml::table& trial,
                                                         std::uint64_t seed) {
  const toml::array* start = trial["start"].as_array();
  if (!start || start->size() != 3 || !std::all_of(start->begin(), start->end(), [](const toml::node& n) { return n.is_number(); })) {
    return Error{"validation perturbs the trial's start: [trial] needs start = [x, y, yaw_deg]"};
  }
  const double x = start->get(0)->value<double>().value_or(0);
  const double y = start->get(1)->value<double>().value_or(0);
  const double yaw = start->get(2)->value<double>().value_or(0);
  Rng rng(seed);
  std::vector<ValidationTrial> trials;
  for (const double length_s : settings.lengths_s) {
    for (std::size_t i = 0; i < settings.starts; ++i) {
      const double dx = rng.uniform(-settings.position_m, settings.position_m);
      const double dy = rng.uniform(-settings.position_m, settings.position_m);
      const double dyaw = rng.uniform(-settings.yaw_deg, settings.yaw_deg);
      trials.push_back({length_s, x + dx, y + dy, yaw + dyaw});
    }
  }
  return trials;
}

Expected<std::optional<std::vector<GaitValidation>>> validate(const ValidationContext& context,
                                                              std::span<const ValidationCandidate> candidates,
                                                              std::span<const ValidationTrial> trials) {
  struct Planned {
    std::size_t gait;
    ValidationTrial trial;
    std::filesystem::path folder;
  };
  std::vector<Planned> planned;
  std::vector<EvaluationTask> tasks;
  std::map<std::filesystem::path, std::size_t> task_of_folder;  // a repeated trial runs once
  for (std::size_t g = 0; g < candidates.size(); ++g) {
    for (const ValidationTrial& trial : trials) {
      RunConfig trial_config = context.config;
      trial_config.trial = trial_table(context.config.trial, trial);
      const std::string params = params_text(trial_config, candidates[g].gait.genes);
      const std::filesystem::path folder = context.folder / text_key(params);
      planned.push_back({g, trial, folder});
      if (read_fitness_file(folder / "fitness.toml") || task_of_folder.contains(folder)) continue;
      std::error_code error;
      std::filesystem::create_directories(folder, error);
      if (error) return Error{"cannot create " + folder.string() + ": " + error.message()};
      if (Status s = write_file_atomically(folder / "params.toml", params); !s) return s.error();
      const CommandPlaceholders values{folder / "params.toml", folder / "fitness.toml", folder / "trace.csv",
                                       std::to_string(context.config.seed), folder, context.bindir};
      task_of_folder.emplace(folder, tasks.size());
      tasks.push_back({expand_command(context.config.evaluation.command, values), folder, folder / "fitness.toml",
                       folder / "log.txt"});
    }
  }
  context.message(fmt::format("validation: {} gait(s) x {} trial(s), {} to run, {} cached in {}", candidates.size(), trials.size(),
                              tasks.size(), planned.size() - tasks.size(), context.folder.string()));
  std::map<std::filesystem::path, std::string> failures;
  const bool finished = context.executor.run(tasks, [&](std::size_t task, const EvaluationOutcome& outcome) {
    if (!outcome.fitness) failures[tasks[task].workdir] = outcome.failure;
  });
  if (!finished) return std::optional<std::vector<GaitValidation>>{};

  std::vector<GaitValidation> out;
  for (const ValidationCandidate& candidate : candidates) out.push_back({candidate.gait, candidate.found_in, {}, true});
  for (const Planned& p : planned) {
    TrialFigures figures = read_figures(p.trial, p.folder);
    if (const auto failed = failures.find(p.folder); failed != failures.end()) figures.failure = failed->second;
    GaitValidation& gait = out[p.gait];
    gait.passed = gait.passed && passes(figures, context.config.validation.max_drift_deg);
    gait.trials.push_back(std::move(figures));
  }
  return std::optional<std::vector<GaitValidation>>(std::move(out));
}

std::string validation_markdown(std::span<const GaitValidation> gaits, const ValidationSettings& settings) {
  std::ostringstream out;
  std::string lengths;
  for (const double length : settings.lengths_s) lengths += (lengths.empty() ? "" : ", ") + fmt::format("{:g}", length);
  out << fmt::format("\n## Validation\n\nThe best {} distinct gaits, each over {} s from {} start(s) per length "
                     "(x and y within ±{:g} m, yaw within ±{:g}° of the run's start; the same starts for every gait). "
                     "A gait passes when it never falls and its largest heading drift stays within {:g}°. "
                     "Every trial: validation/trials.csv.\n\n",
                     gaits.size(), lengths, settings.starts, settings.position_m, settings.yaw_deg, settings.max_drift_deg);
  out << "| gait | run fitness | found in | forward speed, m/s (min … max) | largest drift, ° (worst) | falls | passes |\n"
      << "|---|---|---|---|---|---|---|\n";
  const GaitValidation* best = nullptr;
  for (std::size_t g = 0; g < gaits.size(); ++g) {
    const GaitValidation& gait = gaits[g];
    double slowest = INFINITY;
    double fastest = -INFINITY;
    double worst_drift = 0;
    std::size_t falls = 0;
    std::size_t failed = 0;
    for (const TrialFigures& trial : gait.trials) {
      if (!trial.failure.empty()) {
        ++failed;
        continue;
      }
      slowest = std::min(slowest, trial.forward_speed_m_s);
      fastest = std::max(fastest, trial.forward_speed_m_s);
      worst_drift = std::max(worst_drift, std::abs(trial.heading_drift_max_deg));
      if (trial.fell) ++falls;
    }
    const std::string speeds = failed == gait.trials.size() ? "-" : fmt::format("{:.3f} … {:.3f}", slowest, fastest);
    out << fmt::format("| {} | {:.4f} | {} | {} | {:.1f} | {} of {}{} | {} |\n", g + 1, gait.gait.fitness, gait.found_in, speeds,
                       worst_drift, falls, gait.trials.size(), failed ? fmt::format(" ({} did not run)", failed) : "",
                       gait.passed ? "yes" : "no");
    if (gait.passed && !best) best = &gait;
  }
  if (best) {
    out << fmt::format("\nbest-validated.toml: gait {} ({}, run fitness {:.4f}).\n",
                       static_cast<std::size_t>(best - gaits.data()) + 1, best->found_in, best->gait.fitness);
  } else {
    out << "\nNo gait passed every validation trial: there is no best-validated.toml.\n";
  }
  return out.str();
}

std::string validation_csv(std::span<const GaitValidation> gaits) {
  std::ostringstream out;
  out << "gait,found_in,run_fitness,length_s,start_x_m,start_y_m,start_yaw_deg,forward_speed_m_s,heading_drift_deg,"
         "heading_drift_max_deg,fell,folder,failure\n";
  for (std::size_t g = 0; g < gaits.size(); ++g) {
    for (const TrialFigures& trial : gaits[g].trials) {
      std::string failure = trial.failure;
      std::replace(failure.begin(), failure.end(), ',', ';');
      std::replace(failure.begin(), failure.end(), '\n', ' ');
      out << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{}\n", g + 1, gaits[g].found_in, gaits[g].gait.fitness,
                         trial.trial.length_s, trial.trial.start_x_m, trial.trial.start_y_m, trial.trial.start_yaw_deg,
                         trial.forward_speed_m_s, trial.heading_drift_deg, trial.heading_drift_max_deg,
                         trial.fell ? "true" : "false", trial.folder.filename().string(), failure);
    }
  }
  return out.str();
}

}  // namespace gaitforge::ga
