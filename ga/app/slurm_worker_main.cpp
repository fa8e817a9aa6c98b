// gaitforge-slurm-worker: one array task of a Slurm submission. It runs its share of the
// manifest's evaluations on this node exactly as gaitforge-evolve runs them locally (same
// commands, timeout, retries, process groups) and leaves an outcome file beside each fitness file.
#include <cstdio>
#include <cstdlib>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "gaitforge/ga/local_executor.hpp"
#include "gaitforge/ga/slurm_manifest.hpp"
#include "gaitforge/ga/stop_signal.hpp"

using namespace gaitforge::ga;
using gaitforge::Status;

int main(int argc, char** argv) {
  std::string manifest_file;
  std::string index_text;
  CLI::App app{"Runs one Slurm array task's share of a gaitforge-evolve submission."};
  app.add_option("--manifest", manifest_file, "the submission's manifest (RUN_DIR/slurm/submission-NNN.toml)")->required();
  app.add_option("--index", index_text, "the array task (default: $SLURM_ARRAY_TASK_ID)");
  CLI11_PARSE(app, argc, argv);
  if (index_text.empty() && std::getenv("SLURM_ARRAY_TASK_ID")) index_text = std::getenv("SLURM_ARRAY_TASK_ID");
  char* end = nullptr;
  const unsigned long index = std::strtoul(index_text.c_str(), &end, 10);
  if (index_text.empty() || *end != '\0') {
    std::fprintf(stderr, "gaitforge-slurm-worker: --index '%s' is not an array task number\n", index_text.c_str());
    return 1;
  }
  auto manifest = load_manifest(manifest_file);
  if (!manifest) {
    fmt::print(stderr, "gaitforge-slurm-worker: {}\n", manifest.error().message());
    return 1;
  }
  const auto share = share_of(*manifest, index);
  std::printf("gaitforge-slurm-worker: task %lu of %s: %zu evaluation(s), %zu at once\n", index, manifest_file.c_str(), share.size(),
              manifest->policy.workers);
  std::fflush(stdout);

  // scancel and the job's time limit send SIGTERM: the running evaluations are killed, whole groups.
  install_stop_handlers();
  LocalExecutor executor(manifest->policy, stop_requested);
  int failures = 0;
  const bool finished = executor.run(share, [&](std::size_t task, const EvaluationOutcome& outcome) {
    if (Status s = write_outcome(outcome_file(share[task]), outcome); !s) {
      fmt::print(stderr, "gaitforge-slurm-worker: {}\n", s.error().message());
      ++failures;
    }
  });
  if (!finished) {
    // The coordinator resubmits what has no outcome; this line says why in the task's log.
    std::printf("gaitforge-slurm-worker: stopped by signal %d (scancel or the job's time limit): unfinished evaluations killed\n",
                stop_signal_number());
    return 128 + stop_signal_number();
  }
  return failures == 0 ? 0 : 1;
}
