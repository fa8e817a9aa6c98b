// Runs evaluations as process groups on this machine, `workers` at a time.
#pragma once

#include <functional>

#include "gaitforge/ga/executor.hpp"

namespace gaitforge::ga {

struct LocalExecutorSettings {
  std::size_t workers = 1;
  double timeout_s = 180;
  int retries = 1;
};

class LocalExecutor final : public Executor {
 public:
  LocalExecutor(LocalExecutorSettings settings, std::function<bool()> stop_requested);
  bool run(std::span<const EvaluationTask> tasks, const DoneFn& done) override;

 private:
  LocalExecutorSettings settings_;
  std::function<bool()> stop_requested_;
};

}  // namespace gaitforge::ga
