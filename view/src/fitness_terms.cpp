#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "gaitforge/view/trial_overlay.hpp"

namespace gaitforge::view {

namespace {

std::optional<double> bare_number(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc{} || end != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace

Expected<std::vector<FitnessTerm>> read_fitness_terms(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{fmt::format("{}: cannot read the fitness file", path.string())};
  std::ostringstream content;
  content << in.rdbuf();
  const std::string text = std::move(content).str();
  if (const auto number = bare_number(text)) return std::vector<FitnessTerm>{{"fitness", *number, false}};

  toml::table table;
  try {
    table = toml::parse(text, path.string());
  } catch (const toml::parse_error& error) {
    return Error{fmt::format("{}: line {}: {} (a fitness file is TOML or one number)", path.string(),
                             error.source().begin.line, error.description())};
  }
  struct Keyed {
    toml::source_index line;
    FitnessTerm term;
  };
  std::vector<Keyed> keyed;
  for (const auto& [key, node] : table) {
    const auto line = node.source().begin.line;
    if (node.is_boolean()) {
      keyed.push_back({line, {std::string(key.str()), *node.value<bool>() ? 1.0 : 0.0, true}});
    } else if (node.is_number()) {
      keyed.push_back({line, {std::string(key.str()), *node.value<double>(), false}});
    } else {
      return Error{fmt::format("{}: line {}: {} is not a number or a boolean", path.string(), line, key.str())};
    }
  }
  std::stable_sort(keyed.begin(), keyed.end(), [](const Keyed& a, const Keyed& b) { return a.line < b.line; });
  std::vector<FitnessTerm> terms;
  for (Keyed& k : keyed) terms.push_back(std::move(k.term));
  return terms;
}

}  // namespace gaitforge::view
