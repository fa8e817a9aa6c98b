// Runs a batch of evaluations on a Slurm cluster: one `sbatch --array` job per batch, each array
// task running gaitforge-slurm-worker over its share (the same commands, timeout and retries as
// the local executor, on the node). The coordinator side polls the outcome files in the run
// folder and squeue; a task that ends without its outcomes (failed, cancelled, timed out, node
// lost) is resubmitted once, then its evaluations score the penalty. A stop cancels every job.
#pragma once

#include <functional>
#include <memory>

#include "gaitforge/ga/executor.hpp"
#include "gaitforge/ga/local_executor.hpp"
#include "gaitforge/ga/slurm_queue.hpp"
#include "gaitforge/ga/slurm_settings.hpp"

namespace gaitforge::ga {

// Cancels the jobs a coordinator of this run folder submitted (RUN_DIR/slurm/jobs.txt) that are
// still queued or running, and waits until they are gone: a coordinator killed with -9 cannot,
// and two must never write one folder. Nothing to do for a run that never used Slurm.
void cancel_jobs_left_in(const std::filesystem::path& run_root, const std::function<void(const std::string&)>& tell);

class SlurmExecutor final : public Executor {
 public:
  // Cancels what an earlier coordinator left (cancel_jobs_left_in), then checks the settings
  // with `sbatch --test-only`.
  static Expected<std::unique_ptr<SlurmExecutor>> create(SlurmSettings settings, LocalExecutorSettings policy,
                                                         std::filesystem::path run_root, std::filesystem::path bindir,
                                                         std::function<bool()> stop_requested,
                                                         std::function<void(const std::string&)> tell);
  bool run(std::span<const EvaluationTask> tasks, const DoneFn& done) override;

 private:
  struct Submission;
  SlurmExecutor(SlurmSettings settings, LocalExecutorSettings policy, std::filesystem::path run_root,
                std::function<bool()> stop_requested, std::function<void(const std::string&)> tell);
  double worst_case_s() const;       // an array task's share, every attempt running to timeout_s
  std::size_t time_limit_min() const;  // sbatch --time
  std::filesystem::path task_log(std::size_t submission, std::string_view array_task) const;
  std::vector<std::string> sbatch_arguments(std::size_t array_tasks, const std::filesystem::path& output) const;
  Expected<Submission> submit(std::span<const EvaluationTask> tasks, const std::vector<std::size_t>& which);

  SlurmSettings settings_;
  LocalExecutorSettings policy_;
  std::filesystem::path run_root_;
  std::filesystem::path folder_;  // RUN_DIR/slurm
  SlurmQueue queue_;
  std::function<bool()> stop_requested_;
  std::function<void(const std::string&)> tell_;  // a line for the console
  std::size_t submissions_ = 0;
  std::vector<std::string> jobs_;                 // every job this executor submitted
};

}  // namespace gaitforge::ga
