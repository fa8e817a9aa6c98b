// gaitforge-evolve: batch evolution of a gait through the file loop (ga/README.md).
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <thread>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "gaitforge/ga/algorithm_factory.hpp"
#include "gaitforge/ga/command_template.hpp"
#include "gaitforge/ga/config.hpp"
#include "gaitforge/ga/coordinator.hpp"
#include "gaitforge/ga/executor_factory.hpp"
#include "gaitforge/ga/operators.hpp"
#include "gaitforge/ga/params_file.hpp"
#include "gaitforge/ga/program_copies.hpp"
#include "gaitforge/ga/stop_signal.hpp"
#include "gaitforge/paths/installed_files.hpp"

namespace {

using namespace gaitforge::ga;
using gaitforge::Error;
using gaitforge::Status;

struct Options {
  std::string config;
  std::string out;
  std::string resume;
  std::size_t workers = 0;
  std::string executor = "local";
  RunOverrides overrides;
  std::vector<std::string> initial_files;
  std::string family;  // --family FILE: the run's gait family instead of the config's genes
};

// A new run folder: the config as given, its family and the overrides beside it.
Status create_run_folder(const Options& options, const RunConfig& config, const RunFolder& folder) {
  std::error_code error;
  if (std::filesystem::exists(folder.root / "config.toml")) {
    return Error{folder.root.string() + " already holds a run; continue it with --resume " + folder.root.string()};
  }
  std::filesystem::create_directories(folder.root, error);
  if (error) return Error{"cannot create " + folder.root.string() + ": " + error.message()};
  std::filesystem::copy_file(options.config, folder.config(), error);
  if (error) return Error{"cannot copy " + options.config + ": " + error.message()};
  if (config.family) {
    std::filesystem::copy_file(config.family_file, folder.family(), error);
    if (error) return Error{"cannot copy " + config.family_file.string() + ": " + error.message()};
  }
  if (const auto lay_down = config.fitness["lay_down"].value<std::string>()) {
    std::filesystem::copy_file(*lay_down, folder.lay_down(), error);
    if (error) return Error{"cannot copy the lay-down motion " + *lay_down + ": " + error.message()};
  }
  return write_file_atomically(folder.overrides(), overrides_to_toml(options.overrides));
}

int fail(std::string_view message) {
  fmt::print(stderr, "gaitforge-evolve: {}\n", message);
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app{"Evolves a gait with the paper's GA through the file loop (params file in, fitness file out)."};
  auto* config = app.add_option("--config", options.config, "run configuration (configs/ga/paper.toml; also found in the installed share/gaitforge)");
  auto* out = app.add_option("--out", options.out, "run folder to create");
  auto* resume = app.add_option("--resume", options.resume, "continue the run in this folder");
  app.add_option("--workers", options.workers, "evaluations at once (default: [evaluation] workers, else one per core)");
  app.add_option("--executor", options.executor, "where evaluations run: local (default) or slurm (settings in [slurm])")
      ->check(CLI::IsMember({"local", "slurm"}));
  auto* seed = app.add_option("--seed", options.overrides.seed, "GA and simulator seed");
  auto* population = app.add_option("--population", options.overrides.population, "population size");
  auto* generations = app.add_option("--generations", options.overrides.generations, "generations to run (the initial one included)");
  auto* trial = app.add_option("--trial", options.overrides.trial_length_s, "trial length_s in seconds");
  auto* algorithm_flag = app.add_option("--algorithm", options.overrides.algorithm, "optimiser ([ga] algorithm): " + algorithm_name_list())
                             ->check(CLI::IsMember(std::vector<std::string>(algorithm_names().begin(), algorithm_names().end())));
  auto* sigma0 = app.add_option("--sigma0", options.overrides.sigma0, "cmaes, xnes: initial step as a share of each gene's range ([ga] sigma0)");
  auto* initial = app.add_option("--initial", options.initial_files,
                                 "params or gait file whose genes join the initial population (repeatable)");
  auto* family = app.add_option("--family", options.family,
                                "gait family file (configs/families/*.toml) whose genes and bounds the run evolves, "
                                "instead of the config's family or [genes]");
  config->needs(out);
  out->needs(config);
  resume->excludes(config)->excludes(out)->excludes(seed)->excludes(population)->excludes(generations)->excludes(trial)->excludes(algorithm_flag)->excludes(initial)->excludes(sigma0)->excludes(family);
  CLI11_PARSE(app, argc, argv);
  if (options.resume.empty() && options.config.empty()) return fail("give --config FILE --out RUN_DIR, or --resume RUN_DIR");
  if (!options.config.empty()) options.config = gaitforge::paths::find_data_file(options.config).string();
  if (!options.family.empty()) options.family = std::filesystem::absolute(gaitforge::paths::find_data_file(options.family)).string();

  const bool resuming = !options.resume.empty();
  // Absolute, because every evaluation runs inside its own folder.
  const RunFolder folder{std::filesystem::absolute(resuming ? options.resume : options.out)};
  if (resuming) {
    if (!std::filesystem::exists(folder.config())) return fail(folder.root.string() + " holds no run (no config.toml)");
    auto stored = load_overrides(folder.overrides());
    if (!stored) return fail(stored.error().message());
    options.overrides = *stored;
  } else {
    // Read the config before creating anything, so a bad file leaves no folder behind.
    auto checked = load_run_config(options.config, options.family.empty() ? std::nullopt
                                                                          : std::optional<std::filesystem::path>(options.family));
    if (!checked) return fail(checked.error().message());
    for (const std::string& file : options.initial_files) {
      auto genome = read_genome(file, checked->genes);
      if (!genome) return fail(fmt::format("--initial: {}", genome.error().message()));
      options.overrides.initial.push_back(std::move(*genome));
    }
    if (Status s = create_run_folder(options, *checked, folder); !s) return fail(s.error().message());
  }
  const bool own_family = std::filesystem::exists(folder.family());
  auto run_config = load_run_config(folder.config(), own_family ? std::optional(folder.family()) : std::nullopt);
  if (!run_config) return fail(run_config.error().message());
  if (std::filesystem::exists(folder.lay_down())) run_config->fitness.insert_or_assign("lay_down", folder.lay_down().string());
  if (Status s = apply_overrides(*run_config, options.overrides); !s) return fail(s.error().message());

  // Evaluations run inside their own folders: a relative program path means from here.
  std::string& program = run_config->evaluation.command.front();
  if (program.find('/') != std::string::npos && program.front() != '{' && std::filesystem::path(program).is_relative()) {
    program = std::filesystem::absolute(program).string();
  }
  const RunConfig& cfg = *run_config;
  const GenerationPlan plan = plan_generation(cfg.ga.population, cfg.ga.elite_count, cfg.ga.crossover_fraction);
  const bool paper_ga = cfg.algorithm == "paper-ga";
  if (paper_ga && plan.elites < cfg.ga.elite_count) {
    std::fprintf(stderr, "gaitforge-evolve: warning: elite_count %zu needs a larger population; using %zu elites\n",
                 cfg.ga.elite_count, plan.elites);
  }
  std::size_t workers = options.workers ? options.workers : cfg.evaluation.workers;
  if (workers == 0) workers = std::max(1u, std::thread::hardware_concurrency());

  auto algorithm = make_algorithm(cfg);
  if (!algorithm) return fail(algorithm.error().message());
  install_stop_handlers();
  Progress progress(stdout, ::isatty(STDOUT_FILENO) != 0, cfg.stop.generations);
  const ExecutorChoice choice{options.executor, workers};
  // Evaluations run the copies taken here, so rebuilding the originals mid-run breaks none;
  // a command without {bindir} on the local executor runs none of them and needs no copies.
  std::filesystem::path bindir = gaitforge::paths::own_executable_dir();
  if (uses_placeholder(cfg.evaluation.command, "bindir") || choice.name == "slurm") {
    auto copies = copy_programs(bindir, folder.programs());
    if (!copies) return fail(copies.error().message());
    bindir = copies->bindir;
    progress.message(copies->description);
  }
  auto executor = make_executor(choice, cfg, folder, bindir, stop_requested,
                                [&progress](const std::string& line) { progress.message(line); });
  if (!executor) return fail(executor.error().message());
  const std::string operators =
      paper_ga ? fmt::format(" ({} elites, {} crossover, {} mutation)", plan.elites, plan.crossover, plan.mutation) : "";
  progress.message(fmt::format("{} {}: {}, {}{} genes, population {}{}, {} generations, seed {}, {}",
                               resuming ? "resuming" : "run", folder.root.string(), cfg.algorithm,
                               cfg.family ? "family " + cfg.family->name + ", " : std::string(), cfg.genes.size(),
                               cfg.ga.population, operators, cfg.stop.generations, cfg.seed,
                               describe_executor(choice, cfg)));

  const CoordinatorContext context{cfg, folder, **algorithm, **executor, progress, stop_requested, bindir};
  auto result = evolve(context);
  if (!result) return fail(result.error().message());

  std::printf("stopped: %s after %zu generations\n", std::string(describe(result->reason)).c_str(), result->generations);
  if (std::ifstream table{folder.best_table()}) std::cout << "\n" << table.rdbuf() << "\n";
  std::printf("gait file: %s\nplot: /usr/bin/python3 %s %s\n", folder.best_gait().c_str(),
              gaitforge::paths::find_data_file("tools/plot_fitness.py").c_str(), folder.root.c_str());
  if (result->reason == StopReason::interrupted) {
    std::printf("continue with: gaitforge-evolve --resume %s\n", folder.root.c_str());
    return 128 + stop_signal_number();
  }
  return 0;
}
