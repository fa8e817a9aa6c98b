// The evolution loop: asks the algorithm for a population, evaluates what the run has not seen
// through the executor (the file loop), tells the fitness back, records and checkpoints each
// generation, and stops on the configured conditions or on request.
#pragma once

#include <functional>
#include <string_view>

#include "gaitforge/ga/algorithm.hpp"
#include "gaitforge/ga/config.hpp"
#include "gaitforge/ga/executor.hpp"
#include "gaitforge/ga/progress.hpp"
#include "gaitforge/ga/run_folder.hpp"

namespace gaitforge::ga {

enum class StopReason { generations, fitness_goal, stall, wall_clock, converged, interrupted };
std::string_view describe(StopReason reason);

struct RunResult {
  StopReason reason;
  Individual best;
  std::size_t generations = 0;  // finished generations
};

struct CoordinatorContext {
  const RunConfig& config;
  RunFolder folder;
  Algorithm& algorithm;
  Executor& executor;
  Progress& progress;
  std::function<bool()> stop_requested;
  std::filesystem::path bindir;  // the {bindir} placeholder
};

// Starts or continues the run in `folder` (its checkpoint and journal decide which).
Expected<RunResult> evolve(const CoordinatorContext& context);

}  // namespace gaitforge::ga
