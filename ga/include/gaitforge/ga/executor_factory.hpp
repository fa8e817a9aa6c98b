// `gaitforge-evolve --executor local|slurm`: where the run's evaluations go.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "gaitforge/ga/config.hpp"
#include "gaitforge/ga/executor.hpp"
#include "gaitforge/ga/run_folder.hpp"

namespace gaitforge::ga {

struct ExecutorChoice {
  std::string name = "local";  // local | slurm
  std::size_t workers = 1;     // local: evaluations at once
};

Expected<std::unique_ptr<Executor>> make_executor(const ExecutorChoice& choice, const RunConfig& config, const RunFolder& folder,
                                                  const std::filesystem::path& bindir, std::function<bool()> stop_requested,
                                                  std::function<void(const std::string&)> tell);
// For the run's first console line: "2 workers", "slurm, 8 evaluations per task on 1 CPU".
std::string describe_executor(const ExecutorChoice& choice, const RunConfig& config);

}  // namespace gaitforge::ga
