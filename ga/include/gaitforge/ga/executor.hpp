// Where evaluations run. The local executor runs them as child processes on this machine; a
// cluster executor would submit the same commands elsewhere. Either way an executor only runs
// commands and judges each attempt by the shared rule (judge_attempt); it never computes fitness.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gaitforge/ga/process.hpp"

namespace gaitforge::ga {

struct EvaluationTask {
  std::vector<std::string> argv;  // the expanded evaluation command
  std::filesystem::path workdir;
  std::filesystem::path fitness_file;
  std::filesystem::path log_file;  // stdout and stderr of every attempt
};

struct EvaluationOutcome {
  std::optional<double> fitness;  // none: every attempt failed
  int attempts = 0;
  std::string failure;            // why the last failed attempt failed
};

// An attempt's fitness, or why it failed: a timeout, an abnormal exit, or a missing or bad file.
Expected<double> judge_attempt(const std::optional<ExitStatus>& exit, bool timed_out, double timeout_s,
                               const std::filesystem::path& fitness_file);

class Executor {
 public:
  using DoneFn = std::function<void(std::size_t task, const EvaluationOutcome& outcome)>;
  virtual ~Executor() = default;
  // Runs each task until an attempt succeeds or `1 + retries` attempts failed, calling `done`
  // (on the calling thread) as each task finishes. Returns false when stopped early: tasks not
  // reported were abandoned, and none of their processes is left.
  virtual bool run(std::span<const EvaluationTask> tasks, const DoneFn& done) = 0;
};

}  // namespace gaitforge::ga
