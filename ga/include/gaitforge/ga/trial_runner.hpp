// One evaluation as one command (gaitforge-trial): a sync-mode server on free ports, the agent
// against it, the server stopped by PID afterwards.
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
  std::filesystem::path server;     // gaitforge-server
  std::filesystem::path agent;      // gaitforge-agent
  double startup_timeout_s = 20;    // until the server prints its ports
  double timeout_s = 300;           // until the agent has finished
};

// Succeeds when the agent exited 0 and left the fitness file; no child outlives the call.
Status run_trial(const TrialRequest& request, const std::function<bool()>& stop_requested);

}  // namespace gaitforge::ga
