// Throughput of the GA and its file loop: one GA generation in process, the loop's own cost per
// evaluation (a trivial evaluator), and real trials (gaitforge-trial with the in-repo server and
// agent, the paper config's 10 s trial) with 1 and 2 workers. Results go to docs/PERFORMANCE.md.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "gaitforge/ga/config.hpp"
#include "gaitforge/ga/local_executor.hpp"
#include "gaitforge/ga/paper_ga.hpp"
#include "gaitforge/ga/params_file.hpp"
#include "test_support.hpp"

namespace gaitforge::ga {
namespace {

const std::string kBin = GAITFORGE_BIN_DIR;

RunConfig paper_config() {
  auto config = load_run_config(std::string(GAITFORGE_SOURCE_DIR) + "/configs/ga/paper.toml");
  if (!config) throw std::runtime_error(std::string(config.error().message()));
  return *config;
}

void BM_PaperGaGeneration(benchmark::State& state) {
  const RunConfig config = paper_config();
  PaperGa ga(config.ga, config.genes, 1);
  std::vector<double> fitness(config.ga.population);
  for (std::size_t i = 0; i < fitness.size(); ++i) fitness[i] = static_cast<double>((i * 37) % 101);
  for (auto _ : state) {
    benchmark::DoNotOptimize(ga.ask());
    ga.tell(fitness);
  }
}
BENCHMARK(BM_PaperGaGeneration);

// `count` tasks of `argv` (with {params} {fitness} replaced) over the genome of every task.
std::vector<EvaluationTask> tasks_for(const test::TempDir& dir, const RunConfig& config, const std::vector<Genome>& genomes,
                                      const std::function<std::vector<std::string>(const std::filesystem::path&)>& argv) {
  std::vector<EvaluationTask> tasks;
  for (std::size_t i = 0; i < genomes.size(); ++i) {
    const std::filesystem::path work = dir.path() / ("ind-" + std::to_string(i));
    std::filesystem::create_directories(work);
    (void)write_file_atomically(work / "params.toml", params_text(config, genomes[i]));
    tasks.push_back({argv(work), work, work / "fitness.toml", work / "log.txt"});
  }
  return tasks;
}

void run_batches(benchmark::State& state, const std::vector<EvaluationTask>& tasks, std::size_t workers) {
  LocalExecutor executor({workers, 600, 0}, [] { return false; });
  std::size_t failed = 0;
  for (auto _ : state) {
    executor.run(tasks, [&](std::size_t, const EvaluationOutcome& outcome) { failed += !outcome.fitness; });
  }
  state.counters["evaluations"] =
      benchmark::Counter(static_cast<double>(tasks.size()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["failed"] = static_cast<double>(failed);
}

void BM_FileLoopOverhead(benchmark::State& state) {
  const RunConfig config = paper_config();
  test::TempDir dir;
  const std::vector<Genome> genomes(20, Genome(config.genes.size(), 0.0));
  const auto tasks = tasks_for(dir, config, genomes, [](const std::filesystem::path& work) {
    return std::vector<std::string>{"/bin/sh", "-c", "echo 'fitness = 1.0' > " + (work / "fitness.toml").string()};
  });
  run_batches(state, tasks, static_cast<std::size_t>(state.range(0)));
}
BENCHMARK(BM_FileLoopOverhead)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

bool real_programs_built(benchmark::State& state) {
  if (std::filesystem::exists(kBin + "/gaitforge-server") && std::filesystem::exists(kBin + "/gaitforge-agent")) return true;
  state.SkipWithError("gaitforge-server or gaitforge-agent not built");
  return false;
}

std::vector<std::string> trial_command(const std::filesystem::path& work) {
  return {kBin + "/gaitforge-trial", "--params", (work / "params.toml").string(), "--fitness-out",
          (work / "fitness.toml").string(), "--seed", "1"};
}

// A genome that stands through the whole trial (no oscillation, a slight crouch): the slowest case.
Genome standing(const RunConfig& config) {
  Genome genome;
  for (const GeneSpec& gene : config.genes) {
    double value = 0;
    if (gene.name == "T") value = gene.low;
    else if (gene.name == "C1") value = -90;  // arms down
    else if (gene.name == "C3") value = 20;
    else if (gene.name == "C4") value = -40;
    else if (gene.name == "C5") value = 20;
    genome.push_back(std::clamp(value, gene.low, gene.high));
  }
  return genome;
}

void BM_RealTrials(benchmark::State& state) {
  if (!real_programs_built(state)) return;
  const RunConfig config = paper_config();
  test::TempDir dir;
  const std::size_t workers = static_cast<std::size_t>(state.range(0));
  const std::vector<Genome> genomes(4 * workers, standing(config));
  const auto tasks = tasks_for(dir, config, genomes, trial_command);
  run_batches(state, tasks, workers);
}
BENCHMARK(BM_RealTrials)->Arg(1)->Arg(2)->UseRealTime()->Iterations(3)->Unit(benchmark::kSecond);

// Random genomes of the paper's bounds, as in an initial population: most fall and end early.
void BM_RealTrialsRandomGenomes(benchmark::State& state) {
  if (!real_programs_built(state)) return;
  const RunConfig config = paper_config();
  test::TempDir dir;
  const std::size_t workers = static_cast<std::size_t>(state.range(0));
  PaperGa ga(config.ga, config.genes, 1);
  std::vector<Genome> genomes = ga.ask();
  genomes.resize(8 * workers);
  const auto tasks = tasks_for(dir, config, genomes, trial_command);
  run_batches(state, tasks, workers);
}
BENCHMARK(BM_RealTrialsRandomGenomes)->Arg(1)->Arg(2)->UseRealTime()->Iterations(2)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace gaitforge::ga

BENCHMARK_MAIN();
