// The [slurm] table of a run config: how `gaitforge-evolve --executor slurm` submits its work.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace gaitforge::ga {

struct SlurmSettings {
  std::string partition;                    // empty: the cluster's default partition
  std::size_t time_limit_min = 0;           // per array task; 0: its share at timeout_s per attempt, plus a minute
  std::size_t cpus_per_task = 1;            // evaluations one array task runs at once
  std::size_t evaluations_per_task = 8;     // a Slurm job costs about a second of scheduling: batch them
  std::vector<std::string> sbatch_options;  // passed to sbatch as they are, e.g. ["--account=lab"]
  double poll_s = 0.5;                      // how often squeue is asked
};

}  // namespace gaitforge::ga
