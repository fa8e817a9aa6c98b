#include "gaitforge/ga/slurm_manifest.hpp"

#include <algorithm>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "gaitforge/ga/number_text.hpp"
#include "gaitforge/ga/params_file.hpp"

namespace gaitforge::ga {
namespace {

std::string toml_string(std::string_view text) {
  std::ostringstream out;
  out << toml::value<std::string>(std::string(text));
  return out.str();
}

Expected<std::string> text_of(const toml::table& table, std::string_view key, std::string_view where) {
  const auto value = table[key].value<std::string>();
  if (!value) return Error{fmt::format("{}: key '{}' missing or not a string", where, key)};
  return *value;
}

}  // namespace

std::filesystem::path outcome_file(const EvaluationTask& task) { return task.fitness_file.parent_path() / "outcome.toml"; }

std::string manifest_text(const SlurmManifest& manifest) {
  std::string text = fmt::format("# Written by gaitforge-evolve for gaitforge-slurm-worker.\nworkers = {}\ntimeout_s = {}\nretries = {}\n"
                                 "evaluations_per_task = {}\n",
                                 manifest.policy.workers, format_double(manifest.policy.timeout_s), manifest.policy.retries,
                                 manifest.evaluations_per_task);
  for (const EvaluationTask& task : manifest.evaluations) {
    std::string argv;
    for (const std::string& argument : task.argv) argv += (argv.empty() ? "" : ", ") + toml_string(argument);
    text += fmt::format("\n[[evaluation]]\nargv = [{}]\nworkdir = {}\nfitness = {}\nlog = {}\n", argv, toml_string(task.workdir.string()),
                        toml_string(task.fitness_file.string()), toml_string(task.log_file.string()));
  }
  return text;
}

Expected<SlurmManifest> load_manifest(const std::filesystem::path& file) {
  toml::table root;
  try {
    root = toml::parse_file(file.string());
  } catch (const toml::parse_error& error) {
    return Error{fmt::format("{}:{}: {}", file.string(), error.source().begin.line, error.description())};
  }
  SlurmManifest manifest;
  const auto workers = root["workers"].value<std::int64_t>();
  const auto timeout_s = root["timeout_s"].value<double>();
  const auto retries = root["retries"].value<std::int64_t>();
  const auto per_task = root["evaluations_per_task"].value<std::int64_t>();
  if (!workers || !timeout_s || !retries || !per_task || *workers < 1 || *per_task < 1 || *retries < 0) {
    return Error{file.string() + ": workers, timeout_s, retries or evaluations_per_task missing or out of range"};
  }
  manifest.policy = {static_cast<std::size_t>(*workers), *timeout_s, static_cast<int>(*retries)};
  manifest.evaluations_per_task = static_cast<std::size_t>(*per_task);
  const toml::array* evaluations = root["evaluation"].as_array();
  if (!evaluations) return Error{file.string() + ": no [[evaluation]]"};
  for (std::size_t i = 0; i < evaluations->size(); ++i) {
    const toml::table* entry = evaluations->get(i)->as_table();
    const std::string where = fmt::format("{}: evaluation {}", file.string(), i);
    if (!entry) return Error{where + ": not a table"};
    EvaluationTask task;
    const toml::array* argv = (*entry)["argv"].as_array();
    if (!argv || argv->empty()) return Error{where + ": argv missing"};
    for (const toml::node& argument : *argv) {
      const auto text = argument.value<std::string>();
      if (!text) return Error{where + ": argv must hold strings"};
      task.argv.push_back(*text);
    }
    auto workdir = text_of(*entry, "workdir", where);
    auto fitness = text_of(*entry, "fitness", where);
    auto log = text_of(*entry, "log", where);
    if (!workdir) return workdir.error();
    if (!fitness) return fitness.error();
    if (!log) return log.error();
    task.workdir = *workdir;
    task.fitness_file = *fitness;
    task.log_file = *log;
    manifest.evaluations.push_back(std::move(task));
  }
  return manifest;
}

std::span<const EvaluationTask> share_of(const SlurmManifest& manifest, std::size_t index) {
  const std::size_t count = manifest.evaluations.size();
  const std::size_t begin = std::min(count, index * manifest.evaluations_per_task);
  const std::size_t end = std::min(count, begin + manifest.evaluations_per_task);
  return std::span<const EvaluationTask>(manifest.evaluations).subspan(begin, end - begin);
}

Status write_outcome(const std::filesystem::path& file, const EvaluationOutcome& outcome) {
  std::string text = fmt::format("status = \"{}\"\nattempts = {}\n", outcome.fitness ? "ok" : "failed", outcome.attempts);
  // The shortest text that reads back to the same bits: a Slurm run scores exactly as a local one.
  if (outcome.fitness) text += "fitness = " + format_double(*outcome.fitness) + "\n";
  if (!outcome.fitness) text += "reason = " + toml_string(outcome.failure) + "\n";
  return write_file_atomically(file, text);
}

Expected<std::optional<EvaluationOutcome>> read_outcome(const std::filesystem::path& file) {
  std::error_code error;
  if (!std::filesystem::exists(file, error)) return std::optional<EvaluationOutcome>{};
  toml::table table;
  try {
    table = toml::parse_file(file.string());
  } catch (const toml::parse_error& parse) {
    return Error{fmt::format("{}:{}: {}", file.string(), parse.source().begin.line, parse.description())};
  }
  EvaluationOutcome outcome;
  const auto status = table["status"].value<std::string>();
  const auto attempts = table["attempts"].value<std::int64_t>();
  if (!status || !attempts) return Error{file.string() + ": status or attempts missing"};
  outcome.attempts = static_cast<int>(*attempts);
  if (*status == "ok") {
    const auto fitness = table["fitness"].value<double>();
    if (!fitness) return Error{file.string() + ": status ok without a fitness"};
    outcome.fitness = *fitness;
  } else {
    outcome.failure = table["reason"].value_or(std::string("failed"));
  }
  return std::optional<EvaluationOutcome>(std::move(outcome));
}

}  // namespace gaitforge::ga
