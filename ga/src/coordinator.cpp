#include "gaitforge/ga/coordinator.hpp"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>
#include <tuple>

#include <fmt/format.h>

#include "gaitforge/ga/checkpoint.hpp"
#include "gaitforge/ga/command_template.hpp"
#include "gaitforge/ga/journal.hpp"
#include "gaitforge/ga/params_file.hpp"
#include "gaitforge/ga/results.hpp"
#include "gaitforge/ga/validation.hpp"

namespace gaitforge::ga {

std::string_view describe(StopReason reason) {
  switch (reason) {
    case StopReason::generations: return "generation count reached";
    case StopReason::fitness_goal: return "fitness goal reached";
    case StopReason::stall: return "best fitness stalled";
    case StopReason::wall_clock: return "wall-clock limit reached";
    case StopReason::converged: return "the optimiser asks for no more genomes (converged, or every genome scored alike)";
    case StopReason::interrupted: return "interrupted";
  }
  return "?";
}

namespace {

struct Known {
  double fitness;
  std::size_t generation;
  std::size_t individual;
  bool failed;
};

// The fitness file's other figures (speed, distance, fall ...) as "key = value" lines.
std::string trial_figures(const std::filesystem::path& fitness_file) {
  try {
    const toml::table table = toml::parse_file(fitness_file.string());
    std::ostringstream out;
    for (const auto& [key, node] : table) {
      std::ostringstream value;
      if (const auto number = node.value<double>(); number && node.is_floating_point()) {
        value << fmt::format("{:.4f}", *number);
      } else {
        node.visit([&](const auto& leaf) { value << leaf; });
      }
      out << "- " << key.str() << " = " << value.str() << "\n";
    }
    return out.str();
  } catch (const toml::parse_error&) {
    return {};
  }
}

struct Counts {
  std::size_t evaluations = 0;
  std::size_t failures = 0;
};

class Run {
 public:
  Run(const CoordinatorContext& context, Journal journal)
      : context_(context), config_(context.config), journal_(std::move(journal)) {
    for (const JournalEntry& entry : journal_.entries()) remember(entry);
  }

  Expected<RunResult> execute(CoordinatorState state);

 private:
  void remember(const JournalEntry& entry) {
    known_.insert_or_assign(entry.genes, Known{entry.fitness, entry.generation, entry.individual, entry.failed});
    Counts& counts = counts_[entry.generation];
    ++counts.evaluations;
    if (entry.failed) ++counts.failures;
  }

  double wall_s(const CoordinatorState& at_start) const {
    return at_start.wall_s + std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  }

  std::optional<StopReason> stop_reason(const CoordinatorState& state, double wall) const {
    const StopSettings& stop = config_.stop;
    if (state.next_generation >= stop.generations) return StopReason::generations;
    if (stop.fitness_goal && state.best && state.best->fitness <= *stop.fitness_goal) return StopReason::fitness_goal;
    if (stop.stall_generations > 0 && state.stall_generations >= stop.stall_generations) return StopReason::stall;
    if (stop.max_wall_s > 0 && wall >= stop.max_wall_s) return StopReason::wall_clock;
    return std::nullopt;
  }

  // What the family makes of the asked genomes; an error when the algorithm left the bounds.
  Expected<std::vector<Realised>> realise_all(std::size_t generation, const std::vector<Genome>& asked) const;
  // The fitness of every genome, evaluating those this run has not seen; nothing if stopped.
  Expected<std::optional<std::vector<double>>> evaluate(std::size_t generation, const std::vector<Realised>& genomes);
  Status record_generation(CoordinatorState& state, const std::vector<Genome>& genomes, const std::vector<double>& fitness,
                           double wall);
  Status write_results(const CoordinatorState& state) const;
  // [results] keep_best_logs: the generation's best trial again, with its monitor log and trace.
  // A failure is told, not fatal: the run goes on without that log.
  void keep_best_trial(std::size_t generation, const std::vector<Genome>& genomes, const std::vector<double>& fitness);
  // Validates the run's best distinct gaits (validation.hpp); false if stopped on the way.
  Expected<bool> validate_best() const;

