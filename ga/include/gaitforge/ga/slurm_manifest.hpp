// The files between the coordinator and the Slurm worker, all in the run folder on the shared
// file system: a submission's manifest (every evaluation's command and files, the share of each
// array task, the local retry and timeout policy) and each evaluation's outcome file.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <vector>

#include "gaitforge/ga/executor.hpp"
#include "gaitforge/error/expected.hpp"
#include "gaitforge/ga/local_executor.hpp"

namespace gaitforge::ga {

struct SlurmManifest {
  LocalExecutorSettings policy;             // workers = evaluations at once within one array task
  std::size_t evaluations_per_task = 1;
  std::vector<EvaluationTask> evaluations;  // array task k runs [k * per_task, (k + 1) * per_task)
};

// Where the worker leaves its verdict on one evaluation: beside the evaluation's fitness file.
std::filesystem::path outcome_file(const EvaluationTask& task);

std::string manifest_text(const SlurmManifest& manifest);
Expected<SlurmManifest> load_manifest(const std::filesystem::path& file);
// The evaluations array task `index` runs; empty when the index is past the end.
std::span<const EvaluationTask> share_of(const SlurmManifest& manifest, std::size_t index);

Status write_outcome(const std::filesystem::path& file, const EvaluationOutcome& outcome);
// Nothing while the file is absent; an error when it is there but unreadable.
Expected<std::optional<EvaluationOutcome>> read_outcome(const std::filesystem::path& file);

}  // namespace gaitforge::ga
