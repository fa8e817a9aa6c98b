// After a run: its best few distinct gaits re-run over longer trials from perturbed starts
// (ga/README.md "Validation"), through the run's executor, each trial cached in the run's
// validation/ folder by the params file it ran (genome and trial settings).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gaitforge/error/expected.hpp"
#include "gaitforge/ga/config.hpp"
#include "gaitforge/ga/executor.hpp"
#include "gaitforge/ga/genome.hpp"

namespace gaitforge::ga {

// One validation trial: the run's [trial] with its own length and start.
struct ValidationTrial {
  double length_s = 0;
  double start_x_m = 0;
  double start_y_m = 0;
  double start_yaw_deg = 0;
};

// `settings.starts` starts per length, each the run's start moved uniformly within
// ±position_m in x and y and ±yaw_deg in yaw by a generator seeded with `seed`: the same for
// every gait of the run. An error when the run's [trial] has no `start = [x, y, yaw_deg]`.
Expected<std::vector<ValidationTrial>> validation_trials(const ValidationSettings& settings, const toml::table& trial,
                                                         std::uint64_t seed);

// What one trial's fitness file says (agent/README.md); `failure` when it ran no trial or its
// file lacks the figures a verdict needs.
struct TrialFigures {
  ValidationTrial trial;
  std::filesystem::path folder;
  double forward_speed_m_s = 0;
  double heading_drift_deg = 0;
  double heading_drift_max_deg = 0;
  bool fell = false;
  std::string failure;
};

struct GaitValidation {
  Individual gait;              // genes and the fitness it had in the run
  std::string found_in;         // e.g. gen-012/ind-003
  std::vector<TrialFigures> trials;
  bool passed = false;          // every trial ran, none fell, |largest drift| <= max_drift_deg
};

struct ValidationCandidate {
  Individual gait;
  std::string found_in;
};

struct ValidationContext {
  const RunConfig& config;
  std::filesystem::path folder;  // RUN_DIR/validation
  std::filesystem::path bindir;  // the {bindir} placeholder
  Executor& executor;
  std::function<void(const std::string&)> message;
};

// Runs every trial of every candidate not already in the folder; nothing when stopped early.
Expected<std::optional<std::vector<GaitValidation>>> validate(const ValidationContext& context,
                                                              std::span<const ValidationCandidate> candidates,
                                                              std::span<const ValidationTrial> trials);

// best.md's section: one row per gait (forward speed, drift, falls, verdict), and a line naming
// the best gait that passed or saying that none did.
std::string validation_markdown(std::span<const GaitValidation> gaits, const ValidationSettings& settings);
// validation/trials.csv: one row per gait and trial.
std::string validation_csv(std::span<const GaitValidation> gaits);

}  // namespace gaitforge::ga
