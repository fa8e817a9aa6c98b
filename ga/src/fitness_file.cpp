#include "gaitforge/ga/fitness_file.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include <toml++/toml.h>

#include "gaitforge/ga/number_text.hpp"

namespace gaitforge::ga {

Expected<double> read_fitness_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return Error{"no fitness file " + file.filename().string()};
  std::ostringstream content;
  content << in.rdbuf();
  const std::string text = content.str();

  std::optional<double> fitness = parse_double(text);
  if (!fitness) {
    try {
      const toml::table table = toml::parse(text, file.string());
      const toml::node* node = table.get("fitness");
      if (!node) return Error{"fitness file has no 'fitness' key"};
      fitness = node->value<double>();
      if (!fitness || !node->is_number()) return Error{"fitness file: 'fitness' is not a number"};
    } catch (const toml::parse_error& error) {
      return Error{"fitness file is neither a number nor TOML (line " + std::to_string(error.source().begin.line) +
                   ": " + std::string(error.description()) + ")"};
    }
  }
  if (!std::isfinite(*fitness)) return Error{"fitness is " + format_double(*fitness)};
  return *fitness;
}

}  // namespace gaitforge::ga
