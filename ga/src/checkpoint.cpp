#include "gaitforge/ga/checkpoint.hpp"

#include <sstream>

#include "gaitforge/ga/params_file.hpp"

namespace gaitforge::ga {

Status save_checkpoint(const std::filesystem::path& file, const Checkpoint& checkpoint) {
  const CoordinatorState& state = checkpoint.state;
  toml::table run{{"next_generation", static_cast<std::int64_t>(state.next_generation)},
                  {"wall_s", state.wall_s},
                  {"stall_generations", static_cast<std::int64_t>(state.stall_generations)}};
  if (state.best) {
    toml::array genes;
    for (double gene : state.best->genes) genes.push_back(gene);
    run.insert("best_fitness", state.best->fitness);
    run.insert("best_genes", std::move(genes));
  }
  const toml::table root{{"run", std::move(run)}, {"algorithm", checkpoint.algorithm}};
  std::ostringstream text;
  text << "# The state after the last finished generation; gaitforge-evolve --resume continues from it.\n"
       << root << "\n";
  return write_file_atomically(file, text.str());
}

Expected<std::optional<Checkpoint>> load_checkpoint(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) return std::optional<Checkpoint>{};
  toml::table root;
  try {
    root = toml::parse_file(file.string());
  } catch (const toml::parse_error& error) {
    return Error{file.string() + ":" + std::to_string(error.source().begin.line) + ": " + std::string(error.description())};
  }
  const toml::table* run = root["run"].as_table();
  const toml::table* algorithm = root["algorithm"].as_table();
  const auto next = run ? (*run)["next_generation"].value<std::int64_t>() : std::nullopt;
  if (!run || !algorithm || !next) return Error{file.string() + ": not a checkpoint ([run] and [algorithm] needed)"};
  Checkpoint checkpoint;
  checkpoint.state.next_generation = static_cast<std::size_t>(*next);
  checkpoint.state.wall_s = (*run)["wall_s"].value_or(0.0);
  checkpoint.state.stall_generations = static_cast<std::size_t>((*run)["stall_generations"].value_or(std::int64_t{0}));
  if (const auto best = (*run)["best_fitness"].value<double>()) {
    Individual individual{{}, *best};
    if (const toml::array* genes = (*run)["best_genes"].as_array()) {
      for (const toml::node& gene : *genes) individual.genes.push_back(gene.value_or(0.0));
    }
    checkpoint.state.best = std::move(individual);
  }
  checkpoint.algorithm = *algorithm;
  return std::optional<Checkpoint>(std::move(checkpoint));
}

}  // namespace gaitforge::ga
