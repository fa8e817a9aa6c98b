#include "gaitforge/ga/params_file.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "gaitforge/ga/number_text.hpp"

namespace gaitforge::ga {

std::string params_text(std::span<const GeneSpec> genes, const Genome& genome, const toml::table& trial,
                        std::uint64_t seed) {
  std::ostringstream text;
  text << "[genes]\n";
  for (std::size_t i = 0; i < genes.size() && i < genome.size(); ++i) {
    text << genes[i].name << " = " << format_double(genome[i]) << "\n";
  }
  toml::table with_seed = trial;
  with_seed.insert_or_assign("seed", static_cast<std::int64_t>(seed));
  text << "\n[trial]\n" << with_seed << "\n";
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
