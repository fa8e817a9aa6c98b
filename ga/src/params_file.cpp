#include "gaitforge/ga/params_file.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "gaitforge/ga/number_text.hpp"

namespace gaitforge::ga {

std::string params_text(const RunConfig& config, const Genome& genome, std::string_view note) {
  const std::span<const GeneSpec> genes = config.genes;
  std::ostringstream text;
  std::size_t start = 0;
  while (start < note.size()) {
    const std::size_t end = std::min(note.find('\n', start), note.size());
    text << "# " << note.substr(start, end - start) << "\n";
    start = end + 1;
  }
  if (config.family) text << "family = " << toml::value<std::string>(config.family_file.string()) << "\n\n";
  text << "[genes]\n";
  for (std::size_t i = 0; i < genes.size() && i < genome.size(); ++i) {
    text << genes[i].name << " = " << format_double(genome[i]) << "\n";
  }
  toml::table with_seed = config.trial;
  with_seed.insert_or_assign("seed", static_cast<std::int64_t>(config.seed));
  text << "\n[trial]\n" << with_seed << "\n";
  if (!config.fitness.empty()) text << "\n[fitness]\n" << config.fitness << "\n";
  return text.str();
}

Status write_file_atomically(const std::filesystem::path& file, std::string_view text) {
  std::filesystem::path temporary = file;
  temporary += ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) return Error{"cannot write " + temporary.string()};
  }
  std::error_code error;
  std::filesystem::rename(temporary, file, error);
  if (error) return Error{"cannot rename " + temporary.string() + " to " + file.string() + ": " + error.message()};
  return success();
}

}  // namespace gaitforge::ga
