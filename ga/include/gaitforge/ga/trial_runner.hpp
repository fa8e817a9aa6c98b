// One evaluation as one command (gaitforge-trial): a sync-mode server on free ports, the agent
// against it, the server stopped by PID afterwards; or, with a worker key, the worker's kept
// server (kept_server.hpp) reset to a fresh server's state for the trial.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>

#include "gaitforge/error/expected.hpp"

namespace gaitforge::ga {

struct TrialRequest {
  std::filesystem::path params;
  std::filesystem::path fitness_out;
  std::filesystem::path trace_out;  // empty: no trace
  std::filesystem::path monitor_log;  // empty: none; else the server's --monitor-log
  std::uint64_t seed = 1;
  std::string worker_key;           // empty: a server of its own; else the worker's kept server
  std::filesystem::path server;     // gaitforge-server
  // The server sends its monitor client only the ground truth (--ground-truth-monitor, which a
  // gaitforge-server of this build knows); a --monitor-log still holds the full scene.
  bool ground_truth_monitor = false;
  std::filesystem::path agent;      // gaitforge-agent
  int robot_type = 0;               // the agent's --type (heterogeneous NAO 0-4)
  double startup_timeout_s = 20;    // until the server prints its ports
  double timeout_s = 300;           // until the agent has finished
};

// Succeeds when the agent exited 0 and left the fitness file. No child outlives the call but a
// kept server, which ends itself once idle. A trial that fails on a kept server has that server
// killed and runs once more on a fresh one.
Status run_trial(const TrialRequest& request, const std::function<bool()>& stop_requested);

}  // namespace gaitforge::ga
