#include "gaitforge/ga/results.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "gaitforge/ga/number_text.hpp"

namespace gaitforge::ga {

std::string generations_header() { return "generation,best,mean,worst,best_genome,evaluations,failures,wall_s\n"; }

std::string generations_row(const GenerationStats& stats, const Genome& best) {
  std::string genome;
  for (double gene : best) genome += (genome.empty() ? "" : " ") + format_double(gene);
  return fmt::format("{},{},{},{},{},{},{},{:.3f}\n", stats.generation, format_double(stats.best),
                     format_double(stats.mean), format_double(stats.worst), genome, stats.evaluations,
                     stats.failures, stats.wall_s);
}

Status truncate_generations(const std::filesystem::path& file, std::size_t next_generation) {
  std::string kept = generations_header();
  if (std::ifstream in{file}) {
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      const std::size_t comma = line.find(',');
      if (comma == std::string::npos || in.eof()) break;  // a cut last line
      const auto generation = parse_double(line.substr(0, comma));
      if (generation && *generation < static_cast<double>(next_generation)) kept += line + "\n";
    }
  }
  std::ofstream out(file, std::ios::trunc);
  out << kept;
  if (!out) return Error{"cannot write " + file.string()};
  return success();
}

std::string best_table_markdown(std::span<const GeneSpec> genes, const Individual& best,
                                std::span<const std::string> row_labels) {
  // Split "phi3" into ("phi", 3); names without a trailing number stay whole.
  std::vector<std::string> prefixes;
  std::map<int, std::map<std::string, double>> rows;
  std::vector<std::pair<std::string, double>> others;
  for (std::size_t i = 0; i < genes.size() && i < best.genes.size(); ++i) {
    const std::string& name = genes[i].name;
    std::size_t digits = name.size();
    while (digits > 0 && name[digits - 1] >= '0' && name[digits - 1] <= '9') --digits;
    if (digits == 0 || digits == name.size()) {
      others.emplace_back(name, best.genes[i]);
      continue;
    }
    const std::string prefix = name.substr(0, digits);
    if (std::find(prefixes.begin(), prefixes.end(), prefix) == prefixes.end()) prefixes.push_back(prefix);
    rows[std::stoi(name.substr(digits))][prefix] = best.genes[i];
  }
  std::ostringstream out;
  out << fmt::format("Best individual, fitness {:.5f}\n\n", best.fitness);
  if (!rows.empty()) {
    out << "| i |" << (row_labels.empty() ? "" : " joint |");
    for (const std::string& prefix : prefixes) out << " " << prefix << "_i |";
    out << "\n|---|" << (row_labels.empty() ? "" : "---|");
    for (std::size_t i = 0; i < prefixes.size(); ++i) out << "---|";
    out << "\n";
    for (const auto& [index, values] : rows) {
      out << "| " << index << " |";
      if (!row_labels.empty()) {
        out << " " << (index >= 1 && static_cast<std::size_t>(index) <= row_labels.size() ? row_labels[index - 1] : "") << " |";
      }
      for (const std::string& prefix : prefixes) {
        const auto found = values.find(prefix);
        out << " " << (found == values.end() ? std::string() : fmt::format("{:.4f}", found->second)) << " |";
      }
      out << "\n";
    }
  }
  if (!others.empty()) out << "\n";
  for (const auto& [name, value] : others) out << name << " = " << fmt::format("{:.4f}", value) << "\n";
  return out.str();
}

}  // namespace gaitforge::ga
