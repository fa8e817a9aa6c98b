// gaitforge-trial: one evaluation as one command (ARCHITECTURE.md "One evaluation is one command").
#include <cstdio>
#include <cstdlib>

#include <CLI/CLI.hpp>

#include "gaitforge/ga/stop_signal.hpp"
#include "gaitforge/ga/trial_runner.hpp"
#include "gaitforge/paths/installed_files.hpp"

int main(int argc, char** argv) {
  using namespace gaitforge::ga;
  using gaitforge::Status;
  TrialRequest request;
  const std::filesystem::path here = gaitforge::paths::own_executable_dir();
  request.server = here / "gaitforge-server";
  request.agent = here / "gaitforge-agent";
  std::string params, fitness, trace, monitor_log, server, agent;

  CLI::App app{"Runs one trial: a sync-mode gaitforge-server on free ports and gaitforge-agent against it."};
  app.add_option("--params", params, "params file ([genes] and [trial])")->required();
  app.add_option("--fitness-out", fitness, "fitness file the agent writes")->required();
  app.add_option("--trace-out", trace, "trace file the agent writes");
  app.add_option("--monitor-log", monitor_log, "the server records the trial's monitor stream to FILE");
  app.add_option("--seed", request.seed, "simulator seed");
  app.add_option("--server", server, "server program (default: gaitforge-server beside this program)");
  app.add_option("--agent", agent, "agent program (default: gaitforge-agent beside this program)");
  app.add_option("--robot-type", request.robot_type, "heterogeneous NAO type 0-4 of the agent (its --type)")
      ->capture_default_str()
      ->check(CLI::Range(0, 4));
  std::string worker;
  app.add_option("--worker", worker,
                 "run on this worker's kept server, reset to a fresh server's state for the trial "
                 "(default: $GAITFORGE_WORKER with the default server; none: a server of its own)");
  bool fresh_server = false;
  app.add_flag("--fresh-server", fresh_server, "a server of its own for this trial, whatever the worker");
  app.add_option("--timeout", request.timeout_s, "seconds the agent may take")->check(CLI::PositiveNumber);
  app.add_option("--startup-timeout", request.startup_timeout_s, "seconds until the server prints its ports")
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  request.params = params;
  request.fitness_out = fitness;
  request.trace_out = trace;
  request.monitor_log = monitor_log;
  if (!server.empty()) request.server = server;
  // Our server sends the agent's monitor client just its ground truth; another need not know how.
  request.ground_truth_monitor = server.empty();
  // The local executor names each of its workers in the environment: one kept server each, when
  // the server is ours (another --server need not know --trials-on-stdin).
  const char* worker_from_environment = std::getenv("GAITFORGE_WORKER");
  if (!worker.empty()) request.worker_key = worker;
  else if (server.empty() && worker_from_environment != nullptr) request.worker_key = worker_from_environment;
  if (fresh_server) request.worker_key.clear();
  if (!agent.empty()) request.agent = agent;

  install_stop_handlers();
  const Status result = run_trial(request, stop_requested);
  if (!result) {
    const std::string_view message = result.error().message();
    std::fprintf(stderr, "gaitforge-trial: %.*s\n", static_cast<int>(message.size()), message.data());
    return 1;
  }
  return 0;
}
