#include "gaitforge/ga/executor_factory.hpp"

#include <fmt/format.h>

#include "gaitforge/ga/local_executor.hpp"
#include "gaitforge/ga/slurm_executor.hpp"

namespace gaitforge::ga {

Expected<std::unique_ptr<Executor>> make_executor(const ExecutorChoice& choice, const RunConfig& config, const RunFolder& folder,
                                                  const std::filesystem::path& bindir, std::function<bool()> stop_requested,
                                                  std::function<void(const std::string&)> tell) {
  const LocalExecutorSettings policy{choice.workers, config.evaluation.timeout_s, config.evaluation.retries};
  if (choice.name == "local") {
    // A run resumed here after Slurm: jobs a killed coordinator left must not keep writing into it.
    cancel_jobs_left_in(folder.root, tell);
    return std::unique_ptr<Executor>(std::make_unique<LocalExecutor>(policy, std::move(stop_requested)));
  }
  if (choice.name == "slurm") {
    auto slurm = SlurmExecutor::create(config.slurm, policy, folder.root, bindir, std::move(stop_requested), std::move(tell));
    if (!slurm) return Error{fmt::format("--executor slurm: {}", slurm.error().message())};
    return std::unique_ptr<Executor>(std::move(*slurm));
  }
  return Error{"--executor must be local or slurm, is '" + choice.name + "'"};
}

std::string describe_executor(const ExecutorChoice& choice, const RunConfig& config) {
  if (choice.name == "slurm") {
    return fmt::format("slurm{}, {} evaluations per task, {} at once", config.slurm.partition.empty() ? "" : " partition " + config.slurm.partition,
                       config.slurm.evaluations_per_task, config.slurm.cpus_per_task);
  }
  return fmt::format("{} workers", choice.workers);
}

}  // namespace gaitforge::ga
