// The Slurm commands the coordinator runs: sbatch to submit an array job, squeue to see its
// tasks, scancel to withdraw them. Their stderr goes to a log file in the run folder.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gaitforge/error/expected.hpp"

namespace gaitforge::ga {

// A task of an array job that still holds or will hold a node: pending, running, completing...
bool slurm_state_active(std::string_view state);

// One line of `squeue --format=%i|%T`: "123_4|RUNNING" gives {4, "RUNNING"} for job "123".
struct ArrayTaskState {
  std::string job;
  std::size_t index = 0;
  std::string state;
};
std::optional<ArrayTaskState> parse_squeue_line(std::string_view line);

// How a task ended, from the line slurmstepd writes into its output when it kills the job
// ("*** JOB 12 ON node CANCELLED AT <time> DUE TO TIME LIMIT ***"): "TIMEOUT" or "CANCELLED".
// For a task squeue has already forgotten (and sacct, without a database, never knew).
std::optional<std::string> end_state_in_task_log(std::string_view log);

class SlurmQueue {
 public:
  explicit SlurmQueue(std::filesystem::path command_log) : command_log_(std::move(command_log)) {}

  // sbatch --parsable ARGS: the job id.
  Expected<std::string> submit(const std::vector<std::string>& arguments) const;
  // sbatch --test-only ARGS: whether the cluster would take the job (partition, limits, options).
  Status check(const std::vector<std::string>& arguments) const;
  // The state of every task of `jobs` that squeue still knows (a finished job is forgotten
  // after the cluster's MinJobAge).
  Expected<std::vector<ArrayTaskState>> tasks(const std::vector<std::string>& jobs) const;
  // scancel JOBS; a job already gone is no error.
  Status cancel(const std::vector<std::string>& jobs) const;

 private:
  struct Output {
    int code;
    std::string text;
  };
  Expected<Output> run(std::vector<std::string> argv) const;
  std::filesystem::path command_log_;
};

}  // namespace gaitforge::ga