  const CoordinatorContext& context_;
  const RunConfig& config_;
  Journal journal_;
  std::map<Genome, Known> known_;
  std::map<std::size_t, Counts> counts_;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
};

Expected<std::vector<Realised>> Run::realise_all(std::size_t generation, const std::vector<Genome>& asked) const {
  std::vector<Realised> out;
  std::size_t repaired = 0;
  std::size_t rejected = 0;
  std::string example;
  for (std::size_t i = 0; i < asked.size(); ++i) {
    if (const std::string outside = bounds_violation(asked[i], config_.genes); !outside.empty()) {
      return Error{fmt::format("{} asked for a genome outside the bounds (generation {}, individual {}): {}",
                               context_.algorithm.name(), generation, i, outside)};
    }
    out.push_back(config_.family ? realise(*config_.family, asked[i]) : Realised{asked[i], Verdict::kept, {}});
    if (out.back().verdict == Verdict::repaired) ++repaired;
    if (out.back().verdict == Verdict::rejected) ++rejected;
    if (example.empty()) example = out.back().note;
  }
  if (repaired + rejected > 0) {
    context_.progress.message(fmt::format("gen {}: {} of {} genomes broke a limit of family {}: {} repaired, {} rejected (e.g. {})",
                                          generation, repaired + rejected, asked.size(), config_.family->name, repaired,
                                          rejected, example));
  }
  return out;
}

Expected<std::optional<std::vector<double>>> Run::evaluate(std::size_t generation, const std::vector<Realised>& realised) {
  std::vector<Genome> genomes;
  for (const Realised& r : realised) genomes.push_back(r.genome);
  std::vector<double> fitness(genomes.size(), 0.0);
  std::vector<EvaluationTask> tasks;
  std::vector<std::vector<std::size_t>> sharing;  // the individuals each task scores
  std::vector<std::size_t> first_individual;
  std::map<Genome, std::size_t> task_of;
  for (std::size_t i = 0; i < genomes.size(); ++i) {
    if (const auto known = known_.find(genomes[i]); known != known_.end()) {
      fitness[i] = known->second.fitness;
      continue;
    }
    if (const auto task = task_of.find(genomes[i]); task != task_of.end()) {
      sharing[task->second].push_back(i);
      continue;
    }
    if (realised[i].verdict == Verdict::rejected) {
      const JournalEntry entry{generation, i, genomes[i], config_.evaluation.penalty, 0, true,
                               "rejected by the family's limits: " + realised[i].note};
      if (Status s = journal_.append(entry); !s) return s.error();
      remember(entry);
      fitness[i] = entry.fitness;
      continue;
    }
    const std::filesystem::path dir = context_.folder.individual_dir(generation, i);
    std::error_code error;
    std::filesystem::create_directories(dir, error);
    if (error) return Error{"cannot create " + dir.string() + ": " + error.message()};
    if (Status s = write_file_atomically(dir / "params.toml", params_text(config_, genomes[i], realised[i].verdict == Verdict::repaired
                                                                                      ? "repaired: " + realised[i].note
                                                                                      : std::string())); !s) {
      return s.error();
    }
    const CommandPlaceholders values{dir / "params.toml", dir / "fitness.toml", dir / "trace.csv",
                                     std::to_string(config_.seed), dir, context_.bindir};
    task_of.emplace(genomes[i], tasks.size());
    tasks.push_back({expand_command(config_.evaluation.command, values), dir, dir / "fitness.toml", dir / "log.txt"});
    sharing.push_back({i});
    first_individual.push_back(i);
  }

  context_.progress.generation_started(generation, tasks.size());
  std::optional<Error> failure;
  const bool finished = context_.executor.run(tasks, [&](std::size_t task, const EvaluationOutcome& outcome) {
    const std::size_t individual = first_individual[task];
    const double value = outcome.fitness.value_or(config_.evaluation.penalty);
    const JournalEntry entry{generation, individual, genomes[individual], value, outcome.attempts,
                             !outcome.fitness, outcome.failure};
    if (Status s = journal_.append(entry); !s && !failure) failure = s.error();
    remember(entry);
    for (std::size_t member : sharing[task]) fitness[member] = value;

    toml::table result{{"fitness", value}, {"attempts", outcome.attempts}, {"status", outcome.fitness ? "ok" : "failed"}};
    if (!outcome.fitness) result.insert("reason", outcome.failure);
    std::ostringstream text;
    text << result << "\n";
    (void)write_file_atomically(tasks[task].workdir / "result.toml", text.str());
    if (!outcome.fitness) {
      context_.progress.message(fmt::format("gen {} ind {:03}: failed {} time(s), last: {}; scored {}", generation, individual,
                                            outcome.attempts, outcome.failure, value));
    }
    context_.progress.evaluation_finished();
  });
  if (failure) return *failure;
  if (!finished) return std::optional<std::vector<double>>{};
  return std::optional<std::vector<double>>(std::move(fitness));
}

Status Run::record_generation(CoordinatorState& state, const std::vector<Genome>& genomes, const std::vector<double>& fitness,
                              double wall) {
  const std::size_t generation = state.next_generation;
  const auto best = std::min_element(fitness.begin(), fitness.end());
  const Genome& best_genome = genomes[static_cast<std::size_t>(best - fitness.begin())];
  GenerationStats stats;
  stats.generation = generation;
  stats.best = *best;
  stats.worst = *std::max_element(fitness.begin(), fitness.end());
  stats.mean = std::accumulate(fitness.begin(), fitness.end(), 0.0) / static_cast<double>(fitness.size());
  stats.evaluations = counts_[generation].evaluations;
  stats.failures = counts_[generation].failures;
  stats.wall_s = wall;

  if (!state.best || *best < state.best->fitness - config_.stop.stall_tolerance) {
    state.stall_generations = 0;
  } else {
    ++state.stall_generations;
  }
  if (!state.best || *best < state.best->fitness) state.best = Individual{best_genome, *best};
  state.next_generation = generation + 1;
  state.wall_s = wall;

  {
    std::ofstream csv(context_.folder.generations(), std::ios::app);
    csv << generations_row(stats, best_genome);
    if (!csv) return Error{"cannot append to " + context_.folder.generations().string()};
  }
  if (Status s = save_checkpoint(context_.folder.checkpoint(), {state, context_.algorithm.save_state()}); !s) return s;
  context_.progress.generation_finished(stats);
  return success();
}

void Run::keep_best_trial(std::size_t generation, const std::vector<Genome>& genomes, const std::vector<double>& fitness) {
  const RunFolder& folder = context_.folder;
  if (std::filesystem::exists(folder.best_monitor_log(generation))) return;  // kept before a resume
  const auto best = static_cast<std::size_t>(std::min_element(fitness.begin(), fitness.end()) - fitness.begin());
  const auto known = known_.find(genomes[best]);
  if (known == known_.end() || known->second.failed) {
    context_.progress.message(fmt::format("gen {}: its best trial failed; no log kept", generation));
    return;
  }
  // Where the genome was evaluated: this generation or, for an elite, an earlier one.
  const std::filesystem::path params = folder.individual_dir(known->second.generation, known->second.individual) / "params.toml";
  const std::filesystem::path dir = folder.generation_dir(generation);
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  const CommandPlaceholders values{params, folder.best_fitness(generation), folder.best_trace(generation),
                                   std::to_string(config_.seed), dir, context_.bindir};
  std::vector<std::string> argv = expand_command(config_.evaluation.command, values);
  argv.insert(argv.end(), {"--monitor-log", folder.best_monitor_log(generation).string()});
  if (!uses_placeholder(config_.evaluation.command, "trace")) {
    argv.insert(argv.end(), {"--trace-out", folder.best_trace(generation).string()});
  }
  const EvaluationTask task{std::move(argv), dir, folder.best_fitness(generation), dir / "best.log.txt"};
  std::optional<EvaluationOutcome> rerun;
  context_.executor.run(std::span(&task, 1), [&](std::size_t, const EvaluationOutcome& outcome) { rerun = outcome; });
  if (!rerun) return;  // stopped
  if (!rerun->fitness) {
    context_.progress.message(fmt::format("gen {}: re-running its best trial for the log failed: {} (see {})", generation,
                                          rerun->failure, task.log_file.string()));
  } else if (*rerun->fitness != fitness[best]) {
    context_.progress.message(fmt::format("gen {}: its best trial scored {} again, {} in the run: not deterministic?",
                                          generation, *rerun->fitness, fitness[best]));
  }
}

Status Run::write_results(const CoordinatorState& state) const {
  if (!state.best) return success();
  const std::string gait = fmt::format("# The best individual of this run: fitness {}.\n# Replay: gaitforge-agent --params best.toml\n",
                                       state.best->fitness) +
                           params_text(config_, state.best->genes);
  if (Status s = write_file_atomically(context_.folder.best_gait(), gait); !s) return s;
  std::string table = best_table_markdown(config_.genes, *state.best, config_.row_labels);
  if (const auto known = known_.find(state.best->genes); known != known_.end()) {
    const std::filesystem::path dir = context_.folder.individual_dir(known->second.generation, known->second.individual);
    const std::string figures = trial_figures(dir / "fitness.toml");
    if (!figures.empty()) table += fmt::format("\nEvaluated in {}:\n{}", std::filesystem::relative(dir, context_.folder.root).string(), figures);
  }
  return write_file_atomically(context_.folder.best_table(), table);
}

Expected<bool> Run::validate_best() const {
  std::vector<std::pair<const Genome*, const Known*>> evaluated;
  for (const auto& [genes, known] : known_) {
    if (!known.failed) evaluated.emplace_back(&genes, &known);
  }
  std::sort(evaluated.begin(), evaluated.end(), [](const auto& a, const auto& b) {
    return std::tie(a.second->fitness, a.second->generation, a.second->individual) <
           std::tie(b.second->fitness, b.second->generation, b.second->individual);
  });
  // Genomes that differ only in genes without effect (an amplitude's phase at amplitude 0) score
  // the same to the last bit: one of them stands for all.
  evaluated.erase(std::unique(evaluated.begin(), evaluated.end(),
                              [](const auto& a, const auto& b) { return a.second->fitness == b.second->fitness; }),
                  evaluated.end());
  evaluated.resize(std::min(evaluated.size(), config_.validation.gaits));
  std::vector<ValidationCandidate> candidates;
  for (const auto& [genes, known] : evaluated) {
    const std::filesystem::path dir = context_.folder.individual_dir(known->generation, known->individual);
    candidates.push_back({Individual{*genes, known->fitness}, std::filesystem::relative(dir, context_.folder.root).string()});
  }
  auto trials = validation_trials(config_.validation, config_.trial, config_.seed);
  if (!trials) return trials.error();
  const ValidationContext validation{config_, context_.folder.validation(), context_.bindir, context_.executor,
                                     [this](const std::string& line) { context_.progress.message(line); }};
  auto gaits = validate(validation, candidates, *trials);
  if (!gaits) return gaits.error();
  if (!*gaits) return false;
  if (Status s = write_file_atomically(context_.folder.validation() / "trials.csv", validation_csv(**gaits)); !s) return s.error();
  const auto passed = std::find_if((*gaits)->begin(), (*gaits)->end(), [](const GaitValidation& g) { return g.passed; });
  if (passed != (*gaits)->end()) {
    const std::string gait = fmt::format("# The best gait of this run that passed every validation trial (best.md): {}, fitness {}.\n"
                                         "# Replay: gaitforge-agent --params best-validated.toml\n",
                                         passed->found_in, passed->gait.fitness) +
                             params_text(config_, passed->gait.genes);
    if (Status s = write_file_atomically(context_.folder.best_validated_gait(), gait); !s) return s.error();
  } else {
    std::error_code ignored;
    std::filesystem::remove(context_.folder.best_validated_gait(), ignored);  // from an earlier validation of this run
  }
  std::ifstream table_file(context_.folder.best_table());
  std::ostringstream table;
  table << table_file.rdbuf();
  table << validation_markdown(**gaits, config_.validation);
  if (Status s = write_file_atomically(context_.folder.best_table(), table.str()); !s) return s.error();
  return true;
}

Expected<RunResult> Run::execute(CoordinatorState state) {
  const CoordinatorState at_start = state;
  if (Status s = truncate_generations(context_.folder.generations(), state.next_generation); !s) return s.error();
  for (;;) {
    std::optional<StopReason> reason = stop_reason(state, wall_s(at_start));
    if (!reason && context_.stop_requested()) reason = StopReason::interrupted;
    std::vector<Genome> asked;
    if (!reason) {
      asked = context_.algorithm.ask();
      if (asked.empty()) reason = StopReason::converged;
    }
    if (!reason) {
      auto realised = realise_all(state.next_generation, asked);
      if (!realised) return realised.error();
      auto fitness = evaluate(state.next_generation, *realised);
      if (!fitness) return fitness.error();
      std::vector<Genome> genomes;
      for (const Realised& r : *realised) genomes.push_back(r.genome);
      if (!*fitness) {
        reason = StopReason::interrupted;
      } else {
        context_.algorithm.tell(**fitness);
        // Before the checkpoint: a run killed meanwhile redoes the generation (its trials cached).
        if (config_.keep_best_logs) keep_best_trial(state.next_generation, genomes, **fitness);
        if (Status s = record_generation(state, genomes, **fitness, wall_s(at_start)); !s) return s.error();
        continue;
      }
    }
    if (Status s = write_results(state); !s) return s.error();
    if (*reason != StopReason::interrupted && config_.validation.gaits > 0) {
      auto validated = validate_best();
      if (!validated) return validated.error();
      if (!*validated) reason = StopReason::interrupted;
    }
    RunResult result{*reason, state.best.value_or(Individual{}), state.next_generation};
    return result;
  }
}

}  // namespace

Expected<RunResult> evolve(const CoordinatorContext& context) {
  auto journal = Journal::open(context.folder.journal(), context.config.genes);
  if (!journal) return journal.error();
  auto checkpoint = load_checkpoint(context.folder.checkpoint());
  if (!checkpoint) return checkpoint.error();
  CoordinatorState state;
  if (*checkpoint) {
    if (Status s = context.algorithm.restore_state((*checkpoint)->algorithm); !s) {
      return Error{fmt::format("{}: {}", context.folder.checkpoint().string(), s.error().message())};
    }
    state = (*checkpoint)->state;
  }
  Run run(context, std::move(*journal));
  return run.execute(state);
}

}  // namespace gaitforge::ga
